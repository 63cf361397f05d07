/**
 * The openings as a shader reads them (docs/OPENINGS.md, "On the GPU"): the core lays
 * the wall around them; this writes down, for every brick of the wall before openings
 * that an opening meets, what the core answers inside it (the openings' parts there,
 * then the pieces the stone was cut into), in a hash table of the brick's cell. The
 * shader finds its brick as it does without openings, looks its cell up and takes the
 * first entry that holds the point, so the two agree by construction.
 */
import type { Brick } from './brick.js';

/** What the table is made from: the wall laid around openings, the same wall without them, and a tileable wall's period (cells; null: none). */
interface Walls {
  readonly laid: { readonly openings: readonly { x0: number; y0: number; x1: number; y1: number }[]; bricksIn(x0: number, y0: number, x1: number, y1: number): Brick[] };
  readonly plain: { forEachBrickIn(x0: number, y0: number, x1: number, y1: number, visit: (b: Brick) => void): number };
  readonly period: readonly [number, number] | null;
}

/** Texels a row of the table's texture holds (the shader's `k & 1023`, `k >> 10`). */
export const TABLE_WIDTH = 1024;
/** What stands for a side that is the stone's own (the shader keeps its own value there). */
const OWN = 1e9;
/** A part's side further than this from its brick's cell is written clamped: inside the brick the answer is the same. */
const FAR = 128;

/** The openings' table: RGBA float texels, `slots` (a power of two) hash slots first, then the entries. */
export interface OpeningsTable {
  readonly data: Float32Array;
  readonly width: number;
  readonly height: number;
  readonly slots: number;
  /** The texels in use, from the first: the slots, then the entries (the rest of the last row is 0). */
  readonly texels: number;
  /** The longest probe a lookup needs: the shader loops that many times at most. */
  readonly probes: number;
  /** A tileable wall's period [width, height] in cells: the table is keyed by the cell modulo it (brick.glsl reduces it under WALL_EDGE_MAP); null for the unbounded wall. */
  readonly period: readonly [number, number] | null;
}

/** The slot of cell (i, j) in a table of `slots` slots (a power of two): a multiplicative hash in unsigned 32-bit arithmetic, as the shader's uint. */
export function tableSlot(i: number, j: number, slots: number): number {
  return ((Math.imul(i >>> 0, 0x9e3779b1) ^ Math.imul(j >>> 0, 0x85ebca77)) >>> 0) & (slots - 1);
}

/** What a brick is, as the table's second texel of an entry holds it: 0 stone, 1 hole, 2 fill. */
const KIND = { stone: 0, hole: 1, fill: 2 } as const;

/**
 * The table of a wall laid around openings (`laid`, and `plain` the same wall without
 * them): for each brick of `plain` that a part meets, its cell's slot (i, j, first
 * texel, entries) and its entries, two texels each: the rectangle relative to the cell
 * (a side that is the stone's own as -OWN or +OWN), then (random, kind, opening, piece).
 */
