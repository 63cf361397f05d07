// stochastic-wall: the core. No DOM, no WebGL: it runs in Node, workers and browsers.

// The wall: the paper's procedural Wang-tile tiling and brick queries.
export { createWall, CELL_LIMIT, COORD_LIMIT, MAX_LINE_LIMIT } from './core/wall.js';
export type { Wall, WallOptions, Tile } from './core/wall.js';
export type { Brick } from './core/brick.js';

// Geometry: where the line of an edge colour lies along its edge.
export { colourOffset } from './core/colour.js';
