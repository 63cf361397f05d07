// The playground (docs/PLAYGROUND.md): an unbounded wall to explore, tune, check and
// export. The WebGL2 renderer draws it; where WebGL2 is missing, the core draws the
// bricks and orientation views on a 2D canvas. Every parameter lives in the URL.
import { COORD_LIMIT, createWall, type Wall } from '../core/wall.js';
import { presets, type PresetName } from '../core/shading.js';
import { type Brick } from '../core/brick.js';
import { wallOfPeriod } from '../tileable/wall.js';
import { periodIs, type Period } from '../tileable/period.js';
import { createWallRenderer, MAX_CANVAS, type WallRenderer, type WallRendererOptions } from '../render/renderer.js';
import { parseField } from '../core/parse.js';
import { buildControls } from './controls.js';
import { drawWall } from './draw.js';
import { exportMaterialSet, exportPng, exportSvg, RGB8 } from './export.js';
import { showLines } from './chart.js';
import type { LinesReply, LinesRequest } from './lines.worker.js';
import type { PeriodReply, PeriodRequest } from './period.worker.js';
import type { ThumbsReply, ThumbsRequest } from './thumbs.worker.js';
import { DEFAULTS, readQuery, SCALE_HI, SCALE_LO, writeQuery, type PlaygroundState } from './params.js';
import { snippet, type SnippetKind } from './snippets.js';
import { zip } from './zip.js';
import { createUndo } from './undo.js';
import { brickTone, hexOf, paletteEntry, THUMB_HEIGHT, THUMB_WIDTH, toScreen, toWall, visibleRect, type Camera2, type Frame } from './view.js';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const canvas = $<HTMLCanvasElement>('wall');
const outline = $<HTMLDivElement>('outline');
const errorBox = $<HTMLParagraphElement>('error');
const statusBox = $<HTMLParagraphElement>('status');
const noticeBox = $<HTMLDivElement>('notices');
const inspector = $<HTMLParagraphElement>('inspector');
const frameBox = $<HTMLParagraphElement>('frame');
const lines = $<HTMLElement>('lines');

const loaded = readQuery(location.search);
// A tileable period is built in a worker (period.worker.ts) before a state that asks
// for it comes into force: the page starts on the unbounded wall and never blocks.
let state: PlaygroundState = { ...loaded.state, tileable: null };
/** The tileable wall's period last built, or null. */
let period: Period | null = null;
/** True when `s` asks for no period, or for the one built. */
const periodFits = (s: PlaygroundState): boolean => s.tileable === null || (period !== null && periodIs(period, { ...s.tileable, seed: s.seed, colors: s.colors, maxLine: s.maxLine }));
const wallOf = (s: PlaygroundState): Wall => (s.tileable && period ? wallOfPeriod(period) : createWall({ seed: s.seed, colors: s.colors, maxLine: s.maxLine }));
let wall: Wall = wallOf(state);

// The notices of the URL, as text (nothing from the URL becomes markup).
function notify(messages: string[]): void {
  noticeBox.replaceChildren();
  if (!messages.length) return void (noticeBox.hidden = true);
  const list = document.createElement('ul');
  for (const m of messages) list.append(Object.assign(document.createElement('li'), { textContent: m }));
  const close = Object.assign(document.createElement('button'), { type: 'button', textContent: 'dismiss' });
  close.addEventListener('click', () => (noticeBox.hidden = true));
  noticeBox.append(list, close);
  noticeBox.hidden = false;
}
notify(loaded.notices);

function options(s: PlaygroundState): WallRendererOptions {
  // The period built (periodFits), so that the renderer does not build it again.
  return { seed: s.seed, colors: s.colors, maxLine: s.maxLine, view: s.view, samples: s.samples, antialias: s.antialias, shading: s.shading, tileable: s.tileable ? period : null };
}

