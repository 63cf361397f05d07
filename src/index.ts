// stochastic-wall: the core. No DOM, no WebGL: it runs in Node, workers and browsers.

// The wall: the paper's procedural Wang-tile tiling and brick queries.
export { createWall, CELL_LIMIT, COORD_LIMIT, MAX_LINE_LIMIT, openingsTableOf as openingsTable } from './core/wall.js';
export type { Wall, WallOptions, CreateWallOptions, Tile, BrickArrays } from './core/wall.js';
export type { Brick, BrickKind } from './core/brick.js';

// Openings: doors, windows and set stones the wall is laid around, and their frames.
export { MIN_PIECE, MAX_OPENINGS } from './core/opening.js';
export type { Opening, OpeningOptions } from './core/opening.js';
export { door, windowOpening } from './core/frame.js';
export type { OpeningsTable } from './core/table.js';
export type { DoorOptions, WindowOptions, LintelOptions, JambOptions, SillOptions } from './core/frame.js';

// A wall built along a path (a courtyard, a tower): laid once, drawn and collided by stochastic-wall/three and /tsl.
export { createWallPath } from './path/layout.js';
export type { WallPath, WallPathOptions, WallPathOpening, WallPathMaterialOptions, WallPathSide } from './path/layout.js';

// A wall that repeats (the paper's construction closed onto a torus), for seamless textures.
export { createTileableWall, PERIOD_MAX } from './tileable/wall.js';
export type { TileableWall, TileableWallOptions, CreateTileableWallOptions } from './tileable/wall.js';

// Geometry: where the line of an edge colour lies along its edge.
export { colourOffset } from './core/colour.js';

// The look (paper §3.2): the shading parameters, their presets and their check.
export { presets, createShading, SHADING_FIELDS, SHADING_FEATURES, PALETTE_MAX } from './core/shading.js';
export type { Shading, ShadingChanges, ShadingField, ShadingFieldSpec, ShadingGroup, PaletteEntry, PresetName, Rgb } from './core/shading.js';
