// Wall: the paper's procedural Wang-tile tiling and brick queries.
export { createWall, CELL_LIMIT, COORD_LIMIT, MAX_LINE_LIMIT } from './core/wall.js';
export type { Wall, WallOptions, Tile } from './core/wall.js';
export type { Brick } from './core/brick.js';

// Building blocks, for tests against the shader and for custom shading.
export { hash, hashNext, hashKey, unitFloat, P, Q, MAX_SEED } from './core/hash.js';
export { colourOffset } from './core/colour.js';
export { ALTERNATIVES } from './core/solver.js';