let gpu: WallRenderer | null = null;
let ctx: CanvasRenderingContext2D | null = null;
try {
  gpu = createWallRenderer(canvas, options(state));
  $('backend').textContent = 'WebGL2 shader';
} catch (e) {
  ctx = canvas.getContext('2d');
  $('backend').textContent = `canvas 2D: ${(e as Error).message}; the core draws the bricks and orientation views only`;
}
canvas.addEventListener('webglcontextlost', () => {
  statusBox.textContent = 'The WebGL context was lost (the GPU was reset or reclaimed): the wall is drawn again as soon as the browser restores it.';
  statusBox.hidden = false;
});
canvas.addEventListener('webglcontextrestored', () => {
  statusBox.hidden = true;
  redraw();
});

/** The canvas in device pixels. */
function frame(): Frame {
  const ratio = devicePixelRatio || 1;
  const size = (css: number) => Math.min(MAX_CANVAS, Math.max(1, Math.round(css * ratio)));
  return { width: size(canvas.clientWidth), height: size(canvas.clientHeight), ratio };
}
const camera = (s: PlaygroundState): Camera2 => ({ x: s.x, y: s.y, scale: s.scale, aspect: s.shading.aspect });

/** `s` with its centre kept where the whole view lies inside the domain, |x|, |y| < 2^23. */
function clampCentre(s: PlaygroundState): PlaygroundState {
  const f = frame();
  const hx = f.width / f.ratio / 2 / (s.scale * s.shading.aspect) + 1, hy = f.height / f.ratio / 2 / s.scale + 1;
  const lx = COORD_LIMIT - hx, ly = COORD_LIMIT - hy;
  return { ...s, x: Math.max(-lx, Math.min(lx, s.x)), y: Math.max(-ly, Math.min(ly, s.y)) };
}

// Frames (docs/PLAYGROUND.md, "A page that answers at once"). Nothing on the page's thread
// waits for the GPU: a fence after each frame is polled, so the GPU time of a frame is
// known a few milliseconds after it ends, off the interaction path. While changes come
// faster than the GPU draws full frames, each is drawn at a resolution the GPU draws in
// about PREVIEW_MS; the full frame follows IDLE_MS after the last change.
const PREVIEW_MS = 60, IDLE_MS = 250, TIMES = 15;
/** The least share of a side a preview draws (the renderer goes to 1/16; coarser than 1/8 shows too little to steer by). */
const SHARE_MIN = 1 / 8;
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
    drawWall(ctx, wall, state.shading, { ...camera(state), scale: state.scale * f.ratio }, state.view === 'orientation' ? 'orientation' : 'bricks');
    showTime(performance.now() - t, f, 'page clock');
  }
  canvas.dataset.detail = full ? 'full' : 'preview';
  if (full) delete canvas.dataset.owed;
  canvas.dataset.frames = String(Number(canvas.dataset.frames ?? 0) + 1);
  placeOutline();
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
  const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (!fence) return;
  gl.flush();
  let passed = 0;
  const done = (ms: number, how: string) => {
    if (query) gl.deleteQuery(query);
    if (!full) return;
    msPerPixel = ms / pixels;
    showTime(ms, frame(), how);
  };
  const poll = () => {
    if (gl.isContextLost()) return;
    if (!passed) {
      if (gl.getSyncParameter(fence, gl.SYNC_STATUS) !== gl.SIGNALED) return void setTimeout(poll, 4);
      gl.deleteSync(fence);
      passed = performance.now();
    }
    if (query && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) && performance.now() - passed < 100) return void setTimeout(poll, 4);
    const ns = query && gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE) && !gl.getParameter(timer!.ext.GPU_DISJOINT_EXT) ? (gl.getQueryParameter(query, gl.QUERY_RESULT) as number) : 0;
    if (ns > 0) done(ns / 1e6, 'GPU timer');
    else done(passed - t0, 'fence');
  };
  setTimeout(poll, 0);
}
/** The median time of the last TIMES full frames, and how they were timed. */
function showTime(ms: number, f: Frame, how: string): void {
  times.push(ms);
  if (times.length > TIMES) times.shift();
  const median = [...times].sort((a, b) => a - b)[times.length >> 1]!;
  frameBox.textContent = `${f.width} x ${f.height} px · frame ${median.toFixed(1)} ms (median of ${times.length}, ${how})`;
  frameBox.dataset.timing = how;
}

