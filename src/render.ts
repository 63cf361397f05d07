// stochastic-wall/render: the WebGL2 renderer (twgl.js), for a canvas of your own.
export { createWallRenderer, WallRenderer, VIEWS, SCALE_MIN, SCALE_MAX, MAX_CANVAS } from './render/renderer.js';
export type { WallRendererOptions, Camera, PictureTile, WallView } from './render/renderer.js';
