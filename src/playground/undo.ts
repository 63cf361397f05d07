/**
 * Undo and redo over the playground's parameters (docs/PLAYGROUND.md): every change of the
 * wall or the look is a step; the camera (x, y, scale) is where one looks, not what one
 * made, so it is neither recorded nor restored. The changes of one gesture (a slider
 * dragged, a field typed in) come as a burst of states that each change the same fields;
 * those within `burstMs` of each other are one step. A change of other fields (the dice
 * after a slider, a preset after a colour) is a step of its own, however soon it comes.
 */
import type { PlaygroundState } from './params.js';

/** The recorded part of a state: all but the camera. */
export type Parameters = Omit<PlaygroundState, 'x' | 'y' | 'scale'>;

/** The undo and redo stacks of one page. */
export interface Undo {
  /** Notes that the parameters went from `before` to `after` at time `now` (ms); no change, no step. */
  record(before: PlaygroundState, after: PlaygroundState, now: number): void;
  /** The state one step back with `current`'s camera, or null at the start. */
  undo(current: PlaygroundState): PlaygroundState | null;
  /** The state one step forward with `current`'s camera, or null at the end. */
  redo(current: PlaygroundState): PlaygroundState | null;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
}

/** Options of createUndo: the most steps kept (1 to 10000) and the gap that ends a gesture (ms, at least 0). */
export interface UndoOptions {
  limit: number;
  burstMs: number;
}

const parametersOf = ({ x: _x, y: _y, scale: _s, ...p }: PlaygroundState): Parameters => p;
/** The fields that differ between two parameter sets, the look's field by field ("shading.jitter"), as one key. */
function changed(a: Parameters, b: Parameters): string {
  const differ = (x: unknown, y: unknown) => JSON.stringify(x) !== JSON.stringify(y);
  const keys = (Object.keys(a) as (keyof Parameters)[]).filter((k) => k !== 'shading' && differ(a[k], b[k]));
  const looks = (Object.keys(a.shading) as (keyof Parameters['shading'])[]).filter((k) => differ(a.shading[k], b.shading[k])).map((k) => `shading.${k}`);
  return [...keys, ...looks].join(' ');
}

/** An empty history. */
export function createUndo({ limit, burstMs }: UndoOptions): Undo {
  if (!(Number.isInteger(limit) && limit >= 1 && limit <= 10000)) throw new RangeError(`limit must be an integer in [1, 10000], got ${limit}`);
  if (!(burstMs >= 0 && burstMs < Infinity)) throw new RangeError(`burstMs must be a finite number of milliseconds >= 0, got ${burstMs}`);
  const back: Parameters[] = [], forward: Parameters[] = [];
  /** When the last recorded change came, and which fields it changed. */
  let last = -Infinity, fields = '';
  const move = (from: Parameters[], to: Parameters[], current: PlaygroundState): PlaygroundState | null => {
    const p = from.pop();
    if (!p) return null;
    to.push(parametersOf(current));
    last = -Infinity; // the next change starts a step of its own
    return { ...p, x: current.x, y: current.y, scale: current.scale };
  };
  return {
    record(before, after, now) {
      const b = parametersOf(before), what = changed(b, parametersOf(after));
      if (!what) return;
      forward.length = 0;
      if (now - last > burstMs || what !== fields || !back.length) back.push(b);
      if (back.length > limit) back.shift();
      last = now;
      fields = what;
    },
    undo: (current) => move(back, forward, current),
    redo: (current) => move(forward, back, current),
    get canUndo() {
      return back.length > 0;
    },
    get canRedo() {
      return forward.length > 0;
    },
  };
}