// The URL follows the state, replaced in place (a history entry per change would flood it).
let urlTimer = 0;
function writeUrl(): void {
  clearTimeout(urlTimer);
  urlTimer = window.setTimeout(() => history.replaceState(null, '', `?${writeQuery(state)}`), 150);
}

// A change made while a compile waits builds on the state waiting, not on the one shown.
const controls = buildControls($('controls'), { change: (next) => update(next(compiling ? compiling.next : state)) });

// Preset thumbnails, drawn by the renderer in a worker (thumbs.worker.ts) once the page's
// own first frame is up; a click picks the preset, as the list does.
const thumbs = $<HTMLDivElement>('thumbs');
function drawThumbs(): void {
  if (!gpu || typeof OffscreenCanvas === 'undefined') return void (thumbs.hidden = true);
  const worker = new Worker(new URL('./thumbs.worker.ts', import.meta.url), { type: 'module' });
  worker.onmessage = (e: MessageEvent<ThumbsReply>) => {
    const r = e.data;
    if ('error' in r) {
      thumbs.hidden = true;
      return worker.terminate();
    }
    const button = thumbs.querySelector<HTMLButtonElement>(`[data-preset="${r.preset}"]`)!;
    button.querySelector('img')!.src = URL.createObjectURL(r.png);
    button.dataset.drawn = '1';
    if (!thumbs.querySelector('button:not([data-drawn])')) worker.terminate();
  };
  worker.postMessage({ width: THUMB_WIDTH, height: THUMB_HEIGHT, seed: DEFAULTS.seed, colors: DEFAULTS.colors, maxLine: DEFAULTS.maxLine } satisfies ThumbsRequest);
}
for (const name of Object.keys(presets) as PresetName[]) {
  const b = Object.assign(document.createElement('button'), { type: 'button', title: `the ${name} style` });
  b.dataset.preset = name;
  b.setAttribute('aria-label', `style ${name}`);
  b.append(Object.assign(document.createElement('img'), { alt: '', width: THUMB_WIDTH, height: THUMB_HEIGHT }), name);
  b.addEventListener('click', () => update({ ...(compiling ? compiling.next : state), preset: name, shading: presets[name] }));
  thumbs.append(b);
}

// Undo and redo (undo.ts): a step per change of the wall or the look, a gesture's burst
// of changes as one; a state brought back by them is not recorded again.
const undo = createUndo({ limit: 500, burstMs: 500 });
let replaying = false;
function travel(to: PlaygroundState | null): void {
  if (!to) return;
  replaying = true;
  try {
    update(to);
  } finally {
    replaying = false;
  }
}
/** Brings in a state whose program is compiled now, as the change (or the undo) that asked for it. */
function compile(next: PlaygroundState, quiet: boolean): void {
  try {
    gpu?.set(options(next));
  } catch {
    // set() in update refuses it again, and says why
  }
  bringIn(next, quiet);
}
/** A state that had to wait (a compile, a period), as what asked for it: undo, redo or the page's load is not a step of its own. */
function bringIn(next: PlaygroundState, quiet: boolean): void {
  if (quiet) travel(next);
  else update(next);
}
const undoButton = $<HTMLButtonElement>('undo'), redoButton = $<HTMLButtonElement>('redo');
undoButton.addEventListener('click', () => travel(undo.undo(state)));
redoButton.addEventListener('click', () => travel(undo.redo(state)));
$('reset-all').addEventListener('click', () => update({ ...DEFAULTS }));
$('copy-link').addEventListener('click', () => {
  clearTimeout(urlTimer);
  history.replaceState(null, '', `?${writeQuery(state)}`);
  const said = (m: string) => ($('link-status').textContent = m);
  navigator.clipboard.writeText(location.href).then(() => said('link copied'), (e: Error) => said(`copy this link by hand: ${location.href} (${e.message})`));
});
const shortcuts = $<HTMLDialogElement>('shortcuts');
$('help').addEventListener('click', () => shortcuts.showModal());

