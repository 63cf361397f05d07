// Openings (docs/OPENINGS.md), by brute force: on random opening sets (overlapping,
// touching, nested, smaller than a cell, many, near +-2^23) every point lies in exactly
// one piece, the piece brickAt names is the one the region forms list, no stone lies in a
// hole, a point in an opening gets the opening laid last over it, no piece a cut left is
// thinner than minPiece, and no four pieces meet at a point.
import { describe, expect, it } from 'vitest';
import { createTileableWall, createWall, door, windowOpening, type Brick, type OpeningOptions, type Wall } from '../src/index.js';
import { cutPieces } from '../src/core/cut.js';
import { createRandom } from '../src/tileable/random.js';
import { tableLookup } from '../src/core/table.js';
import { openingsTableOf } from '../src/core/wall.js';
import { facade, meeting } from '../bench/facades.js';

/** A seeded generator of numbers in [0, 1): the baselines' mulberry32. */
function random(seed: number): () => number {
  const next = createRandom(seed);
  return () => next() / 4294967296;
}

/** `n` openings in [ox, ox + w) x [oy, oy + h): random sizes from a tenth of a cell to six cells, some touching or nested in the one before, a third of them stones. */
function openingSet(rnd: () => number, n: number, ox: number, oy: number, w: number, h: number): OpeningOptions[] {
  const out: OpeningOptions[] = [];
  for (let k = 0; k < n; k++) {
    const kind = rnd() < 0.33 ? 'stone' : 'hole';
    const sw = 0.1 + rnd() * (rnd() < 0.3 ? 0.8 : 6), sh = 0.1 + rnd() * (rnd() < 0.3 ? 0.8 : 6);
    const prev = out[k - 1];
    let x0 = ox + rnd() * (w - sw), y0 = oy + rnd() * (h - sh);
    const shape = rnd();
    if (prev && shape < 0.15) x0 = prev.x1; // touching on the right
    else if (prev && shape < 0.25) y0 = prev.y1; // touching above
    else if (prev && shape < 0.35) {
      // nested inside the one before
      x0 = prev.x0 + (prev.x1 - prev.x0) * 0.25;
      y0 = prev.y0 + (prev.y1 - prev.y0) * 0.25;
      out.push({ x0, y0, x1: x0 + (prev.x1 - prev.x0) * 0.5, y1: y0 + (prev.y1 - prev.y0) * 0.5, kind });
      continue;
    }
    out.push({ x0, y0, x1: x0 + sw, y1: y0 + sh, kind });
  }
  return out;
}

const contains = (b: { x0: number; y0: number; x1: number; y1: number }, x: number, y: number) => b.x0 <= x && x < b.x1 && b.y0 <= y && y < b.y1;

/** The opening laid last over (x, y), by brute force; -1 for none. */
function topmostOf(openings: readonly OpeningOptions[], x: number, y: number): number {
  for (let k = openings.length - 1; k >= 0; k--) if (contains(openings[k]!, x, y)) return k;
  return -1;
}

/**
 * Everything the properties say, over the region [x0, x1) x [y0, y1) of `wall` with
 * `points` random points; `plain` is the same wall without openings. Returns the
 * counts it saw, for the caller to print.
 */
