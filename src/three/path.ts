// A wall along a path as a three.js geometry (docs/PATHS.md).
import { BufferAttribute, BufferGeometry } from 'three';
import { frameOf, type WallPath } from '../path/frame.js';
import { geometryOf, wallPathMesh } from '../path/mesh.js';

/** The mesh of `path` (createWallPath's) as a BufferGeometry: position, normal, uv (cells), and a group per kind of face, its materialIndex that kind's place in WALL_PATH_FACES. */
export function wallPathGeometry(path: WallPath): BufferGeometry {
  frameOf(path, 'wallPathGeometry');
  return geometryOf(wallPathMesh(path), BufferGeometry, BufferAttribute);
}