// A program to compile holds the page's thread (seconds on SwiftShader): the page says so
// and paints first, and the state comes into force a frame later; changes made meanwhile
// replace the one waiting.
const compilingBox = $<HTMLParagraphElement>('compiling');
let compiling: { next: PlaygroundState; quiet: boolean } | null = null;
function needsCompile(next: PlaygroundState): boolean {
  try {
    return gpu !== null && !gpu.compiled(options(next));
  } catch {
    return false; // bad options: set() below refuses them and says why
  }
}

/** Makes `next` the state: checked by the renderer first, so that a bad one changes nothing (and says why until a good one comes). */
let refused = false;
function update(next: PlaygroundState): void {
  next = clampCentre(next);
  if (!periodFits(next)) return buildPeriod(next);
  // A new period asked for (or none) supersedes the one being built; other changes let it go on.
  if (building && next.tileable !== state.tileable) stopBuilding();
  if (compiling || needsCompile(next)) {
    const waiting = compiling !== null;
    compiling = { next, quiet: replaying };
    if (waiting) return;
    compilingBox.textContent = 'compiling the shader…';
    compilingBox.hidden = false;
    canvas.dataset.owed = '1';
    requestAnimationFrame(() => setTimeout(() => {
      const { next: n, quiet } = compiling!;
      compiling = null;
      compile(n, quiet);
      compilingBox.hidden = true;
    }, 0));
    return;
  }
  try {
    gpu?.set(options(next));
    if (next.seed !== state.seed || next.colors !== state.colors || next.maxLine !== state.maxLine || JSON.stringify(next.tileable) !== JSON.stringify(state.tileable)) wall = wallOf(next);
  } catch (e) {
    errorBox.textContent = (e as Error).message;
    errorBox.hidden = false;
    refused = true;
    return;
  }
  if (refused) {
    errorBox.hidden = true;
    refused = false;
  }
  if (!replaying) undo.record(state, next, performance.now());
  undoButton.disabled = !undo.canUndo;
  redoButton.disabled = !undo.canRedo;
  state = next;
  for (const b of Array.from(thumbs.children)) b.setAttribute('aria-pressed', String((b as HTMLElement).dataset.preset === state.preset));
  // The period in force, for the tests (a period asked for is built first).
  canvas.dataset.tileable = state.tileable ? `${state.tileable.width}x${state.tileable.height}` : '';
  controls.show(state);
  writeUrl();
  redraw();
  countLines();
  refreshSnippet();
  if (inspected) inspectPoint(...inspected);
}

// Building a period: progress, cancel, and the state that asked for it once it is there.
const periodRow = $<HTMLDivElement>('period-progress');
const periodBar = periodRow.querySelector('progress')!;
let building: Worker | null = null;
function stopBuilding(): void {
  building?.terminate();
  building = null;
  periodRow.hidden = true;
}
function buildPeriod(next: PlaygroundState): void {
  stopBuilding();
  const { width, height } = next.tileable!;
  const worker = (building = new Worker(new URL('./period.worker.ts', import.meta.url), { type: 'module' }));
  const quiet = replaying;
  $('period-label').textContent = `building the ${width} x ${height} period…`;
  periodBar.value = 0;
  periodRow.hidden = false;
  const failed = (message: string) => {
    stopBuilding();
    errorBox.textContent = `tileable: ${message}`;
    errorBox.hidden = false;
    controls.show(state);
  };
  worker.onmessage = (e: MessageEvent<PeriodReply>) => {
    if (worker !== building) return;
    const r = e.data;
    if ('progress' in r) return void (periodBar.value = r.progress);
    if ('error' in r) return failed(r.error);
    stopBuilding();
    period = r.period;
    const arrived = { ...state, seed: next.seed, colors: next.colors, maxLine: next.maxLine, tileable: next.tileable };
    bringIn(arrived, quiet);
  };
  worker.onerror = (e) => failed(e.message);
  worker.postMessage({ width, height, seed: next.seed, colors: next.colors, maxLine: next.maxLine } satisfies PeriodRequest);
}
$('period-cancel').addEventListener('click', () => {
  stopBuilding();
  controls.show(state);
});