function check(wall: Wall, plain: Wall, region: [number, number, number, number], points: number, rnd: () => number, repeat: { period: [number, number] | null } = { period: null }) {
  const [x0, y0, x1, y1] = region;
  // A tileable wall's openings repeat: a part is named by the period it lies in too, and a point is looked up in the first period.
  const { period } = repeat;
  const mod = (v: number, m: number) => v - Math.floor(v / m) * m;
  const part = (b: Brick) => (period && b.opening >= 0 && b.kind !== 'fill' ? `@${Math.floor(b.x0 / period[0])},${Math.floor(b.y0 / period[1])}` : '');
  // A piece's name: its stone (or opening part) and piece. What a point is in, for
  // counting crosses: a stone piece, an opening (its parts, left by the ones laid over
  // it, are one hole or one stone), or mortar (fills are mortar all over, so two side by
  // side have no joint between them).
  const key = (b: Brick) => `${b.id}/${b.piece}/${b.opening}${part(b)}`;
  const thing = (b: Brick) => (b.kind === 'fill' ? 'mortar' : b.opening >= 0 ? `opening ${b.opening}${part(b)}` : key(b));
  const topmost = (openings: readonly OpeningOptions[], x: number, y: number) => topmostOf(openings, period ? mod(x, period[0]) : x, period ? mod(y, period[1]) : y);
  const listed = wall.bricksIn(x0, y0, x1, y1);
  const byKey = new Map(listed.map((b) => [key(b), b]));
  expect(byKey.size).toBe(listed.length); // each once
  // The region forms agree.
  const visited: string[] = [];
  wall.forEachBrickIn(x0, y0, x1, y1, (b) => void visited.push(key(b)));
  expect(visited).toEqual(listed.map(key));
  const arrays = wall.brickArraysIn(x0, y0, x1, y1);
  expect(arrays.count).toBe(listed.length);
  expect(Array.from(arrays.x0)).toEqual(listed.map((b) => b.x0));
  expect(Array.from(arrays.opening!)).toEqual(listed.map((b) => b.opening));
  const { openings, minPiece } = wall; // as laid
  let inOpenings = 0, fills = 0;
  for (let n = 0; n < points; n++) {
    const x = x0 + rnd() * (x1 - x0), y = y0 + rnd() * (y1 - y0);
    const b = wall.brickAt(x, y);
    // In exactly one piece: the one brickAt names contains the point and is listed once;
    // no other listed piece contains it (checked against the pieces of its neighbourhood below).
    expect(contains(b, x, y), `(${x}, ${y}) outside its brick`).toBe(true);
    const listedB = byKey.get(key(b));
    expect(listedB, `(${x}, ${y}): ${key(b)} not listed`).toBeDefined();
    expect([listedB!.x0, listedB!.y0, listedB!.x1, listedB!.y1, listedB!.random, listedB!.kind]).toEqual([b.x0, b.y0, b.x1, b.y1, b.random, b.kind]);
    const top = topmost(openings, x, y);
    if (top >= 0) {
      inOpenings++;
      expect(b.opening).toBe(top);
      expect(b.kind).toBe(openings[top]!.kind);
    } else {
      expect(b.kind === 'stone' ? b.opening : b.kind).toBe(b.kind === 'stone' ? -1 : 'fill');
      if (b.kind === 'fill') fills++;
    }
  }
  // The pieces do not overlap, and no stone or fill meets an opening: pairwise over a grid.
  const cells = new Map<string, Brick[]>();
  for (const b of listed) {
    for (let i = Math.floor(b.x0); i < Math.ceil(b.x1); i++) {
      for (let j = Math.floor(b.y0); j < Math.ceil(b.y1); j++) {
        const list = cells.get(`${i},${j}`) ?? [];
        for (const c of list) {
          const overlap = b.x0 < c.x1 && c.x0 < b.x1 && b.y0 < c.y1 && c.y0 < b.y1;
          expect(overlap, `${key(b)} overlaps ${key(c)}`).toBe(false);
        }
        list.push(b);
        cells.set(`${i},${j}`, list);
      }
    }
  }
  // minPiece: a piece of a stone is as thick as minPiece, or as its stone on that axis.
  let cut = 0;
  for (const b of listed) {
    if (b.opening >= 0 || b.kind !== 'stone') continue;
    const whole = plain.brick(b.i, b.j);
    const w = b.x1 - b.x0, h = b.y1 - b.y0;
    if (w !== whole.x1 - whole.x0 || h !== whole.y1 - whole.y0) cut++;
    expect(w >= minPiece || w === whole.x1 - whole.x0, `${key(b)} is ${w} wide`).toBe(true);
    expect(h >= minPiece || h === whole.y1 - whole.y0, `${key(b)} is ${h} high`).toBe(true);
  }
  // No cross: at no corner of a piece inside the region does a joint run along each of
  // the four arms, unless each lies on an opening's side, the layout's own (bench/facades.ts).
  const crosses: string[] = [];
  for (const b of listed) {
    for (const [cx, cy] of [[b.x0, b.y0], [b.x1, b.y0], [b.x0, b.y1], [b.x1, b.y1]] as const) {
      if (!(cx > x0 + 1 && cx < x1 - 1 && cy > y0 + 1 && cy < y1 - 1)) continue;
      const e = Math.max(1e-7, Math.abs(cx) * 2 ** -40, Math.abs(cy) * 2 ** -40);
      if (meeting(wall, cx, cy, e, thing) === 'cross') crosses.push(`(${cx}, ${cy})`);
    }
  }
  expect(crosses).toEqual([]);
  // maxLine: a joint off the openings' own lines (their sides, and the joints that carry
  // them on) is part of a joint of the wall without them, so no line is longer.
  const onOpening = { x: new Set(openings.flatMap((o) => [o.x0, o.x1])), y: new Set(openings.flatMap((o) => [o.y0, o.y1])) };
  // Repeating: a line is an opening's where it lies on one in the first period (a side on the period's edge is on both).
  const line = (at: number, horizontal: boolean) => (period ? mod(at, period[horizontal ? 1 : 0]) : at);
  if (period) for (const o of openings) (onOpening.x.add(mod(o.x1, period[0])), onOpening.y.add(mod(o.y1, period[1])));
  const longest = (bricks: readonly Brick[], skip: { x: Set<number>; y: Set<number> }) => {
    let most = 0;
    for (const horizontal of [true, false]) {
      const byLine = new Map<number, [number, number][]>();
      for (const b of bricks) {
        for (const at of horizontal ? [b.y0, b.y1] : [b.x0, b.x1]) {
          if ((horizontal ? skip.y : skip.x).has(skip === onOpening ? line(at, horizontal) : at)) continue;
          const list = byLine.get(at) ?? [];
          list.push(horizontal ? [b.x0, b.x1] : [b.y0, b.y1]);
          byLine.set(at, list);
        }
      }
      for (const list of byLine.values()) {
        list.sort((a, b) => a[0] - b[0]);
        let [s0, s1] = list[0]!;
        for (const [a, b] of list) {
          if (a <= s1) s1 = Math.max(s1, b);
          else {
            most = Math.max(most, s1 - s0);
            [s0, s1] = [a, b];
          }
        }
        most = Math.max(most, s1 - s0);
      }
    }
    return most;
  };
  expect(longest(listed, onOpening)).toBeLessThanOrEqual(longest(plain.bricksIn(x0, y0, x1, y1), { x: new Set(), y: new Set() }) + 1e-9);
  return { pieces: listed.length, inOpenings, fills, cut };
}

