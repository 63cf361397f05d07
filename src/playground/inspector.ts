// The inspector: the core's brick under the pointer, outlined where the GPU drew it. It
// follows the pointer: when a pan, a zoom or a change of the wall brings another stone
// under it, it says that one; when the pointer leaves the wall, it says so.
import { COORD_LIMIT, type Wall } from '../core/wall.js';
import type { Brick } from '../core/brick.js';
import type { PlaygroundState } from './params.js';
import { brickTone, hexOf, paletteEntry, toScreen, toWall, type Camera2, type Frame } from './view.js';
import { openingNames } from './openings.js';

/** What the inspector says with no pointer on the wall. */
export const INSPECTOR_IDLE = 'hover or tap a brick';

/** The inspector's box and the brick's outline. */
export interface Inspector {
  /** Inspects the wall point under CSS pixel (cx, cy) of the canvas, and follows that pixel. */
  at(cx: number, cy: number): void;
  /** The pointer left the wall: nothing is inspected. */
  leave(): void;
  /** Says what lies under the pixel followed now (the view, the wall or the look changed). */
  refresh(): void;
  /** Puts the outline where the brick inspected is drawn now. */
  place(): void;
}

/** An inspector writing to `box`, outlining with `outline`; `ids` adds the exact figures; `now()` gives the view in force. */
export function createInspector(box: HTMLElement, outline: HTMLElement, ids: HTMLInputElement, now: () => { state: PlaygroundState; wall: Wall; camera: Camera2; frame: Frame }): Inspector {
  let shown: Brick | null = null;
  /** The canvas pixel followed (CSS pixels), or null. */
  let pointer: [number, number] | null = null;
  function inspectPoint(x: number, y: number): void {
    if (!(Math.abs(x) < COORD_LIMIT && Math.abs(y) < COORD_LIMIT)) {
      shown = null;
      box.textContent = `(${x.toFixed(0)}, ${y.toFixed(0)}) is outside the wall's domain, |x|, |y| < 2^23`;
      place();
      return;
    }
    const { state, wall } = now();
    const b = (shown = wall.brickAt(x, y));
    const f = (v: number) => String(Number(v.toFixed(4)));
    const tone = paletteEntry(b.random, state.shading);
    const size = `${f(b.x1 - b.x0)} x ${f(b.y1 - b.y0)} cells`;
    // A wall laid around openings: which one a part is, in the words the panel draws them with.
    const name = b.opening >= 0 ? (openingNames(state.openings)[b.opening] ?? `opening ${b.opening + 1}`) : '';
    const what = b.kind === 'hole' ? `${name}: a hole ${size}` : b.kind === 'fill' ? `mortar ${size}, filling a sliver ${name} cut` : b.opening >= 0 ? `${name}: a set stone ${size}` : `a stone ${size}`;
    box.textContent = [
      what,
      ...(b.kind === 'hole' ? [] : [`colour ${tone + 1} of ${state.shading.palette.length}, here ${hexOf(brickTone(b.random, state.shading))}`]),
      `${neighbours(wall, b)} stones share a side with it`,
      `its corner cell (${b.i}, ${b.j})`,
      ...(ids.checked ? [`point (${f(x)}, ${f(y)})`, `rectangle [${f(b.x0)}, ${f(b.x1)}) x [${f(b.y0)}, ${f(b.y1)})`, `random value ${b.random}`, `id ${b.id}`, ...(b.opening >= 0 || b.piece > 0 ? [`opening ${b.opening}, piece ${b.piece}`] : [])] : []),
    ].join('\n');
    Object.assign(box.dataset, { i: String(b.i), j: String(b.j), x0: String(b.x0), y0: String(b.y0), x1: String(b.x1), y1: String(b.y1), random: String(b.random), opening: String(b.opening), kind: b.kind });
    place();
  }
  function place(): void {
    outline.hidden = !shown;
    if (!shown) return;
    const { camera, frame } = now();
    const [left, top] = toScreen(camera, frame, shown.x0, shown.y1), [right, bottom] = toScreen(camera, frame, shown.x1, shown.y0);
    Object.assign(outline.style, { left: `${left}px`, top: `${top}px`, width: `${right - left}px`, height: `${bottom - top}px` });
  }
  function refresh(): void {
    if (!pointer) return;
    const { camera, frame } = now();
    inspectPoint(...toWall(camera, frame, ...pointer));
  }
  ids.addEventListener('input', refresh);
  return {
    at(cx, cy) {
      pointer = [cx, cy];
      refresh();
    },
    leave() {
      pointer = shown = null;
      box.textContent = INSPECTOR_IDLE;
      for (const k of Object.keys(box.dataset)) delete box.dataset[k];
      place();
    },
    refresh,
    place,
  };
}

/** How many bricks share a side (a stretch of edge, not a corner alone) with `b`. */
function neighbours(wall: Wall, b: Brick): number {
  const e = 1e-6;
  const around = wall.bricksIn(b.x0 - e, b.y0 - e, b.x1 + e, b.y1 + e);
  const overlap = (a0: number, a1: number, c0: number, c1: number) => Math.min(a1, c1) - Math.max(a0, c0) > e;
  const touch = (a0: number, a1: number, c0: number, c1: number) => Math.abs(a1 - c0) < e || Math.abs(c1 - a0) < e;
  return around.filter((n) => n.id !== b.id && ((touch(b.x0, b.x1, n.x0, n.x1) && overlap(b.y0, b.y1, n.y0, n.y1)) || (touch(b.y0, b.y1, n.y0, n.y1) && overlap(b.x0, b.x1, n.x0, n.x1)))).length;
}
