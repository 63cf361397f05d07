// The work the playground does off its thread, each in a worker of its own: the line
// lengths in view (lines.worker.ts), a tileable period (period.worker.ts), the style
// thumbnails (thumbs.worker.ts) and the shader programs about to be drawn with
// (shaders.worker.ts).
import type { Period } from '../tileable/period.js';
import { showLines } from './chart.js';
import { say } from './dom.js';
import type { LinesReply, LinesRequest } from './lines.worker.js';
import type { PeriodReply, PeriodRequest } from './period.worker.js';
import type { ThumbsReply, ThumbsRequest } from './thumbs.worker.js';
import type { ShadersReply, ShadersRequest } from './shaders.worker.js';
import type { ProgramKey } from '../render/programs.js';
import { DEFAULTS, type PlaygroundState } from './params.js';
import { THUMB_HEIGHT, THUMB_WIDTH, visibleRect, type Camera2, type Frame } from './view.js';

/** Counts the line lengths of the view `now()` gives into `figure`, one request in flight, the latest waiting. */
export function createLineCounter(figure: HTMLElement, now: () => { state: PlaygroundState; camera: Camera2; frame: Frame }): () => void {
  const worker = new Worker(new URL('./lines.worker.ts', import.meta.url), { type: 'module' });
  let asked = 0, busy = false, waiting = false, lastKey = '';
  function count(): void {
    const { state, camera, frame } = now();
    const r = visibleRect(camera, frame);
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
    if ('error' in r) figure.textContent = `line count failed: ${r.error}`;
    else showLines(figure, r.counts, r.maxLine);
    if (waiting) {
      waiting = false;
      count();
    }
  };
  worker.onerror = (e) => (figure.textContent = `line count failed: ${e.message}`);
  return count;
}

/** Builds tileable periods in a worker, with progress and cancel. */
export interface PeriodBuilder {
  /** True while a period is being built. */
  readonly building: boolean;
  /** Builds the period `next` asks for (the one being built, if any, is dropped); `quiet`: it was asked for by undo, redo or the page's load. */
  build(next: PlaygroundState, quiet: boolean): void;
  /** Drops the period being built. */
  stop(): void;
  /** Where a period goes once built (with the state that asked for it), and what a failure says. */
  done(built: (period: Period, next: PlaygroundState, quiet: boolean) => void, failed: (message: string) => void): void;
}

/** The period builder behind the progress row `row` (its label, bar and cancel button); `stopped` is called when a build fails or is cancelled. */
export function createPeriodBuilder(row: HTMLElement, stopped: () => void): PeriodBuilder {
  const bar = row.querySelector('progress')!;
  const label = row.querySelector<HTMLElement>('#period-label')!;
  let building: Worker | null = null;
  let built: (period: Period, next: PlaygroundState, quiet: boolean) => void = () => {};
  let failed: (message: string) => void = () => {};
  function stop(): void {
    building?.terminate();
    building = null;
    row.hidden = true;
  }
  function build(next: PlaygroundState, quiet: boolean): void {
    stop();
    const { width, height } = next.tileable!;
    const worker = (building = new Worker(new URL('./period.worker.ts', import.meta.url), { type: 'module' }));
    label.textContent = `building the ${width} x ${height} period…`;
    bar.value = 0;
    row.hidden = false;
    const fail = (message: string) => {
      stop();
      failed(message);
      stopped();
    };
    worker.onmessage = (e: MessageEvent<PeriodReply>) => {
      if (worker !== building) return;
      const r = e.data;
      if ('progress' in r) return void (bar.value = r.progress);
      if ('error' in r) return fail(r.error);
      stop();
      built(r.period, next, quiet);
    };
    worker.onerror = (e) => fail(e.message);
    worker.postMessage({ width, height, seed: next.seed, colors: next.colors, maxLine: next.maxLine } satisfies PeriodRequest);
  }
  row.querySelector('#period-cancel')!.addEventListener('click', () => {
    stop();
    stopped();
  });
  return {
    get building() {
      return building !== null;
    },
    build,
    stop,
    done(b, f) {
      built = b;
      failed = f;
    },
  };
}

/** Draws each style's thumbnail into its button of `thumbs` (data-preset) with the renderer in a worker; hides the row where that cannot be done. */
export function drawThumbs(thumbs: HTMLElement, gpu: boolean): void {
  if (!gpu || typeof OffscreenCanvas === 'undefined') return say(thumbs, null);
  const worker = new Worker(new URL('./thumbs.worker.ts', import.meta.url), { type: 'module' });
  worker.onmessage = (e: MessageEvent<ThumbsReply>) => {
    const r = e.data;
    if ('error' in r) {
      say(thumbs, null);
      return worker.terminate();
    }
    const button = thumbs.querySelector<HTMLButtonElement>(`[data-preset="${r.preset}"]`)!;
    button.querySelector('img')!.src = URL.createObjectURL(r.png);
    button.dataset.drawn = '1';
    if (!thumbs.querySelector('button:not([data-drawn])')) worker.terminate();
  };
  worker.postMessage({ width: THUMB_WIDTH, height: THUMB_HEIGHT, seed: DEFAULTS.seed, colors: DEFAULTS.colors, maxLine: DEFAULTS.maxLine } satisfies ThumbsRequest);
}

/**
 * Compiles programs in a worker (shaders.worker.ts) so that the page's own compile of the
 * same program is quick: the promise resolves once the worker has linked it, or cannot
 * (no WebGL2 in workers), and the page compiles it alone.
 */
export function createShaderWarmer(): (key: ProgramKey) => Promise<void> {
  let worker: Worker | null = null;
  const waiting = new Map<number, () => void>();
  let asked = 0, broken = typeof OffscreenCanvas === 'undefined';
  // A worker that failed (it would answer nothing more): what waits, and what is asked later, goes on.
  const settle = () => {
    broken = true;
    for (const done of waiting.values()) done();
    waiting.clear();
  };
  return (key) => {
    if (broken) return Promise.resolve();
    if (!worker) {
      worker = new Worker(new URL('./shaders.worker.ts', import.meta.url), { type: 'module' });
      worker.onmessage = (e: MessageEvent<ShadersReply>) => {
        waiting.get(e.data.id)?.();
        waiting.delete(e.data.id);
      };
      worker.onerror = settle;
    }
    const id = ++asked;
    worker.postMessage({ id, key } satisfies ShadersRequest);
    return new Promise((resolve) => waiting.set(id, resolve));
  };
}