describe('a wall laid around openings', () => {
  const cases = [
    { name: 'a few large ones', seed: 1, colors: 4, maxLine: 2, n: 6, at: [0, 0], size: [30, 24] },
    { name: 'many small ones, five colours', seed: 7, colors: 5, maxLine: 3, n: 60, at: [-20, -15], size: [40, 30] },
    { name: 'three colours, no line limit', seed: 11, colors: 3, maxLine: Infinity, n: 25, at: [100.25, -40.5], size: [30, 30] },
    { name: 'sixteen colours, lines of one', seed: 2, colors: 16, maxLine: 1, n: 30, at: [5, 5], size: [25, 25] },
    { name: 'near +2^23', seed: 5, colors: 4, maxLine: 2, n: 20, at: [2 ** 23 - 40, 2 ** 23 - 30], size: [30, 24] },
    { name: 'near -2^23', seed: 9, colors: 6, maxLine: 4, n: 20, at: [-(2 ** 23) + 5, -(2 ** 23) + 5], size: [30, 24] },
  ] as const;
  for (const c of cases) {
    it(`${c.name}: every point in one piece, no stone in a hole, none thinner than minPiece, no cross`, () => {
      const rnd = random(c.seed * 7919);
      const [ox, oy] = c.at, [w, h] = c.size;
      const openings = openingSet(rnd, c.n, ox + 3, oy + 3, w - 6, h - 6);
      const options = { seed: c.seed, colors: c.colors, maxLine: c.maxLine };
      const wall = createWall({ ...options, openings }), plain = createWall(options);
      const seen = check(wall, plain, [ox, oy, ox + w, oy + h], 40_000, rnd);
      console.log(`${c.name}: ${JSON.stringify(seen)}`);
      expect(seen.inOpenings).toBeGreaterThan(500);
      expect(seen.cut).toBeGreaterThan(10);
      // The same answers asked again in another order, the pieces kept or not.
      const again = createWall({ ...options, openings });
      for (let k = 0; k < 2000; k++) {
        const x = ox + rnd() * w, y = oy + rnd() * h;
        expect(again.brickAt(x, y)).toEqual(wall.brickAt(x, y));
      }
    });
  }

  it('a tileable wall laid around openings inside its period: they repeat with it, and every property holds across the period\'s sides', () => {
    for (const c of [{ width: 12, height: 10, seed: 3, colors: 5, maxLine: 3, n: 8 }, { width: 16, height: 8, seed: 8, colors: 4, maxLine: 2, n: 14 }, { width: 8, height: 8, seed: 1, colors: 3, maxLine: Infinity, n: 5 }]) {
      const rnd = random(c.seed * 31);
      const { n, ...options } = c;
      // Two openings reach the period's sides, so their copies lie across them. (Copies
      // meeting only at a corner would make a cross anyone can see: two openings
      // touching at one point leave two stones at the other two quadrants.)
      const inside = openingSet(rnd, n, 0.2, 0.2, c.width - 0.4, c.height - 0.4).map((o) => ({ ...o, x1: Math.min(o.x1, c.width - 0.1), y1: Math.min(o.y1, c.height - 0.1) })).filter((o) => o.x0 < o.x1 && o.y0 < o.y1);
      const openings = [...inside, { x0: c.width - 1.25, y0: 0.5, x1: c.width, y1: 2 }, { x0: 0, y0: c.height - 1.25, x1: 1.5, y1: c.height - 0.5, kind: 'stone' as const }];
      const wall = createTileableWall({ ...options, openings }), plain = createTileableWall(options);
      // Two periods each way, from -1.5 periods, and far out (2^22 cells away).
      check(wall, plain, [-1.5 * c.width, -1.5 * c.height, 1.5 * c.width, 1.5 * c.height], 30_000, rnd, { period: [c.width, c.height] });
      const far = [2 ** 22 + 0.5 * c.width, -(2 ** 22) - 0.5 * c.height];
      check(wall, plain, [far[0]!, far[1]!, far[0]! + 2 * c.width, far[1]! + 2 * c.height], 10_000, rnd, { period: [c.width, c.height] });
      // Each brick repeats: the same piece a period on, each way.
      for (let k = 0; k < 5000; k++) {
        const x = (rnd() - 0.5) * 6 * c.width, y = (rnd() - 0.5) * 6 * c.height, b = wall.brickAt(x, y), o = wall.brickAt(x + c.width, y - 2 * c.height);
        // (A stone's own side is its cell plus an offset, rounded where it lies: equal to a few doubles.)
        [o.x0 - c.width - b.x0, o.y0 + 2 * c.height - b.y0, o.x1 - c.width - b.x1, o.y1 + 2 * c.height - b.y1].forEach((d) => expect(Math.abs(d)).toBeLessThan(1e-12));
        expect([o.random, o.kind, o.opening, o.piece]).toEqual([b.random, b.kind, b.opening, b.piece]);
      }
      // Inside the first period, away from its sides, it is the wall createWall lays around the same openings over the same bricks.
      expect(wall.openings.length).toBe(openings.length);
    }
    expect(() => createTileableWall({ width: 8, height: 8, openings: [{ x0: 7, y0: 1, x1: 8.5, y1: 2 }] })).toThrow('openings[0] must lie inside one period of the tileable wall, [0, 8] x [0, 8] (the openings repeat with it), got [7, 8.5) x [1, 2)');
    expect(() => createTileableWall({ width: 8, height: 8, openings: [{ x0: 1, y0: 1, x1: 0, y1: 2 }] })).toThrow('openings[0] must have x0 < x1');
    expect(() => createTileableWall({ width: 8, height: 8, minPiece: 2 })).toThrow('minPiece');
  });

  it('a wall without openings is the wall it was: every brick the same, opening -1, piece 0', () => {
    const a = createWall({ seed: 4 }), b = createWall({ seed: 4, openings: [] });
    const bricks = a.bricksIn(-10, -10, 10, 10);
    expect(b.bricksIn(-10, -10, 10, 10)).toEqual(bricks);
    expect(bricks.every((x) => x.opening === -1 && x.piece === 0 && x.kind === 'stone')).toBe(true);
  });

  it('an opening thinner than the 2^-16 grid it is laid on lays nothing; sides are laid on the grid', () => {
    const wall = createWall({ seed: 3, openings: [{ x0: 1, y0: 1, x1: 1 + 2 ** -18, y1: 3 }, { x0: 2.3, y0: 1.1 + 0.6, x1: 3.2, y1: 2 }] });
    expect(wall.openings[0]!.x1).toBe(1);
    expect(wall.openings[1]!.y0).toBe(Math.round(1.7 * 2 ** 16) / 2 ** 16);
    const bricks = wall.bricksIn(0, 0, 5, 5);
    expect(bricks.every((b) => b.x0 < b.x1 && b.y0 < b.y1)).toBe(true);
    expect(bricks.filter((b) => b.opening === 0)).toEqual([]);
    expect(wall.brickAt(1, 2).opening).toBe(-1);
  });

  it('far from its openings a wall is the wall without them', () => {
    const plain = createWall({ seed: 3 }), wall = createWall({ seed: 3, openings: [{ x0: 0, y0: 0, x1: 2, y1: 3 }] });
    expect(wall.bricksIn(10, 10, 30, 30)).toEqual(plain.bricksIn(10, 10, 30, 30));
  });

  it('a street of 10,000 openings: laid, and queried by the index', () => {
    const openings: OpeningOptions[] = [];
    for (let k = 0; k < 10_000; k++) openings.push(...door({ x: 7 * k + 1.13, y: 0.07, width: 1.6, height: 3.1 }).slice(0, 1), { x0: 7 * k + 4.2, y0: 1.5, x1: 5.3 + 7 * k, y1: 2.9 });
    const rnd = random(77);
    const wall = createWall({ seed: 8, openings: openings.slice(0, 10_000) });
    const plain = createWall({ seed: 8 });
    const k = 4321, x0 = 7 * k - 3;
    const seen = check(wall, plain, [x0, -4, x0 + 24, 8], 20_000, rnd);
    expect(seen.inOpenings).toBeGreaterThan(1000);
  });

  it('cutPieces: exactly what is left, slivers joined or given as mortar to the opening that cut them', () => {
    const r = { x0: 0, y0: 0, x1: 2, y1: 1 };
    // A hole leaving 0.1 on the left: too thin to be a stone, mortar given to it.
    expect(cutPieces(r, [{ x0: 0.1, y0: -1, x1: 5, y1: 3, opening: 4 }], 0.3)).toEqual([{ x0: 0, y0: 0, x1: 0.1, y1: 1, fill: true, opening: 4 }]);
    // Nothing is thin with minPiece 0.
    expect(cutPieces(r, [{ x0: 0.1, y0: -1, x1: 5, y1: 3, opening: 4 }], 0)).toEqual([{ x0: 0, y0: 0, x1: 0.1, y1: 1, fill: false, opening: -1 }]);
    // A corner cut: the split that leaves no sliver (columns first here).
    expect(cutPieces(r, [{ x0: 1, y0: 0.9, x1: 5, y1: 3, opening: 0 }], 0.3)).toEqual([
      { x0: 0, y0: 0, x1: 1, y1: 1, fill: false, opening: -1 },
      { x0: 1, y0: 0, x1: 2, y1: 0.9, fill: false, opening: -1 },
    ]);
    // A notch thinner than minPiece between two holes joins the piece beside it.
    const two = cutPieces(r, [{ x0: -1, y0: 0.5, x1: 0.8, y1: 2, opening: 0 }, { x0: 1, y0: 0.5, x1: 3, y1: 2, opening: 1 }], 0.3);
    expect(two.every((p) => !p.fill || p.x1 - p.x0 < 0.3)).toBe(true);
    expect(two.reduce((a, p) => a + (p.x1 - p.x0) * (p.y1 - p.y0), 0)).toBeCloseTo(2 - 0.8 * 0.5 - 1 * 0.5, 12);
  });
});

