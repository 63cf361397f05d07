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

export { PERIOD_MAX, type TileableWallOptions } from './period.js';

/** A wall that repeats every width x height cells; `blocks`: its 12 colours per 2 x 2 block, row by row (what the renderer uploads). */
export interface TileableWall extends Wall, Period {}

/** Creates a tileable wall; throws RangeError naming the option, its range and why, on bad input. */
export function createTileableWall(options: TileableWallOptions): TileableWall {
  return wallOfPeriod(createPeriod(options));
}

/** The wall of any periodic grid of even sides (the baselines' tests), its brick values those of `seed`. */
export function wallOfGrid(g: EdgeGrid, seed: number, maxLine: number): TileableWall {
  return wallOfPeriod({ width: g.width, height: g.height, seed, colors: g.colors, maxLine, blocks: blockSlots(g) });
}

/** The core's queries over a period's blocks (the playground's, built in a worker). */
export function wallOfPeriod(p: Period): TileableWall {
  const { width, height, seed, colors, maxLine, blocks: slots } = p;
  const bw = width / 2, bh = height / 2;
  const solve = (bx: number, by: number, e: Int8Array, at: number) => {
    const k = ((((by % bh) + bh) % bh) * bw + (((bx % bw) + bw) % bw)) * BLOCK_SLOTS;
    for (let n = 0; n < BLOCK_SLOTS; n++) e[at + n] = slots[k + n]!;
  };
  const blocks = createBlocks({ colors, dapping: dappingFor(maxLine), key: hashKey(seed, 0) }, { solve });
  return { ...wallFrom(seed, colors, maxLine, brickParams(blocks, seed, [width, height])), width, height, blocks: slots };
}