// The line lengths in view, counted in a worker; one request in flight, the latest waiting.
const worker = new Worker(new URL('./lines.worker.ts', import.meta.url), { type: 'module' });
let asked = 0, busy = false, waiting = false, lastKey = '';
function countLines(): void {
  const r = visibleRect(camera(state), frame());
  const region = { i0: Math.floor(r.x0), j0: Math.floor(r.y0), width: Math.ceil(r.x1) - Math.floor(r.x0), height: Math.ceil(r.y1) - Math.floor(r.y0) };
  const key = JSON.stringify([state.seed, state.colors, state.maxLine, state.tileable, region]);
  if (key === lastKey) return;
  if (busy) return void (waiting = true);
  lastKey = key;
  busy = true;
  worker.postMessage({ id: ++asked, seed: state.seed, colors: state.colors, maxLine: state.maxLine, tileable: state.tileable, region } satisfies LinesRequest);
}
worker.onmessage = (e: MessageEvent<LinesReply>) => {
  busy = false;
  const r = e.data;
  if ('error' in r) lines.textContent = `line count failed: ${r.error}`;
  else showLines(lines, r.counts, r.maxLine);
  if (waiting) {
    waiting = false;
    countLines();
  }
};
worker.onerror = (e) => (lines.textContent = `line count failed: ${e.message}`);

// The inspector: the core's brick under the pointer, outlined where the GPU drew it; it
// stays on that point of the wall as the view moves.
let shown: Brick | null = null;
let inspected: [number, number] | null = null;
function inspect(cx: number, cy: number): void {
  inspectPoint(...toWall(camera(state), frame(), cx, cy));
}
function inspectPoint(x: number, y: number): void {
  inspected = [x, y];
  if (!(Math.abs(x) < COORD_LIMIT && Math.abs(y) < COORD_LIMIT)) {
    shown = null;
    inspector.textContent = `(${x.toFixed(0)}, ${y.toFixed(0)}) is outside the wall's domain, |x|, |y| < 2^23`;
    placeOutline();
    return;
  }
  const b = (shown = wall.brickAt(x, y));
  const f = (v: number) => String(Number(v.toFixed(4)));
  const tone = paletteEntry(b.random, state.shading);
  inspector.textContent = [
    `a stone ${f(b.x1 - b.x0)} x ${f(b.y1 - b.y0)} cells`,
    `colour ${tone + 1} of ${state.shading.palette.length}, here ${hexOf(brickTone(b.random, state.shading))}`,
    `${neighbours(b)} stones share a side with it`,
    `its corner cell (${b.i}, ${b.j})`,
    ...(idsBox.checked ? [`point (${f(x)}, ${f(y)})`, `rectangle [${f(b.x0)}, ${f(b.x1)}) x [${f(b.y0)}, ${f(b.y1)})`, `random ${b.random}`, `id ${b.id}`] : []),
  ].join('\n');
  Object.assign(inspector.dataset, { i: String(b.i), j: String(b.j), x0: String(b.x0), y0: String(b.y0), x1: String(b.x1), y1: String(b.y1), random: String(b.random) });
  placeOutline();
}
/** How many bricks share a side (a stretch of edge, not a corner alone) with `b`. */
function neighbours(b: Brick): number {
  const e = 1e-6;
  const around = wall.bricksIn(b.x0 - e, b.y0 - e, b.x1 + e, b.y1 + e);
  const overlap = (a0: number, a1: number, c0: number, c1: number) => Math.min(a1, c1) - Math.max(a0, c0) > e;
  const touch = (a0: number, a1: number, c0: number, c1: number) => Math.abs(a1 - c0) < e || Math.abs(c1 - a0) < e;
  return around.filter((n) => n.id !== b.id && ((touch(b.x0, b.x1, n.x0, n.x1) && overlap(b.y0, b.y1, n.y0, n.y1)) || (touch(b.y0, b.y1, n.y0, n.y1) && overlap(b.x0, b.x1, n.x0, n.x1)))).length;
}
const idsBox = $<HTMLInputElement>('inspector-ids');
idsBox.addEventListener('input', () => inspected && inspectPoint(...inspected));
function placeOutline(): void {
  outline.hidden = !shown;
  if (!shown) return;
  const f = frame(), c = camera(state);
  const [left, top] = toScreen(c, f, shown.x0, shown.y1), [right, bottom] = toScreen(c, f, shown.x1, shown.y0);
  Object.assign(outline.style, { left: `${left}px`, top: `${top}px`, width: `${right - left}px`, height: `${bottom - top}px` });
}

