// The tileable-wall option of the renderer and the materials: a period to build, or a
// wall createTileableWall already built, checked against the seed, colors and maxLine in force.
import { checkOptions, formatValue, readField } from '../core/check.js';
import { BLOCK_SLOTS } from '../core/slots.js';
import { checkSide, createPeriod, periodIs, type Period, type TileableOf } from './period.js';

/**
 * The tileable wall the options ask for: a period { width, height } (built here, or kept
 * when nothing it depends on changed), or a period already built (createTileableWall's
 * wall, or a worker's createPeriod) for the seed, colors and maxLine in force.
 */
export function tileableOption(input: unknown, base: Period | null, wall: { seed: number; colors: number; maxLine: number }, who: string): Period | null {
  if (input === null || (input === undefined && base === null)) return null;
  if (typeof input === 'object' && readField('tileable', input, 'blocks') !== undefined) return builtPeriod(input as Period, wall, who);
  const period = input === undefined ? base! : checkOptions('tileable', input as { width: number; height: number }, ['width', 'height'], 'a { width, height } object, a TileableWall, or null');
  const width = checkSide('tileable.width', period.width), height = checkSide('tileable.height', period.height);
  if (base && periodIs(base, { width, height, ...wall })) return base;
  return createPeriod({ width, height, ...wall });
}

/** `p` when it is a whole built period (createTileableWall's wall); else an error naming `name`'s field. */
export function checkPeriod(name: string, p: unknown): Period {
  if (typeof p !== 'object' || p === null) throw new TypeError(`${name} must be a tileable wall (createTileableWall's), got ${formatValue(p)}`);
  const [width, height, blocks] = (['width', 'height', 'blocks'] as const).map((k) => readField(`${name}.${k}`, p, k)) as [unknown, unknown, unknown];
  const w = checkSide(`${name}.width`, width), h = checkSide(`${name}.height`, height);
  if (!(blocks instanceof Int8Array) || blocks.length !== (w / 2) * (h / 2) * BLOCK_SLOTS) {
    throw new RangeError(`${name}.blocks must be the Int8Array of ${(w / 2) * (h / 2) * BLOCK_SLOTS} colours a ${w} x ${h} period has, got ${formatValue(blocks)}`);
  }
  return p as Period;
}

/** `p` when its edge map fits in a shader as a constant array (EDGE_CONSTANT_MAX blocks); RangeError naming `who` otherwise. */
export function constantPeriod(p: Period, who: string): Period {
  const n = (p.width / 2) * (p.height / 2);
  if (n > EDGE_CONSTANT_MAX) throw new RangeError(`${who}: a ${p.width} x ${p.height} period has ${n} blocks, over the ${EDGE_CONSTANT_MAX} (a 128 x 128-cell period) an edge map written into the shader holds; bind it as a texture, or take a smaller period`);
  return p;
}

/** Most blocks of a period whose edge map is written into a shader as a constant array (a 128 x 128-cell period): 48 KB, under the 64 KB private array ANGLE compiles (docs/OPENINGS.md). */
export const EDGE_CONSTANT_MAX = 4096;

/** The edge map of `p` for a constant array: one uint a texel (3 a block, block row by block row), its bytes the texel's r, g, b, a from the lowest; RangeError naming `who` for a period over EDGE_CONSTANT_MAX blocks. */
export function edgeConstants(p: Period, who: string): Uint32Array {
  // A texel is four of the blocks' slots, in order: one uint each.
  const b = constantPeriod(p, who).blocks, out = new Uint32Array(b.length / 4);
  for (let k = 0; k < out.length; k++) out[k] = (b[4 * k]! | (b[4 * k + 1]! << 8) | (b[4 * k + 2]! << 16) | (b[4 * k + 3]! << 24)) >>> 0;
  return out;
}

/** `p` when it is a whole built period of the wall in force; else a RangeError saying what differs. */
function builtPeriod(p: Period, wall: { seed: number; colors: number; maxLine: number }, who: string): Period {
  checkPeriod('tileable', p);
  for (const k of ['seed', 'colors', 'maxLine'] as const) {
    const v = readField(`tileable.${k}`, p, k);
    if (v !== wall[k]) throw new RangeError(`tileable was built for ${k} ${formatValue(v)}, but ${who} draws ${k} ${wall[k]}: build it with the same options, or pass { width, height }`);
  }
  return p;
}

/** The materials' reading of the tileable option (materialSettings): a period built here, or a built wall checked. */
export const materialTileable: TileableOf = (input, wall, what) => tileableOption(input, null, wall, what);
