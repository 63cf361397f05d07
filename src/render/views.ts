/**
 * The renderer's views: the plain shading and the diagnostics of the paper's figures.
 * A view's index is its id in GLSL (WALL_VIEW_*, generated from this list by
 * constants.ts), so the list is the one definition of both.
 */
export const VIEWS = ['shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance'] as const;
/** One of VIEWS. */
export type WallView = (typeof VIEWS)[number];