// Pan and zoom: a pointer drags, two pinch; the wheel and the keys zoom about a point.
function pan(dx: number, dy: number): void {
  update({ ...state, x: state.x - dx / (state.scale * state.shading.aspect), y: state.y + dy / state.scale });
}
function zoomAt(factor: number, cx: number, cy: number): void {
  const scale = Math.max(SCALE_LO, Math.min(SCALE_HI, state.scale * factor));
  const f = frame();
  const [x0, y0] = toWall(camera(state), f, cx, cy);
  const [x1, y1] = toWall({ ...camera(state), scale }, f, cx, cy);
  update({ ...state, scale, x: state.x + x0 - x1, y: state.y + y0 - y1 });
}
const pointers = new Map<number, { x: number; y: number }>();
let moved = 0;
const local = (e: PointerEvent | WheelEvent): [number, number] => {
  const r = canvas.getBoundingClientRect();
  return [e.clientX - r.left, e.clientY - r.top];
};
canvas.addEventListener('pointerdown', (e) => {
  canvas.setPointerCapture(e.pointerId);
  pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
  moved = 0;
});
canvas.addEventListener('pointermove', (e) => {
  const last = pointers.get(e.pointerId);
  if (!last) {
    if (e.pointerType === 'mouse') inspect(...local(e));
    return;
  }
  const now = { x: e.clientX, y: e.clientY };
  moved += Math.hypot(now.x - last.x, now.y - last.y);
  if (pointers.size === 1) pan(now.x - last.x, now.y - last.y);
  else if (pointers.size === 2) {
    const other = [...pointers.entries()].find(([id]) => id !== e.pointerId)![1];
    const r = canvas.getBoundingClientRect();
    const before = Math.hypot(last.x - other.x, last.y - other.y), after = Math.hypot(now.x - other.x, now.y - other.y);
    // The midpoint follows the fingers, and the distance between them scales the wall.
    pan((now.x - last.x) / 2, (now.y - last.y) / 2);
    if (before > 0) zoomAt(after / before, (now.x + other.x) / 2 - r.left, (now.y + other.y) / 2 - r.top);
  }
  pointers.set(e.pointerId, now);
});
const release = (e: PointerEvent) => {
  if (pointers.delete(e.pointerId) && pointers.size === 0 && moved < 4) inspect(...local(e));
};
canvas.addEventListener('pointerup', release);
canvas.addEventListener('pointercancel', (e) => pointers.delete(e.pointerId));
canvas.addEventListener('wheel', (e) => {
  e.preventDefault();
  zoomAt(Math.exp(-e.deltaY * 0.002), ...local(e));
}, { passive: false });
addEventListener('keydown', (e) => {
  const t = e.target as HTMLElement;
  // Ctrl+Z and Ctrl+Shift+Z (or Ctrl+Y) anywhere but in a text field, which undoes its own typing.
  const typing = t.closest('input[type=text], textarea') !== null;
  if ((e.ctrlKey || e.metaKey) && !e.altKey && !typing && /^[zy]$/i.test(e.key)) {
    e.preventDefault();
    return travel(e.key.toLowerCase() === 'y' || e.shiftKey ? undo.redo(state) : undo.undo(state));
  }
  if (t.closest('input, select, textarea') || e.ctrlKey || e.metaKey || e.altKey) return;
  if (e.key === '?') {
    e.preventDefault();
    return shortcuts.open ? shortcuts.close() : shortcuts.showModal();
  }
  const w = canvas.clientWidth, h = canvas.clientHeight, step = Math.min(w, h) / 8;
  const keys: Record<string, () => void> = {
    ArrowLeft: () => pan(step, 0),
    ArrowRight: () => pan(-step, 0),
    ArrowUp: () => pan(0, step),
    ArrowDown: () => pan(0, -step),
    '+': () => zoomAt(1.25, w / 2, h / 2),
    '=': () => zoomAt(1.25, w / 2, h / 2),
    '-': () => zoomAt(1 / 1.25, w / 2, h / 2),
    '0': () => update({ ...state, x: DEFAULTS.x, y: DEFAULTS.y, scale: DEFAULTS.scale }),
  };
  const act = keys[e.key];
  if (act) {
    e.preventDefault();
    act();
  }
});
addEventListener('resize', () => update(state));

