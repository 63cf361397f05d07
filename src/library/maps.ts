import { edgeConstants } from '../tileable/option.js';
import type { Period } from '../tileable/period.js';

/**
 * The textures a renderer program may read, each behind its define: a tone map and a
 * stamp map (WALL_TONE_MAP, WALL_STAMP_MAP), a tileable wall's edge map (WALL_EDGE_MAP).
 * The compile matrix of the browser tests (e2e/matrix.ts) crosses every one of them.
 */
export const PROGRAM_MAPS = /* @__PURE__ */ Object.freeze({ toneMap: 'WALL_TONE_MAP', stampMap: 'WALL_STAMP_MAP', edgeMap: 'WALL_EDGE_MAP' } as const);

/** The name of one of PROGRAM_MAPS. */
export type ProgramMap = keyof typeof PROGRAM_MAPS;

/**
 * The GLSL that draws the tileable wall `p` from a constant array rather than a texture
 * (three's node materials on WebGL2, which bind no texture of ours): WALL_EDGE_MAP, the
 * period as wallEdgeBlocks and edgeConstants as WALL_EDGE_DATA, which tiling.glsl's
 * wallEdgeTexel reads; RangeError naming `who` for a period over EDGE_CONSTANT_MAX blocks.
 */
export function edgeMapGlsl(p: Period, who: string): string {
  const data = edgeConstants(p, who);
  return `#define WALL_EDGE_MAP 1
#define wallEdgeBlocks vec2(${p.width / 2}.0, ${p.height / 2}.0)
#define WALL_EDGE_DATA wallEdgeData
const uint wallEdgeData[${data.length}] = uint[${data.length}](${[...data].map((v) => `${v}u`).join(', ')});`;
}
