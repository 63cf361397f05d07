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

/** `p` when it is a whole built period of the wall in force; else a RangeError saying what differs. */
function builtPeriod(p: Period, wall: { seed: number; colors: number; maxLine: number }, who: string): Period {
  const [width, height, blocks] = (['width', 'height', 'blocks'] as const).map((k) => readField(`tileable.${k}`, p, k)) as [unknown, unknown, unknown];
  const w = checkSide('tileable.width', width), h = checkSide('tileable.height', height);
  if (!(blocks instanceof Int8Array) || blocks.length !== (w / 2) * (h / 2) * BLOCK_SLOTS) {
    throw new RangeError(`tileable.blocks must be the Int8Array of ${(w / 2) * (h / 2) * BLOCK_SLOTS} colours a ${w} x ${h} period has, got ${formatValue(blocks)}`);
  }
  for (const k of ['seed', 'colors', 'maxLine'] as const) {
    const v = readField(`tileable.${k}`, p, k);
    if (v !== wall[k]) throw new RangeError(`tileable was built for ${k} ${formatValue(v)}, but ${who} draws ${k} ${wall[k]}: build it with the same options, or pass { width, height }`);
  }
  return p;
}

/** The materials' reading of the tileable option (materialSettings): a period built here, or a built wall checked. */
export const materialTileable: TileableOf = (input, wall, what) => tileableOption(input, null, wall, what);
