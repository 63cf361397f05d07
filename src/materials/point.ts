// From a point on a mesh to the wall point (cells) a wall material draws there, for
// picking with the core: wall.brickAt(...wallPoint(hit.uv, options)).
import { checkOptions, finiteFields, formatValue } from '../core/check.js';
import { MATERIAL_KNOWN as KNOWN, mappedPoint, placement, projectWorld, type WallMaterialOptions } from './options.js';

/** A material's or wallColliders' options: what places the wall is read, the rest allowed. */
type PointOptions = WallMaterialOptions & { view?: unknown; material?: unknown; baseMaterial?: unknown; depth?: unknown; gap?: unknown; mergeRows?: unknown };

/** Options for the wall point: a material's or wallColliders' options object will do. */
const POINT_KNOWN = [...KNOWN, 'view', 'material', 'baseMaterial', 'depth', 'gap', 'mergeRows'];

/**
 * The wall point (cells) at texture coordinates uv = { x, y } (finite numbers) of a mesh
 * drawn with these options and mapping 'uv' (a material's own options object will do):
 * for picking, `wall.brickAt(...wallPoint(hit.uv, options))`. RangeError naming a bad argument.
 */
export function wallPoint(uv: { x: number; y: number }, options?: PointOptions): [number, number] {
  const [u, v] = finiteFields('wallPoint', 'uv', uv, ['x', 'y'], ' (a three.js vector)') as [number, number];
  const p = placement(checkOptions('wallPoint', options, POINT_KNOWN));
  if (p.mapping !== 0) throw new RangeError(`wallPoint maps uv, but mapping is ${formatValue(options!.mapping)}: use wallWorldPoint(point, normal, options)`);
  return mappedPoint(u, v, p);
}

/**
 * The wall point (cells) at a world point of a mesh drawn with mapping 'world' (or the
 * dominant projection of 'triplanar'), its world normal telling the projection: for
 * picking, `wall.brickAt(...wallWorldPoint(hit.point, hit.face.normal (in world space), options))`.
 */
export function wallWorldPoint(point: { x: number; y: number; z: number }, normal: { x: number; y: number; z: number }, options?: PointOptions): [number, number] {
  const [x, y, z] = finiteFields('wallWorldPoint', 'point', point, ['x', 'y', 'z'], ' (a three.js vector)') as [number, number, number];
  const [nx, ny, nz] = finiteFields('wallWorldPoint', 'normal', normal, ['x', 'y', 'z'], ' (a three.js vector)') as [number, number, number];
  const p = placement(checkOptions('wallWorldPoint', options, POINT_KNOWN));
  // The projection of the shader's wallProject: the axis nearest the normal.
  const [ax, ay, az] = [Math.abs(nx), Math.abs(ny), Math.abs(nz)];
  const k = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  return mappedPoint(...projectWorld(k, [nx, ny, nz][k]! < 0, x, y, z), p);
}
