// From a point on a mesh to the wall point (cells) a wall material draws there, for
// picking with the core: wall.brickAt(...wallPoint(hit.uv, options)).
import { checkOptions, finiteFields, formatValue } from '../core/check.js';
import { CYLINDER, MATERIAL_KNOWN as KNOWN, mappedPoint, placement, projectWorld, type WallMaterialOptions } from './options.js';
import { checkSide } from '../tileable/period.js';
import { toBoxFrame, type WorldMatrix } from './box.js';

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
  if (p.mapping !== 0) throw new RangeError(`wallPoint maps uv, but mapping is ${formatValue(options!.mapping)}: use ${p.mapping >= 3 ? 'wallMeshPoint(point, normal, mesh.matrixWorld, options)' : 'wallWorldPoint(point, normal, options)'}`);
  return mappedPoint(u, v, p);
}

/**
 * The wall point (cells) at a world point of a mesh drawn with mapping 'world' (or the
 * dominant projection of 'triplanar'), its world normal telling the projection: for
 * picking, `wall.brickAt(...wallWorldPoint(hit.point, hit.face.normal (in world space), options))`.
 */
export function wallWorldPoint(point: { x: number; y: number; z: number }, normal: { x: number; y: number; z: number }, options?: PointOptions): [number, number] {
  const [x, y, z] = finiteFields('wallWorldPoint', 'point', point, ['x', 'y', 'z'], ' (a three.js vector)') as [number, number, number];
  const n = finiteFields('wallWorldPoint', 'normal', normal, ['x', 'y', 'z'], ' (a three.js vector)') as [number, number, number];
  const p = placement(checkOptions('wallWorldPoint', options, POINT_KNOWN));
  if (p.mapping >= 3) throw new RangeError(`wallWorldPoint maps world points, but mapping is ${formatValue(options!.mapping)}: use wallMeshPoint(point, normal, mesh.matrixWorld, options)`);
  return projectedPoint([x, y, z], n, p);
}

/**
 * The wall point (cells) at a world point of a mesh drawn with mapping 'box' or
 * 'cylinder', its world normal and the mesh's world matrix (`matrixWorld`: a three.js
 * Matrix4, a Babylon Matrix or 16 numbers, column-major) telling the frame: for picking,
 * `wall.brickAt(...wallMeshPoint(hit.point, worldNormal, hit.object.matrixWorld, options))`.
 * RangeError naming a bad argument.
 */
export function wallMeshPoint(point: { x: number; y: number; z: number }, normal: { x: number; y: number; z: number }, matrixWorld: WorldMatrix | { elements: WorldMatrix } | { m: WorldMatrix }, options?: PointOptions): [number, number] {
  const [x, y, z] = finiteFields('wallMeshPoint', 'point', point, ['x', 'y', 'z'], ' (a three.js vector)') as [number, number, number];
  const [nx, ny, nz] = finiteFields('wallMeshPoint', 'normal', normal, ['x', 'y', 'z'], ' (a three.js vector)') as [number, number, number];
  const m = worldMatrix('wallMeshPoint', matrixWorld);
  const p = placement(checkOptions('wallMeshPoint', options, POINT_KNOWN));
  if (p.mapping < 3) throw new RangeError(`wallMeshPoint maps the mesh's frame of mapping 'box' or 'cylinder', but mapping is ${formatValue(options?.mapping ?? 'uv')}: use ${p.mapping === 0 ? 'wallPoint(hit.uv, options)' : 'wallWorldPoint(point, normal, options)'}`);
  const q = toBoxFrame(m, x, y, z, true);
  if (p.mapping === CYLINDER) {
    // Round the frame's y axis, the period once round (materials/fragment.ts).
    const tileable = options!.tileable as { width?: unknown } | null | undefined;
    if (!tileable) throw new RangeError("wallMeshPoint: mapping 'cylinder' lays a tileable wall's period once round: give the material's tileable option");
    const width = checkSide('tileable.width', tileable.width);
    return [p.ox + (Math.atan2(q[0], q[2]) / (2 * Math.PI)) * width, p.oy + q[1] * p.scale[1]];
  }
  return projectedPoint(q, toBoxFrame(m, nx, ny, nz, false), p);
}

/** The 16 numbers of a world matrix (three's Matrix4, Babylon's Matrix, or the numbers), checked: finite, its first three columns not 0. */
export function worldMatrix(what: string, matrix: unknown): WorldMatrix {
  const o = matrix as { elements?: unknown; m?: unknown } | null;
  const m = (typeof o === 'object' && o !== null && 'elements' in o ? o.elements : typeof o === 'object' && o !== null && 'm' in o && !('length' in o) ? o.m : o) as ArrayLike<unknown> | null;
  const ok = typeof m === 'object' && m !== null && m.length === 16 && Array.from(m).every((v) => typeof v === 'number' && Number.isFinite(v));
  if (!ok) throw new RangeError(`${what}: matrixWorld must be a world matrix (a three.js Matrix4, a Babylon Matrix, or 16 finite numbers, column-major), got ${formatValue(matrix)}`);
  const n = m as WorldMatrix;
  for (let c = 0; c < 3; c++) if (!(Math.hypot(n[4 * c]!, n[4 * c + 1]!, n[4 * c + 2]!) > 0)) throw new RangeError(`${what}: matrixWorld's column ${c} is 0: a mesh scaled to nothing has no frame`);
  return n;
}

/** The wall point of a point (x, y, z) with normal n, along the axis nearest n: the shader's wallProject. */
function projectedPoint([x, y, z]: [number, number, number], n: [number, number, number], p: ReturnType<typeof placement>): [number, number] {
  const [ax, ay, az] = n.map(Math.abs) as [number, number, number];
  const k = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  return mappedPoint(...projectWorld(k, n[k]! < 0, x, y, z), p);
}