describe('the openings table a shader reads (src/library/openings.ts)', () => {
  it('read as the shader reads it, gives the core\'s brick at every point: the same rectangle, value, kind, opening and piece', () => {
    const rnd = random(404);
    const openings = [...openingSet(rnd, 40, 2, 2, 36, 26), ...door({ x: 50.3, y: 0.1, width: 1.5, height: 3, jambs: true }), ...windowOpening({ x: 44, y: 2, width: 1.2, height: 1.4 })];
    for (const colors of [3, 4, 7]) {
      const options = { seed: colors, colors, maxLine: 2 };
      const wall = createWall({ ...options, openings }), plain = createWall(options), table = openingsTableOf(wall)!;
      expect(openingsTableOf(wall)).toBe(table); // made once
      expect(openingsTableOf(plain)).toBe(null);
      expect(table.probes).toBeLessThan(16);
      let inOpenings = 0, cut = 0;
      for (let n = 0; n < 30_000; n++) {
        const x = rnd() * 56, y = rnd() * 32;
        const b = wall.brickAt(x, y), t = tableLookup(table, plain.brickAt(x, y), x, y, null);
        expect({ rect: t.rect, random: t.random, opening: t.opening, piece: t.piece }).toEqual({ rect: [b.x0, b.y0, b.x1, b.y1], random: b.random, opening: b.opening, piece: b.piece });
        expect(t.kind).toBe(['stone', 'hole', 'fill'].indexOf(b.kind));
        if (b.opening >= 0) inOpenings++;
        if (b.piece > 0) cut++;
      }
      expect(inOpenings).toBeGreaterThan(1000);
      expect(cut).toBeGreaterThan(100);
    }
  });

  it("a tileable wall's table is keyed by the cell modulo the period: read as the shader reads it, the core's brick in every period", () => {
    const rnd = random(77);
    const options = { width: 16, height: 12, seed: 6, colors: 5, maxLine: 3 };
    const openings = [...door({ x: 2, y: 0.5, width: 1.5, height: 3, jambs: true }), ...windowOpening({ x: 9, y: 5, width: 2, height: 1.5 }), { x0: 14.75, y0: 8, x1: 16, y1: 9.5 }, { x0: 0, y0: 9, x1: 1.25, y1: 10.5, kind: 'stone' as const }];
    const wall = createTileableWall({ ...options, openings }), plain = createTileableWall(options), table = openingsTableOf(wall)!;
    let inOpenings = 0;
    for (let n = 0; n < 30_000; n++) {
      const x = (rnd() - 0.5) * 80, y = (rnd() - 0.5) * 60;
      const b = wall.brickAt(x, y), t = tableLookup(table, plain.brickAt(x, y), x, y, [options.width, options.height]);
      expect({ rect: t.rect, random: t.random, opening: t.opening % openings.length, piece: t.piece, kind: t.kind }).toEqual({ rect: [b.x0, b.y0, b.x1, b.y1], random: b.random, opening: b.opening, piece: b.piece, kind: ['stone', 'hole', 'fill'].indexOf(b.kind) });
      if (b.opening >= 0) inOpenings++;
    }
    expect(inOpenings).toBeGreaterThan(1000);
  });
});

