/**
 * A tileable wall laid around openings inside one period (docs/OPENINGS.md, "Tileable
 * walls"): the openings repeat with the wall. The core lays them, copied into the eight
 * periods around the first, over the tileable wall's bricks; a query is then asked in
 * the first period and its answer moved back by the whole periods it was moved. Every
 * brick the first period's stones meet lies in those nine, so each cut there is the
 * cut the repetition asks for, and a stone across the period's side is cut the same
 * seen from either side (its neighbours repeat too).
 */
import { arraysOf, checkRegion, tableOf, wallFrom, type BrickArrays, type Wall } from '../core/wall.js';
import { buildTable } from '../core/table.js';
import { layOpenings, settle, type Opening } from '../core/opening.js';
import type { Brick, BrickParams } from '../core/brick.js';

/** `openings` (checked by createWall's rules) when each lies inside one period [0, width) x [0, height); RangeError naming the first that does not. */
export function checkInPeriod(openings: readonly Opening[], width: number, height: number): readonly Opening[] {
  openings.forEach((o, k) => {
    if (!(o.x0 >= 0 && o.y0 >= 0 && o.x1 <= width && o.y1 <= height)) {
      throw new RangeError(`openings[${k}] must lie inside one period of the tileable wall, [0, ${width}] x [0, ${height}] (the openings repeat with it), got [${o.x0}, ${o.x1}) x [${o.y0}, ${o.y1})`);
    }
  });
  return openings;
}

/**
 * The queries of a width x height tileable wall (brick parameters `p`) laid around
 * `openings` inside its first period, repeating with it: the core's answer at (x, y) is
 * the one at (x, y) moved into [0, width) x [0, height), moved back.
 */
export function laidPeriodic(seed: number, colors: number, maxLine: number, p: BrickParams, width: number, height: number, openings: readonly Opening[], minPiece: number): Wall {
  const n = openings.length;
  // The first period's openings first (their indices are the given ones), then the eight copies around it.
  const copies: Opening[] = [...openings];
  for (const [dx, dy] of [[-1, -1], [0, -1], [1, -1], [-1, 0], [1, 0], [-1, 1], [0, 1], [1, 1]] as const) {
    for (const o of openings) copies.push({ ...o, x0: o.x0 + dx * width, x1: o.x1 + dx * width, y0: o.y0 + dy * height, y1: o.y1 + dy * height });
  }
  const laid = layOpenings(settle(copies, p.offsets), minPiece, seed)!;
  const base = wallFrom(seed, colors, maxLine, p, laid, minPiece), plain = wallFrom(seed, colors, maxLine, p);
  const shiftOf = (v: number, period: number) => Math.floor(v / period) * period;

  /**
   * Brick `r` of `base` in the first period, moved by (X, Y) into `out`: a side of a
   * stone's own is the stone's where it lies (named by its cell, exact as the core
   * computes it there), a side an opening made moves by the whole periods (on the
   * openings' 2^-16 grid, exactly); the opening's index is its own, not a copy's.
   */
  function moved(r: Brick, X: number, Y: number, out: Brick): Brick {
    Object.assign(out, r);
    if (r.opening >= 0) out.opening = r.opening % n;
    if (X === 0 && Y === 0) return out;
    if (r.opening < 0 || r.kind === 'fill') {
      const here = plain.brick(r.i, r.j), there = plain.brick(r.i + X, r.j + Y);
      out.x0 = r.x0 === here.x0 ? there.x0 : r.x0 + X;
      out.x1 = r.x1 === here.x1 ? there.x1 : r.x1 + X;
      out.y0 = r.y0 === here.y0 ? there.y0 : r.y0 + Y;
      out.y1 = r.y1 === here.y1 ? there.y1 : r.y1 + Y;
      out.i = there.i;
      out.j = there.j;
      out.id = there.id;
    } else {
      out.x0 = r.x0 + X;
      out.x1 = r.x1 + X;
      out.y0 = r.y0 + Y;
      out.y1 = r.y1 + Y;
      out.i = Math.floor(out.x0);
      out.j = Math.floor(out.y0);
    }
    return out;
  }

  /** The brick at (x, y) into `out` (its u, v, distance those of the point). */
  function at(x: number, y: number, out: Brick): Brick {
    const X = shiftOf(x, width), Y = shiftOf(y, height);
    moved(base.brickAt(x - X, y - Y), X, Y, out);
    out.u = (x - out.x0) / (out.x1 - out.x0);
    out.v = (y - out.y0) / (out.y1 - out.y0);
    out.distance = Math.min(x - out.x0, out.x1 - x, y - out.y0, out.y1 - y);
    return out;
  }

  /** Each brick meeting [x0, x1) x [y0, y1), once: the region cut at the periods' sides, each part asked in the first period and moved back. */
  function scan(what: string, x0: number, y0: number, x1: number, y1: number, emit: (b: Brick) => void): number {
    checkRegion(what, x0, y0, x1, y1);
    if (!(x0 < x1 && y0 < y1)) return 0;
    const seen = new Set<string>(), b = { ...base.brick(0, 0) };
    let count = 0;
    for (let Y = shiftOf(y0, height); Y < y1; Y += height) {
      for (let X = shiftOf(x0, width); X < x1; X += width) {
        const a = Math.max(x0, X) - X, c = Math.min(x1, X + width) - X, d = Math.max(y0, Y) - Y, e = Math.min(y1, Y + height) - Y;
        base.forEachBrickIn(a, d, c, e, (r) => {
          moved(r, X, Y, b);
          // A stone across a period's side is met from both sides; an opening's part lies in one period.
          if (b.opening < 0 || b.kind === 'fill') {
            const key = `${b.id}/${b.piece}`;
            if (seen.has(key)) return;
            seen.add(key);
          }
          emit(b);
          count++;
        });
      }
    }
    return count;
  }

  const wall: Wall = {
    seed,
    colors,
    maxLine,
    openings: Object.freeze(laid.openings.slice(0, n)),
    minPiece,
    h: plain.h,
    v: plain.v,
    tile: plain.tile,
    // The plain wall checks the point (a RangeError naming it) and gives the record's fields.
    brickAt: (x, y) => at(x, y, { ...plain.brickAt(x, y) }),
    brickInto(x, y, out) {
      // The plain wall checks the point and the record (frozen, trapped) and writes it first.
      plain.brickInto(x, y, out);
      return at(x, y, out);
    },
    brick(i, j) {
      // The plain wall checks i and j (a RangeError naming them) and gives the record's fields.
      const own = plain.brick(i, j);
      const X = shiftOf(i, width), Y = shiftOf(j, height);
      return moved(base.brick(i - X, j - Y), X, Y, own);
    },
    bricksIn(x0, y0, x1, y1) {
      const out: Brick[] = [];
      scan('bricksIn', x0, y0, x1, y1, (b) => out.push({ ...b }));
      return out;
    },
    forEachBrickIn(x0, y0, x1, y1, visit) {
      if (typeof visit !== 'function') return plain.forEachBrickIn(x0, y0, x1, y1, visit);
      const lent = { ...base.brick(0, 0) };
      return scan('forEachBrickIn', x0, y0, x1, y1, (b) => visit(Object.assign(lent, b)));
    },
    brickArraysIn(x0, y0, x1, y1): BrickArrays {
      const all: Brick[] = [];
      scan('brickArraysIn', x0, y0, x1, y1, (b) => all.push({ ...b }));
      return arraysOf(all);
    },
  };
  tableOf(wall, () => buildTable({ laid: wall, plain, period: [width, height] }));
  return wall;
}
