// stochastic-wall/babylon: the wall on Babylon.js meshes (docs/BABYLON.md). @babylonjs/core
// is an optional peer dependency: only this subpath imports it.
//
// The wall is a material plugin of StandardMaterial and PBRMaterial on the WebGL2 Engine,
// with the options of the three.js materials; a point there lies at wall coordinates
// origin + point * scale (cells), as on three.js (docs/THREE.md).

// The material plugin
export { WallMaterialPlugin, wallMaterialPlugin, WALL_PLUGIN_NAME } from './babylon/plugin.js';
export type { WallPluginOptions } from './babylon/plugin.js';
export type { WallView } from './library/views.js';
// Colliders for Havok (the boxes from stochastic-wall/three's or /tsl's wallWorldColliders, engine-free)
export { wallPhysicsShape } from './babylon/colliders.js';
export { wallColliders, wallWorldColliders } from './materials/colliders.js';
export type { WallCollider, WallColliderOptions, WallFace, WallRegion, WallWorldCollider, WallWorldColliderOptions } from './materials/colliders.js';
// Picking: the wall point under scene.pick's PickingInfo, for the core's brickAt
export { wallPickPoint } from './babylon/point.js';
// Maps baked into render target textures
export { bakeWallTextures } from './babylon/bake.js';
export type { BabylonBakedTextures } from './babylon/bake.js';
export type { BakeOptions } from './materials/bake.js';
