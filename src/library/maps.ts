/**
 * The textures a renderer program may read, each behind its define: a tone map and a
 * stamp map (WALL_TONE_MAP, WALL_STAMP_MAP), a tileable wall's edge map (WALL_EDGE_MAP).
 * The compile matrix of the browser tests (e2e/matrix.ts) crosses every one of them.
 */
export const PROGRAM_MAPS = /* @__PURE__ */ Object.freeze({ toneMap: 'WALL_TONE_MAP', stampMap: 'WALL_STAMP_MAP', edgeMap: 'WALL_EDGE_MAP' } as const);

/** The name of one of PROGRAM_MAPS. */
export type ProgramMap = keyof typeof PROGRAM_MAPS;
