// Frames (docs/PLAYGROUND.md, "A page that answers at once"). Nothing on the page's thread
// waits for the GPU: a fence after each frame is polled, so the GPU time of a frame is
// known a few milliseconds after it ends, off the interaction path. While changes come
// faster than the GPU draws full frames, each is drawn at a resolution the GPU draws in
// about PREVIEW_MS; the full frame follows IDLE_MS after the last change.
import { MAX_CANVAS, type WallRenderer } from '../render/renderer.js';
import type { Wall } from '../core/wall.js';
import { drawWall } from './draw.js';
import { glSettled } from '../materials/settled.js';
import type { PlaygroundState } from './params.js';
import type { Camera2, Frame } from './view.js';

const PREVIEW_MS = 60, IDLE_MS = 250, TIMES = 15;
/** How a frame was timed, in words (the readout's data-timing keeps the short name). */
const TIMED_BY: Record<string, string> = { 'GPU timer': "by the GPU's clock", fence: 'until the GPU was done', 'page clock': "by the page's clock" };
/** The least share of a side a preview draws (the renderer goes to 1/16; coarser than 1/8 shows too little to steer by). */
const SHARE_MIN = 1 / 8;

/** The frame scheduler of the canvas. */
export interface Frames {
  /** The canvas in device pixels. */
  frame(): Frame;
  /** Asks for a frame: at once if the page is still, else a preview and the full frame once it is. */
  redraw(): void;
}

/** What the frames draw and where. */
export interface FrameParts {
  canvas: HTMLCanvasElement;
  /** The renderer, or null where the core draws on a 2D canvas. */
  gpu: WallRenderer | null;
  ctx: CanvasRenderingContext2D | null;
  frameBox: HTMLElement;
  /** The state and wall in force. */
  now(): { state: PlaygroundState; wall: Wall };
  /** Called after each frame (the inspector's outline follows the view). */
  drawn(): void;
}

/** The camera of a state. */
export const cameraOf = (s: PlaygroundState): Camera2 => ({ x: s.x, y: s.y, scale: s.scale, aspect: s.shading.aspect });

