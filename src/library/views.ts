/**
 * The renderer's views: the lit surface, the diagnostics of the paper's figures, and the
 * surface's maps for games (albedo, height, normal, roughness).
 * A view's index is its id in GLSL (WALL_VIEW_*, generated from this list by
 * constants.ts), so the list is the one definition of both.
 */
export const VIEWS = /* @__PURE__ */ Object.freeze(['shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance', 'albedo', 'height', 'normal', 'roughness'] as const);
/** One of VIEWS. */
export type WallView = (typeof VIEWS)[number];
