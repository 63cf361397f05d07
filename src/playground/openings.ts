/**
 * The playground's openings (docs/PLAYGROUND.md, "Openings"): doors, windows, set stones
 * and holes that the wall is laid around, each a rectangle of the view that the frame
 * helpers dress (a door's lintel and quoins, a window's sill), kept in the state and the
 * URL as `openings=door:x,y,w,h;window:...`, read strictly as every parameter is.
 */
import { COORD_LIMIT, createWall, type Wall } from '../core/wall.js';
import { door, windowOpening } from '../core/frame.js';
import type { OpeningOptions } from '../core/opening.js';
import { formatValue } from '../core/check.js';
import { parseField } from '../core/parse.js';

/** What the playground draws: a door (hole, lintel, quoins), a window (hole, lintel, sill), a set stone or a bare hole. */
export const OPENING_KINDS = ['door', 'window', 'stone', 'hole'] as const;
export type OpeningKind = (typeof OPENING_KINDS)[number];

/** One opening as drawn: its kind and its rectangle (the hole's, or the stone's), bottom-left corner (x, y) in cells. */
export interface PlaygroundOpening {
  readonly kind: OpeningKind;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Most openings the URL takes (a street's worth of a view). */
export const OPENINGS_MAX = 256;
/** Smallest side a drawn opening gets, in cells (a drag shorter than that is a click). */
export const OPENING_LEAST = 0.05;
/** Largest side, in cells: the renderer's table holds an entry per brick an opening covers (a 64 x 64 hole: about 0.4 s to build). */
export const OPENING_MOST = 64;

/** The openings createWall lays the wall around, in order: each drawn one dressed by its kind. */
export function laidOpenings(list: readonly PlaygroundOpening[]): OpeningOptions[] {
  return list.flatMap((o): OpeningOptions[] => {
    const hole = { x: o.x, y: o.y, width: o.width, height: o.height };
    if (o.kind === 'door') return door({ ...hole, jambs: true });
    if (o.kind === 'window') return windowOpening(hole);
    return [{ x0: o.x, y0: o.y, x1: o.x + o.width, y1: o.y + o.height, kind: o.kind }];
  });
}

/** What each opening laidOpenings gives is, in words, by its index: "door 1's lintel", "window 2's hole", "stone 3". */
export function openingNames(list: readonly PlaygroundOpening[]): string[] {
  return list.flatMap((o, k) => {
    const parts = laidOpenings([o]), name = `${o.kind} ${k + 1}`;
    if (parts.length === 1) return [name];
    // A frame's part by where it lies against the hole (its first): over it, under it, or up a jamb.
    const hole = parts[0]!;
    return parts.map((p, n) => `${name}'s ${n === 0 ? 'hole' : p.y0 >= hole.y1 ? 'lintel' : p.y1 <= hole.y0 ? 'sill' : 'quoin'}`);
  });
}

/** The wall laid around each list of openings, for the options it was laid with last: a list is laid once, however often it is asked for. */
const laid = new WeakMap<readonly PlaygroundOpening[], Wall>();

/** The wall of `s`'s seed, colors and maxLine laid around its openings (null for none); createWall's RangeError naming what it refuses. */
export function laidWall(s: { seed: number; colors: number; maxLine: number; openings: readonly PlaygroundOpening[] }): Wall | null {
  if (s.openings.length === 0) return null;
  const w = laid.get(s.openings);
  if (w && w.seed === s.seed && w.colors === s.colors && w.maxLine === s.maxLine) return w;
  const wall = createWall({ seed: s.seed, colors: s.colors, maxLine: s.maxLine, openings: laidOpenings(s.openings) });
  laid.set(s.openings, wall);
  return wall;
}

/** The code that lays `s`'s wall around its openings (`createWall({ ..., openings: [...] })`, with door and windowOpening for the frames), and the names it imports. */
export function openingsCode(s: { seed: number; colors: number; maxLine: number; openings: readonly PlaygroundOpening[] }): { code: string; imports: string[] } {
  const n = (v: number) => String(v);
  const items = s.openings.map((o) => {
    const hole = `x: ${n(o.x)}, y: ${n(o.y)}, width: ${n(o.width)}, height: ${n(o.height)}`;
    if (o.kind === 'door') return `...door({ ${hole}, jambs: true })`;
    if (o.kind === 'window') return `...windowOpening({ ${hole} })`;
    return `{ x0: ${n(o.x)}, y0: ${n(o.y)}, x1: ${n(o.x + o.width)}, y1: ${n(o.y + o.height)}, kind: '${o.kind}' }`;
  });
  const imports = ['createWall', ...(s.openings.some((o) => o.kind === 'door') ? ['door'] : []), ...(s.openings.some((o) => o.kind === 'window') ? ['windowOpening'] : [])];
  const maxLine = s.maxLine === Infinity ? 'Infinity' : n(s.maxLine);
  return { code: `createWall({ seed: ${s.seed}, colors: ${s.colors}, maxLine: ${maxLine}, openings: [\n  ${items.join(',\n  ')},\n] })`, imports };
}

/** The openings of a query value "kind:x,y,w,h;...", each number read strictly; RangeError naming the entry. */
export function readOpenings(raw: string): readonly PlaygroundOpening[] {
  if (raw.trim() === '') return Object.freeze([]);
  const entries = raw.split(';');
  if (entries.length > OPENINGS_MAX) throw new RangeError(`openings takes at most ${OPENINGS_MAX} entries, got ${entries.length}`);
  return Object.freeze(entries.map((e, k) => {
    const m = /^(\w+):([^,]*),([^,]*),([^,]*),([^,]*)$/.exec(e.trim());
    if (!m || !(OPENING_KINDS as readonly string[]).includes(m[1]!)) throw new RangeError(`openings[${k}] must be kind:x,y,width,height with kind one of ${OPENING_KINDS.join(', ')}, got ${formatValue(e)}`);
    const [x, y, width, height] = m.slice(2).map((v, n) => parseField(`openings[${k}].${['x', 'y', 'width', 'height'][n]}`, v));
    return checkOpening({ kind: m[1] as OpeningKind, x: x!, y: y!, width: width!, height: height! }, `openings[${k}]`);
  }));
}

/** `o` when its corner lies on the wall's domain and its sides in [OPENING_LEAST, OPENING_MOST]; RangeError naming it. */
export function checkOpening(o: PlaygroundOpening, name: string): PlaygroundOpening {
  const lim = COORD_LIMIT - 2 ** 17;
  if (!(Math.abs(o.x) < lim && Math.abs(o.y) < lim)) throw new RangeError(`${name} must lie on the wall, |x|, |y| < ${lim}, got (${o.x}, ${o.y})`);
  for (const side of ['width', 'height'] as const) {
    if (!(o[side] >= OPENING_LEAST && o[side] <= OPENING_MOST)) throw new RangeError(`${name}.${side} must be a number of cells in [${OPENING_LEAST}, ${OPENING_MOST}], got ${o[side]}`);
  }
  return Object.freeze({ ...o });
}

/** The query value of `list` (readOpenings reads it back exactly); `text(v)` writes a number. */
export function openingsText(list: readonly PlaygroundOpening[], text: (v: number) => string): string {
  return list.map((o) => `${o.kind}:${[o.x, o.y, o.width, o.height].map(text).join(',')}`).join(';');
}

/** The index of the last opening drawn whose rectangle holds (x, y), or -1. */
export function openingAt(list: readonly PlaygroundOpening[], x: number, y: number): number {
  for (let k = list.length - 1; k >= 0; k--) {
    const o = list[k]!;
    if (x >= o.x && x < o.x + o.width && y >= o.y && y < o.y + o.height) return k;
  }
  return -1;
}

/** `v` on the grid of 1/64 cell a drawn opening snaps to: short in the URL, and as exact as a mason's rule. */
export const snap = (v: number) => Math.round(v * 64) / 64;

/** The rectangle a drag from (x0, y0) to (x1, y1) spans, snapped, as an opening of `kind`, its sides in [OPENING_LEAST, OPENING_MOST]. */
export function dragged(kind: OpeningKind, x0: number, y0: number, x1: number, y1: number): PlaygroundOpening {
  const [a, b, c, d] = [x0, y0, x1, y1].map(snap) as [number, number, number, number];
  const side = (v: number) => Math.min(OPENING_MOST, Math.max(OPENING_LEAST, v));
  return { kind, x: Math.min(a, c), y: Math.min(b, d), width: side(Math.abs(c - a)), height: side(Math.abs(d - b)) };
}