// The panel folds away (phones).
const toggle = $<HTMLButtonElement>('toggle');
toggle.addEventListener('click', () => {
  const open = toggle.getAttribute('aria-expanded') !== 'true';
  toggle.setAttribute('aria-expanded', String(open));
  $('panel').hidden = !open;
});
if (matchMedia('(max-width: 560px)').matches) toggle.click();

// Jumps past the controls (over 50 tab stops) to the export and the code.
for (const b of Array.from(document.querySelectorAll<HTMLButtonElement>('#jump button'))) {
  b.addEventListener('click', () => {
    const to = $(b.dataset.to!);
    to.scrollIntoView({ block: 'center' });
    to.focus();
  });
}

// Export: a PNG in tiles, or an SVG of the bricks, with progress and cancel.
const progressRow = $<HTMLDivElement>('export-progress');
const progress = progressRow.querySelector('progress')!;
const exportStatus = $<HTMLParagraphElement>('export-status');
const exportLink = $<HTMLAnchorElement>('export-link');
let cancel: AbortController | null = null;
/**
 * The picture's size and scale from the export fields. Same pixels per cell: the view,
 * grown or cut about its centre; same area: the view's cells fill the picture's width;
 * one period: the picture is exactly one period of the tileable wall, so that it tiles
 * with no seam (its height follows from its width).
 */
