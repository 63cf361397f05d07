// The core's answers for the conformance pages: a shader's float read-back (GLSL drawn
// into a float target, WGSL written to a storage buffer) compared with the TypeScript
// core, cell by cell and pixel by pixel, the same way for both languages.
import { createWall } from '../src/index.js';
import { hashKey } from '../src/core/hash.js';
import { dappingFor } from '../src/core/dapping.js';
import { solveBlock } from '../src/core/tiling.js';
import { BLOCK_SLOTS, hSlot, vSlot } from '../src/core/slots.js';

/** size x size cells from `origin`; `specialised`: the program compiled for maxLine's dapping kind. */
export interface TileCase { origin: [number, number]; size: number; seed: number; colors: number; maxLine: number; specialised?: boolean }

/** wallTile's (bottom, top, left, right) per cell, row by row, against the core: cells that differ (all four edges compared). */
export function compareTiles(c: TileCase, px: Float32Array): { total: number; mismatches: number; first: string } {
  const t = { colors: c.colors, dapping: dappingFor(c.maxLine), key: hashKey(c.seed, 0) };
  const e = new Int8Array(BLOCK_SLOTS);
  let mismatches = 0, first = '';
  let bx = NaN, by = NaN;
  for (let y = 0; y < c.size; y++) {
    for (let x = 0; x < c.size; x++) {
      const i = c.origin[0] + x, j = c.origin[1] + y;
      if (i >> 1 !== bx || j >> 1 !== by) {
        bx = i >> 1;
        by = j >> 1;
        solveBlock(t, bx, by, e, 0);
      }
      const col = i - 2 * bx, row = j - 2 * by;
      const want = [e[hSlot(col, row)], e[hSlot(col, row + 1)], e[vSlot(col, row)], e[vSlot(col + 1, row)]];
      const k = 4 * (y * c.size + x);
      if (want.some((w, n) => w !== px[k + n])) {
        if (!mismatches) first = `cell (${i}, ${j}): gpu ${[...px.subarray(k, k + 4)]} cpu ${want}`;
        mismatches++;
      }
    }
  }
  return { total: c.size * c.size, mismatches, first };
}

/** Queries at the centres of size x size pixels `scale` cells wide, from origin + offset. */
export interface BrickCase { origin: [number, number]; offset: [number, number]; scale: number; size: number; seed: number; colors: number; maxLine: number }

/** wallBrickAt's rect and (cell, random, distance) per pixel against brickAt: identity, random and rectangle. */
export function compareBricks(c: BrickCase, rect: Float32Array, ids: Float32Array): { total: number; mismatches: number; worstDistance: number; first: string } {
  const wall = createWall({ seed: c.seed, colors: c.colors, maxLine: c.maxLine });
  let mismatches = 0, worstDistance = 0, first = '';
  for (let y = 0; y < c.size; y++) {
    for (let x = 0; x < c.size; x++) {
      const lx = c.offset[0] + (x + 0.5) * c.scale, ly = c.offset[1] + (y + 0.5) * c.scale;
      const b = wall.brickAt(c.origin[0] + lx, c.origin[1] + ly);
      const k = 4 * (y * c.size + x);
      const same =
        ids[k] === b.i && ids[k + 1] === b.j && ids[k + 2] === b.random &&
        Math.abs(rect[k]! - (b.x0 - c.origin[0])) < 1e-3 && Math.abs(rect[k + 1]! - (b.y0 - c.origin[1])) < 1e-3 &&
        Math.abs(rect[k + 2]! - (b.x1 - c.origin[0])) < 1e-3 && Math.abs(rect[k + 3]! - (b.y1 - c.origin[1])) < 1e-3;
      if (!same) {
        if (!mismatches) first = `pixel (${x}, ${y}) at (${lx}, ${ly}): gpu ${[...rect.subarray(k, k + 4)]} ${[...ids.subarray(k, k + 3)]} cpu ${[b.x0, b.y0, b.x1, b.y1, b.i, b.j, b.random]}`;
        mismatches++;
        worstDistance = Math.max(worstDistance, b.distance);
      }
    }
  }
  return { total: c.size * c.size, mismatches, worstDistance, first };
}