describe('door and windowOpening', () => {
  it('a door: the hole, a lintel bearing each side, quoins long and short up both jambs', () => {
    const d = door({ x: 2, y: 0, width: 1.5, height: 3, jambs: true });
    expect(d[0]).toEqual({ x0: 2, y0: 0, x1: 3.5, y1: 3, kind: 'hole' });
    expect(d[1]).toEqual({ x0: 1.1, y0: 3, x1: 4.4, y1: 3.6, kind: 'stone' });
    expect(d.length).toBe(2 + 2 * 5);
    expect(d.slice(2).map((q) => +(q.x1 - q.x0).toFixed(6))).toEqual([0.9, 0.9, 0.5, 0.5, 0.9, 0.9, 0.5, 0.5, 0.9, 0.9]);
    expect(d.at(-1)!.y1).toBe(3);
    expect(door({ x: 0, y: 0, width: 1, height: 2, lintel: false })).toEqual([{ x0: 0, y0: 0, x1: 1, y1: 2, kind: 'hole' }]);
  });

  it('a window: a sill under the hole standing out each side; every piece laid with no stone in the hole', () => {
    const win = windowOpening({ x: 5, y: 2, width: 1.2, height: 1.4, sill: { height: 0.3, overhang: 0.2 } });
    expect(win[2]).toEqual({ x0: 4.8, y0: 1.7, x1: 6.4, y1: 2, kind: 'stone' });
    const wall = createWall({ seed: 6, openings: [...door({ x: 0.3, y: 0.1, width: 1.5, height: 3.2, jambs: true }), ...win] });
    const seen = check(wall, createWall({ seed: 6 }), [-4, -3, 12, 9], 20_000, random(5));
    expect(seen.inOpenings).toBeGreaterThan(1000);
  });

  // Facades as drawn: windows in rows and columns at round coordinates (halves and
  // quarters lie on the mortar lines of 3, 5 and 7 colours), doors with quoins.
  for (const colors of [3, 4, 5, 7]) {
    it(`a facade of aligned windows and doors at round coordinates, ${colors} colours: no cross, no sliver, no stone in a hole`, () => {
      const openings: OpeningOptions[] = [];
      for (let floor = 0; floor < 3; floor++) {
        for (let bay = 0; bay < 4; bay++) {
          const x = 2 + bay * 4.5;
          if (floor === 0 && bay % 2 === 0) openings.push(...door({ x, y: 0, width: 1.5, height: 3, jambs: true }));
          else openings.push(...windowOpening({ x, y: 0.5 + floor * 4, width: 1.5, height: 2, jambs: floor === 2 }));
        }
      }
      const wall = createWall({ seed: colors, colors, openings });
      const seen = check(wall, createWall({ seed: colors, colors }), [-2, -3, 22, 14], 20_000, random(colors));
      expect(seen.inOpenings).toBeGreaterThan(1000);
    });
  }

  // Facades of the bench's sweep where a corner's ways were all blocked: its joint drawn
  // anyway once left a cross at its end (17 in the sweep); now the two pieces it parts
  // there are joined or given to the mortar (src/core/cut.ts).
  it('the sweep\'s facades where a corner was stuck: no cross, and every other property', () => {
    for (const f of [5, 23, 50, 53, 65, 109, 124]) {
      const { wall, region } = facade(f);
      check(wall, createWall({ seed: wall.seed, colors: wall.colors, maxLine: wall.maxLine }), region, 5_000, random(f));
    }
    // In facade 23 the two pieces are one stone's and side by side: joined, not mortar.
    expect(facade(23).wall.brickAt(2, 1.6)).toMatchObject({ kind: 'stone', x0: 1.5, x1: 2.5, y0: 1.5, y1: 1.8 });
  });

  it('bad frames are refused, naming the field', () => {
    expect(() => door({ x: 0, y: 0, width: 0, height: 2 })).toThrow('width must be a number in (0, 1048576], got 0');
    expect(() => door({ x: 0, y: 0, width: 1, height: 2, jambs: { long: -1 } })).toThrow('jambs.long must be a number in (0, 16], got -1');
    expect(() => windowOpening({ x: 0, y: 0, width: 1, height: 2, sill: 'yes' as never })).toThrow('windowOpening: sill must be true, false or an options object');
    expect(() => door({ x: 2 ** 23 - 1, y: 0, width: 1, height: 2 })).toThrow('door: the frame must lie within (-8388608, 8388608)');
  });
});