function pictureSize(): { width: number; height: number; scale: number } {
  // Read as the other fields are; exportPng checks the range.
  const read = (side: 'width' | 'height') => parseField(`export ${side}`, ($(`export-${side}`) as HTMLInputElement).value);
  const width = read('width');
  let height = read('height');
  const f = frame();
  const fit = ($('export-fit') as HTMLSelectElement).value;
  let scale = state.scale * f.ratio * (fit === 'area' ? width / f.width : 1);
  if (fit === 'period') {
    const p = state.tileable;
    if (!p) throw new RangeError('a seamless export needs a tileable wall: set tileable to a period, e.g. 16x16');
    scale = width / (p.width * state.shading.aspect);
    const exact = p.height * scale;
    if (!Number.isInteger(exact)) throw new RangeError(`one period of ${p.width} x ${p.height} cells (aspect ${state.shading.aspect}) ${width} pixels wide is ${exact} pixels high: pick a width that makes it a whole number`);
    if (exact !== height) ($('export-height') as HTMLInputElement).value = String(exact);
    height = exact;
  }
  return { width, height, scale };
}
/** Hands `blob` to the browser as a download named `name`. */
function download(blob: Blob, name: string, link: HTMLAnchorElement): void {
  if (link.href) URL.revokeObjectURL(link.href);
  Object.assign(link, { href: URL.createObjectURL(blob), download: name });
  link.click();
}
async function runExport(kind: 'png' | 'svg' | 'set'): Promise<void> {
  if (cancel) return;
  const what = ($('export-picture') as HTMLSelectElement).value as 'view' | 'albedo' | 'normal' | 'roughness' | 'height';
  const job = (cancel = new AbortController());
  progressRow.hidden = false;
  progress.value = 0;
  exportStatus.textContent = '';
  const started = performance.now();
  const text = `stochastic-wall playground ?${writeQuery(state)}`;
  const onProgress = (d: number) => (progress.value = d);
  try {
    let blob: Blob, name: string;
    if (kind === 'svg') {
      exportStatus.textContent = 'exporting SVG…';
      const cellMm = parseField('cell size', ($('export-cell-mm') as HTMLInputElement).value);
      blob = await exportSvg(wall, state.shading, visibleRect(camera(state), frame()), text, cellMm, onProgress, job.signal);
      name = `stochastic-wall-${state.seed}-bricks.svg`;
    } else {
      const { width, height, scale } = pictureSize();
      const view = { x: state.x, y: state.y, scale };
      if (kind === 'png') {
        const shown = what === 'view' ? state.view : what;
        exportStatus.textContent = `exporting ${width} x ${height} PNG…`;
        blob = await exportPng({ ...options(state), view: shown }, view, width, height, text, onProgress, job.signal, RGB8);
        name = `stochastic-wall-${state.seed}-${shown}-${width}x${height}.png`;
      } else {
        exportStatus.textContent = `exporting the ${width} x ${height} material set…`;
        const normal = ($('export-normal') as HTMLSelectElement).value as 'opengl' | 'directx';
        const files = await exportMaterialSet(options(state), view, width, height, `stochastic-wall-${state.seed}`, text, normal, onProgress, job.signal);
        if (($('export-pack') as HTMLSelectElement).value === 'files') {
          // One download per map, each from a link of its own (a link's URL lives until it is reused).
          files.forEach((f, k) => download(f.blob, f.name, setLinks[k]!));
          const mb = files.reduce((n, f) => n + f.blob.size, 0) / 1e6;
          exportStatus.textContent = `${files.map((f) => f.name).join(', ')}: ${mb.toFixed(2)} MB in ${((performance.now() - started) / 1000).toFixed(1)} s`;
          return;
        }
        const entries = await Promise.all(files.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.blob.arrayBuffer()) })));
        blob = zip(entries, new Date());
        name = `stochastic-wall-${state.seed}-material-${normal}-${width}x${height}.zip`;
      }
    }
    download(blob, name, exportLink);
    Object.assign(exportLink, { textContent: `download ${name} again`, hidden: false });
    exportStatus.textContent = `${name}: ${(blob.size / 1e6).toFixed(2)} MB in ${((performance.now() - started) / 1000).toFixed(1)} s`;
  } catch (e) {
    exportStatus.textContent = (e as Error).name === 'AbortError' ? 'export cancelled' : `export failed: ${(e as Error).message}`;
  } finally {
    cancel = null;
    progressRow.hidden = true;
  }
}
/** The links a material set's separate files download from. */
const setLinks = Array.from({ length: 4 }, () => document.createElement('a'));
$('export-png').addEventListener('click', () => void runExport('png'));
$('export-svg').addEventListener('click', () => void runExport('svg'));
$('export-set').addEventListener('click', () => void runExport('set'));
$('export-cancel').addEventListener('click', () => cancel?.abort());
if (!gpu) for (const id of ['export-png', 'export-set']) ($(id) as HTMLButtonElement).disabled = true;

// Code to copy, with the current parameters.
const snippetKind = $<HTMLSelectElement>('snippet-kind');
const snippetCode = $<HTMLTextAreaElement>('snippet-code');
function refreshSnippet(): void {
  snippetCode.value = snippet(snippetKind.value as SnippetKind, state);
}
snippetKind.addEventListener('input', refreshSnippet);
$('snippet-copy').addEventListener('click', () => {
  const done = (m: string) => ($('snippet-status').textContent = m);
  navigator.clipboard.writeText(snippetCode.value).then(() => done('copied'), (e: Error) => {
    snippetCode.select();
    done(`select and copy by hand (${e.message})`);
  });
});

// The state of the URL is where the page starts, not a change to undo.
travel(loaded.state);
// The thumbnails once the first frame has been drawn (its program compiled first).
requestAnimationFrame(() => setTimeout(drawThumbs, 0));