/** The frame scheduler of `parts.canvas`. */
export function createFrames(parts: FrameParts): Frames {
  const { canvas, gpu, ctx, frameBox } = parts;
  const times: number[] = [];
  /** GPU milliseconds per pixel of the last full frame (0: not known yet, so no preview). */
  let msPerPixel = 0;
  let queued = false, lastChange = -Infinity, fullTimer = 0;
  // A drag (of the wall, a slider, a pinch) is a gesture until its pointers are up: a slow
  // GPU delays the pointer events to its frames, so the gaps between them say nothing.
  let held = 0;
  const owe = () => {
    clearTimeout(fullTimer);
    if (!held && canvas.dataset.owed) fullTimer = window.setTimeout(() => draw(false), IDLE_MS);
  };
  addEventListener('pointerdown', () => held++, true);
  for (const type of ['pointerup', 'pointercancel'] as const) {
    addEventListener(type, () => {
      held = Math.max(0, held - 1);
      owe();
    }, true);
  }
  // A release the page never hears (the window left mid-drag) must not hold previews forever.
  addEventListener('blur', () => {
    held = 0;
    owe();
  });

  function frame(): Frame {
    const ratio = devicePixelRatio || 1;
    const size = (css: number) => Math.min(MAX_CANVAS, Math.max(1, Math.round(css * ratio)));
    return { width: size(canvas.clientWidth), height: size(canvas.clientHeight), ratio };
  }
  function redraw(): void {
    const now = performance.now();
    const moving = held > 0 || now - lastChange < IDLE_MS;
    lastChange = now;
    canvas.dataset.owed = '1';
    if (moving) owe();
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      // The full frame may have come first (the timer, while a slow GPU held this back).
      if (canvas.dataset.owed) draw(moving);
    });
  }
  function draw(hurry: boolean): void {
    const { state, wall } = parts.now();
    const f = frame();
    const pixels = f.width * f.height;
    // The share of each side that fits PREVIEW_MS, at least SHARE_MIN; 1 when the full frame fits.
    const share = hurry && msPerPixel > 0 ? Math.min(1, Math.max(SHARE_MIN, Math.sqrt(PREVIEW_MS / (msPerPixel * pixels)))) : 1;
    const full = share === 1;
    const t = performance.now();
    if (gpu) {
      if (gpu.contextLost) return;
      // The canvas keeps its size (a resize waits for the frame before: a stall of a whole
      // frame on a slow GPU); the renderer draws fewer pixels and stretches them.
      if (canvas.width !== f.width || canvas.height !== f.height) gpu.resize(f.width, f.height);
      gpu.set({ resolution: share });
      const query = beginTimer();
      gpu.render({ x: state.x, y: state.y, scale: state.scale * f.ratio });
      timeGpu(t, query, Math.round(f.width * share) * Math.round(f.height * share), full);
    } else if (ctx) {
      canvas.width = f.width;
      canvas.height = f.height;
      drawWall(ctx, wall, state.shading, { ...cameraOf(state), scale: state.scale * f.ratio }, state.view === 'orientation' ? 'orientation' : 'bricks');
      showTime(performance.now() - t, f, 'page clock');
    }
    canvas.dataset.detail = full ? 'full' : 'preview';
    if (full) delete canvas.dataset.owed;
    canvas.dataset.frames = String(Number(canvas.dataset.frames ?? 0) + 1);
    parts.drawn();
  }
  // The GPU's own clock where it has one (EXT_disjoint_timer_query_webgl2): the frame's
  // time on the GPU, not counting the wait for the frames before it.
  // (Asked of the context each frame: a restored context needs it enabled again.)
  type Timer = { query: WebGLQuery; ext: { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } };
  function beginTimer(): Timer | null {
    const gl = canvas.getContext('webgl2')!;
    const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as Timer['ext'] | null;
    const query = ext ? gl.createQuery() : null;
    if (!ext || !query) return null;
    gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
    return { query, ext };
  }
  /**
   * Polls, every few milliseconds, a fence put after the frame until the GPU has passed
   * it, then the frame's timer query (if any) until its result is there: the GPU time when
   * it is (and no disjoint event spoilt it), else the time from the render call to the fence.
   */
  function timeGpu(t0: number, timer: Timer | null, pixels: number, full: boolean): void {
    const gl = canvas.getContext('webgl2')!;
    const query = timer?.query;
    if (timer) gl.endQuery(timer.ext.TIME_ELAPSED_EXT);
    const done = (ms: number, how: string) => {
      if (query) gl.deleteQuery(query);
      if (!full) return;
      msPerPixel = ms / pixels;
      showTime(ms, frame(), how);
    };
    void glSettled(gl).then(() => {
      const passed = performance.now();
      const poll = () => {
        if (gl.isContextLost()) return;
        if (query && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) && performance.now() - passed < 100) return void setTimeout(poll, 4);
        const ns = query && gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) && !gl.getParameter(timer!.ext.GPU_DISJOINT_EXT) ? (gl.getQueryParameter(query, gl.QUERY_RESULT) as number) : 0;
        if (ns > 0) done(ns / 1e6, 'GPU timer');
        else done(passed - t0, 'fence');
      };
      poll();
    });
  }
  /** The median time of the last TIMES full frames, and how they were timed. */
  function showTime(ms: number, f: Frame, how: string): void {
    times.push(ms);
    if (times.length > TIMES) times.shift();
    const median = [...times].sort((a, b) => a - b)[times.length >> 1]!;
    const last = times.length === 1 ? 'the first frame' : `typical of the last ${times.length}`;
    frameBox.textContent = `${f.width} x ${f.height} px · ${median.toFixed(1)} ms a frame (${last}, ${TIMED_BY[how]})`;
    frameBox.dataset.timing = how;
  }
  return { frame, redraw };
}