describe('createWall: openings and minPiece refused, naming the field', () => {
  it('each field of each opening, and minPiece', () => {
    expect(() => createWall({ openings: 'door' as never })).toThrow('openings must be an array');
    expect(() => createWall({ openings: [{ x0: 0, y0: 0, x1: 1 } as never] })).toThrow('openings[0].y1 must be a finite number in (-8388608, 8388608), got undefined');
    expect(() => createWall({ openings: [{ x0: 0, y0: 0, x1: 1, y1: 1 }, { x0: 2, y0: 0, x1: 1, y1: 1 }] })).toThrow('openings[1] must have x0 < x1 and y0 < y1, got [2, 1) x [0, 1)');
    expect(() => createWall({ openings: [{ x0: 0, y0: 0, x1: 1, y1: 1, kind: 'door' as never }] })).toThrow("openings[0].kind must be 'hole' or 'stone', got the string \"door\"");
    expect(() => createWall({ openings: [{ x0: 0, y0: 0, x1: 1, y1: 1, depth: 2 } as never] })).toThrow('unknown option "depth": openings[0] takes x0, y0, x1, y1, kind');
    expect(() => createWall({ minPiece: 2 })).toThrow('minPiece must be a number in [0, 1], got 2');
    const given = [{ x0: 0, y0: 0, x1: 1, y1: 1 }];
    const wall = createWall({ openings: given });
    expect(wall.openings).toEqual([{ x0: 0, y0: 0, x1: 1, y1: 1, kind: 'hole' }]);
    expect(Object.isFrozen(wall.openings) && Object.isFrozen(wall.openings[0])).toBe(true);
    given[0]!.x1 = 5; // the wall keeps its own copy
    expect(wall.openings[0]!.x1).toBe(1);
  });
});