export function buildTable({ laid: wall, plain, period }: Walls): OpeningsTable {
  // A tileable wall's openings repeat with it: its bricks are keyed by their cell modulo the
  // period (the shader reduces its brick's cell as its edge map does), and a brick met
  // across the period's side from both ends is one brick.
  const mod = (v: number, m: number) => v - Math.floor(v / m) * m;
  const keyOf = (b: Brick): [number, number] => (period ? [mod(b.i, period[0]), mod(b.j, period[1])] : [b.i, b.j]);
  const cells = new Map<string, Brick>();
  for (const o of wall.openings) {
    if (!(o.x0 < o.x1 && o.y0 < o.y1)) continue;
    // In pieces of at most 1024 x 1024 cells: what a region form takes.
    for (let x = o.x0; x < o.x1; x += 1024) {
      for (let y = o.y0; y < o.y1; y += 1024) {
        plain.forEachBrickIn(x, y, Math.min(o.x1, x + 1024), Math.min(o.y1, y + 1024), (b) => {
          const k = keyOf(b).join();
          if (!cells.has(k)) cells.set(k, { ...b });
        });
      }
    }
  }
  const entries: { i: number; j: number; key: [number, number]; items: Brick[]; raw: Brick }[] = [];
  for (const raw of cells.values()) {
    const here = wall.bricksIn(raw.x0, raw.y0, raw.x1, raw.y1);
    const parts = here.filter((b) => b.opening >= 0 && b.kind !== 'fill').sort((a, b) => b.id - a.id);
    const pieces = here.filter((b) => (b.opening < 0 || b.kind === 'fill') && b.i === raw.i && b.j === raw.j).sort((a, b) => a.piece - b.piece);
    entries.push({ i: raw.i, j: raw.j, key: keyOf(raw), items: [...parts, ...pieces], raw });
  }
  let slots = 2;
  while (slots < 2 * entries.length) slots *= 2;
  const texels = slots + 2 * entries.reduce((n, e) => n + e.items.length, 0);
  const height = Math.max(1, Math.ceil(texels / TABLE_WIDTH));
  const data = new Float32Array(4 * TABLE_WIDTH * height);
  let next = slots, probes = 1;
  for (const e of entries) {
    let s = tableSlot(e.key[0], e.key[1], slots), n = 1;
    while (data[4 * s + 3] !== 0) (s = (s + 1) & (slots - 1)), n++;
    probes = Math.max(probes, n);
    data.set([e.key[0], e.key[1], next, e.items.length], 4 * s);
    for (const b of e.items) {
      const clamp = (v: number) => Math.max(-FAR, Math.min(FAR, v));
      // A piece of this stone: a side that is the stone's own is written as OWN.
      const side = (v: number, own: number, sign: number, origin: number) => (v === own ? sign * OWN : clamp(v - origin));
      const stone = b.opening < 0 || b.kind === 'fill';
      data.set(stone
        ? [side(b.x0, e.raw.x0, -1, e.i), side(b.y0, e.raw.y0, -1, e.j), side(b.x1, e.raw.x1, 1, e.i), side(b.y1, e.raw.y1, 1, e.j)]
        : [clamp(b.x0 - e.i), clamp(b.y0 - e.j), clamp(b.x1 - e.i), clamp(b.y1 - e.j)], 4 * next);
      data.set([b.random, KIND[b.kind], b.opening, b.piece], 4 * next + 4);
      next += 2;
    }
  }
  return { data, width: TABLE_WIDTH, height, slots, texels, probes, period: period ? [period[0], period[1]] : null };
}

/**
 * The brick at (x, y) as a shader reads the table: the wall's brick before openings
 * (`raw`), then the first entry of its cell (modulo a tileable wall's `period`) that
 * holds the point; the brick itself where its cell has none. For tests: the same steps as shaders/brick.glsl's wallLaid.
 */
export function tableLookup(t: OpeningsTable, raw: Brick, x: number, y: number, period: readonly [number, number] | null): { rect: [number, number, number, number]; random: number; kind: number; opening: number; piece: number } {
  const d = t.data;
  const [ki, kj] = period ? [raw.i - Math.floor(raw.i / period[0]) * period[0], raw.j - Math.floor(raw.j / period[1]) * period[1]] : [raw.i, raw.j];
  let s = tableSlot(ki, kj, t.slots), entry = -1;
  for (let n = 0; n < t.probes; n++) {
    if (d[4 * s + 3] === 0) break;
    if (d[4 * s] === ki && d[4 * s + 1] === kj) {
      entry = s;
      break;
    }
    s = (s + 1) & (t.slots - 1);
  }
  const own = { rect: [raw.x0, raw.y0, raw.x1, raw.y1] as [number, number, number, number], random: raw.random, kind: 0, opening: -1, piece: 0 };
  if (entry < 0) return own;
  const ax = x - raw.i, ay = y - raw.j, start = d[4 * entry + 2]!, count = d[4 * entry + 3]!;
  for (let n = 0; n < count; n++) {
    const k = 4 * (start + 2 * n);
    const [x0, y0, x1, y1] = [d[k]!, d[k + 1]!, d[k + 2]!, d[k + 3]!];
    if (ax >= x0 && ax < x1 && ay >= y0 && ay < y1) {
      const pick = (v: number, mine: number, origin: number) => (Math.abs(v) >= OWN ? mine : origin + v);
      return { rect: [pick(x0, raw.x0, raw.i), pick(y0, raw.y0, raw.j), pick(x1, raw.x1, raw.i), pick(y1, raw.y1, raw.j)], random: d[k + 4]!, kind: d[k + 5]!, opening: d[k + 6]!, piece: d[k + 7]! };
    }
  }
  return own;
}
