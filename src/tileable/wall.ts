/**
 * A tileable wall (docs/BASELINES.md, "The tileable wall"): the period of torus.ts for a
 * width x height period (period.ts), with the procedural wall's queries on the whole
 * plane. Its blocks feed the same brick code through the wall's table (2 x 2 cells, as
 * the procedural solve gives them), each taken at its position modulo the period, so
 * every query of the core's wall answers here too, periodically:
 * tile(i + width, j) = tile(i, j + height) = tile(i, j).
 */
import { wallFrom, type Wall } from '../core/wall.js';
import { createBlocks } from '../core/blocks.js';
import { brickParams } from '../core/brick.js';
import { dappingFor } from '../core/dapping.js';
import { hashKey } from '../core/hash.js';
import { BLOCK_SLOTS } from '../core/slots.js';
import { blockSlots, createPeriod, type Period, type TileableWallOptions } from './period.js';
import type { EdgeGrid } from './grid.js';
import { checkInPeriod, laidPeriodic } from './laid.js';
import { checkMinPiece, checkOpenings, type Opening, type OpeningOptions } from '../core/opening.js';
import { checkOptions } from '../core/check.js';

export { PERIOD_MAX, type TileableWallOptions } from './period.js';

/** A wall that repeats every width x height cells; `blocks`: its 12 colours per 2 x 2 block, row by row (what the renderer uploads). */
export interface TileableWall extends Wall, Period {}

/** Options of createTileableWall: the period's, and openings inside it that repeat with it (docs/OPENINGS.md, "Tileable walls"). */
export interface CreateTileableWallOptions extends TileableWallOptions {
  /** Holes and set stones, as createWall's, each inside [0, width] x [0, height]; default none. */
  openings?: readonly OpeningOptions[] | undefined;
  /** As createWall's; default MIN_PIECE. */
  minPiece?: number | undefined;
}

/** Creates a tileable wall, laid around `openings` if any (repeating with it); throws RangeError naming the option, its range and why, on bad input. */
export function createTileableWall(options: CreateTileableWallOptions): TileableWall {
  const o = checkOptions('createTileableWall', options, ['width', 'height', 'seed', 'colors', 'maxLine', 'openings', 'minPiece'], 'an options object { width, height, seed, colors, maxLine, openings, minPiece }');
  const { openings, minPiece, ...period } = o;
  const list = openings === undefined ? [] : checkOpenings(openings);
  const least = checkMinPiece(minPiece);
  const p = createPeriod(period as TileableWallOptions);
  return list.length ? laidOfPeriod(p, checkInPeriod(list, p.width, p.height), least) : wallOfPeriod(p);
}

/** The wall of any periodic grid of even sides (the baselines' tests), its brick values those of `seed`. */
export function wallOfGrid(g: EdgeGrid, seed: number, maxLine: number): TileableWall {
  return wallOfPeriod({ width: g.width, height: g.height, seed, colors: g.colors, maxLine, blocks: blockSlots(g) });
}

/** The brick parameters of a period's blocks: the procedural wall's brick code over them, each block taken at its position modulo the period. */
function periodParams(p: Period) {
  const { width, height, seed, colors, maxLine, blocks: slots } = p;
  const bw = width / 2, bh = height / 2;
  const solve = (bx: number, by: number, e: Int8Array, at: number) => {
    const k = ((((by % bh) + bh) % bh) * bw + (((bx % bw) + bw) % bw)) * BLOCK_SLOTS;
    for (let n = 0; n < BLOCK_SLOTS; n++) e[at + n] = slots[k + n]!;
  };
  const blocks = createBlocks({ colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) }, { solve });
  return brickParams(blocks, seed, [width, height]);
}

/** The core's queries over a period's blocks (the playground's, built in a worker). */
export function wallOfPeriod(p: Period): TileableWall {
  return { ...wallFrom(p.seed, p.colors, p.maxLine, periodParams(p)), width: p.width, height: p.height, blocks: p.blocks };
}

/** The queries of a period's wall (built already: the playground's, in a worker) laid around `openings` inside it, repeating with it; RangeError naming an opening outside it. */
export function laidWallOfPeriod(p: Period, openings: readonly OpeningOptions[]): TileableWall {
  return laidOfPeriod(p, checkInPeriod(checkOpenings(openings), p.width, p.height), checkMinPiece(undefined));
}

/** The queries of a period's wall laid around `openings` inside it, repeating with it. */
function laidOfPeriod(p: Period, openings: readonly Opening[], minPiece: number): TileableWall {
  // The wall itself, not a copy: its openings' table is kept under it.
  return Object.assign(laidPeriodic(p.seed, p.colors, p.maxLine, periodParams(p), p.width, p.height, openings, minPiece), { width: p.width, height: p.height, blocks: p.blocks });
}
