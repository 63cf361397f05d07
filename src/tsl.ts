// stochastic-wall/tsl: the wall on three.js's WebGPURenderer, on both of its backends
// (WebGPU, and WebGL2 when WebGPU is missing or forceWebGL is set): node materials with
// stochastic-wall/three's options, and the node functions they are built from. `three`
// is an optional peer dependency: only this subpath and stochastic-wall/three import it.

// Materials
export { WallNodeMaterial, wallNodeMaterial, wallNodeMaterialClass } from './tsl/material.js';
export type { WallNodeMaterialFields, WallNodeMaterialParameters, WallNodeUniforms } from './tsl/material.js';
export { wallNodeViewMaterial } from './tsl/view.js';
export type { WallNodeViewMaterial } from './tsl/view.js';
/** One of the views (the renderer's and wallShaderMaterial's): 'shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance', 'albedo', 'height', 'normal', 'roughness'. */
export type { WallView } from './library/views.js';
/** Options of the wall materials (as stochastic-wall/three's); every field optional. */
export type { WallMaterialOptions, WallMapping } from './materials/options.js';
// Node functions
export { wallBrick, wallSurface, wallTiltNormal, wallView } from './tsl/nodes.js';
export type { WallBrickInputs, WallCompile, WallSurfaceInputs, WallTiltInputs, WallViewInputs } from './tsl/nodes.js';
// A look as the materials' uniforms hold it
export { packShading } from './core/shading.js';
// Maps and colliders
export { bakeWallTextures, bakeWallTexturesAsync } from './tsl/bake.js';
export type { BakeAsyncOptions, BakedWallTextures, BakeOptions } from './tsl/bake.js';
export { wallColliders, wallWorldColliders } from './materials/colliders.js';
export type { WallCollider, WallColliderOptions, WallFace, WallRegion, WallWorldCollider, WallWorldColliderOptions } from './materials/colliders.js';
// A wall built along a path (createWallPath, in stochastic-wall): its mesh (sides, top, ends, reveals), its world colliders
export type { WallPath, WallPathMaterialOptions, WallPathSide } from './path/frame.js';
export { wallPathGeometry } from './tsl/path.js';
export { wallPathMesh, WALL_PATH_FACES } from './path/mesh.js';
export type { WallPathMesh, WallPathFace } from './path/mesh.js';
export { wallPathColliders } from './path/colliders.js';
export type { WallPathCollider, WallPathColliderOptions } from './path/colliders.js';
// Picking
export { wallMeshPoint, wallPoint, wallWorldPoint } from './materials/point.js';
