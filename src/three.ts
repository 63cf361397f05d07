// stochastic-wall/three: the wall on three.js meshes (WebGLRenderer). `three` is an
// optional peer dependency: only this subpath and stochastic-wall/tsl import it.
//
// The wall lies on a mesh by its UVs, its world position, or three world projections
// blended (docs/THREE.md); a point there lies at wall coordinates origin + point * scale
// (cells), queried with wallBrickAt so that the tiling stays exact and the shading smooth
// far from 0 (docs/PRECISION.md). The look is the renderer's surface (docs/SHADING.md).

// Materials
export { WallMaterial, wallMaterial, wallMaterialClass, wallShaderMaterial } from './three/material.js';
export type { WallMaterialFields, WallMaterialParameters, WallUniforms } from './three/material.js';
/** Options of the wall materials (and of stochastic-wall/tsl's wallNodeMaterial); every field optional. */
export type { WallMaterialOptions, WallMapping } from './materials/options.js';
// Shadows with the holes of a laid wall open
export { wallShadowMaterials } from './three/shadows.js';
// A look as the materials' uniforms hold it
export { packShading } from './core/shading.js';
// Maps and colliders
export { bakeWallTextures, bakeWallTexturesAsync } from './three/bake.js';
export type { BakeAsyncOptions, BakedWallTextures, BakeOptions } from './three/bake.js';
export { wallColliders, wallWorldColliders } from './materials/colliders.js';
export type { WallCollider, WallColliderOptions, WallFace, WallRegion, WallWorldCollider, WallWorldColliderOptions } from './materials/colliders.js';
// A wall built along a path (createWallPath, in stochastic-wall): its mesh (sides, top, ends, reveals), its world colliders
export type { WallPath, WallPathMaterialOptions, WallPathSide } from './path/frame.js';
export { wallPathGeometry } from './three/path.js';
export { wallPathMesh, WALL_PATH_FACES } from './path/mesh.js';
export type { WallPathMesh, WallPathFace } from './path/mesh.js';
export { wallPathColliders } from './path/colliders.js';
export type { WallPathCollider, WallPathColliderOptions } from './path/colliders.js';
// Picking
export { wallMeshPoint, wallPoint, wallWorldPoint } from './materials/point.js';
