// Physics colliders for a wall: one box per brick of a region, in the units the wall
// materials lay the wall in (UV or world units), shaped for Rapier (ColliderDesc.cuboid
// of the half extents, at the centre) and cannon-es (a Box of the half extents, added at
// the centre). No three.js import: a game's physics runs without a renderer.
import type { Brick } from '../core/brick.js';
import { COORD_LIMIT, type Wall } from '../core/wall.js';
import { checkBoolean, checkNumber, checkOptions, finiteFields, formatValue, ownElements, readField } from '../core/check.js';
import { MATERIAL_KNOWN, materialSettings, placement, projectWorld, unprojectWorld, type WallMaterialOptions } from './options.js';

/** One box: its centre and half extents in the mapping's units (x along u, y along v, z out of the wall, the face at z = 0), and the bricks it covers. */
export interface WallCollider {
  center: [number, number, number];
  halfExtents: [number, number, number];
  /** The brick, or the row of bricks a merged box covers, left to right. */
  bricks: Brick[];
}

/** Options of wallColliders: the material's placement (scale, origin, shading's aspect; a material's options object will do) and the boxes' shape. */
export interface WallColliderOptions extends WallMaterialOptions {
  /** How deep the boxes reach behind the face (z from -depth to 0), a number in (0, 1e6]; default one cell height. */
  depth?: number | undefined;
  /** Mortar left between neighbouring boxes (each box shrunk by gap / 2 on every side in x and y), a number in [0, 1e6); default 0. */
  gap?: number | undefined;
  /** Merge the bricks of a row (side by side, the same bottom and top) into one box; default false. */
  mergeRows?: boolean | undefined;
}

/** A region of the mapping's plane, in its units: x0 < x1, y0 < y1. */
export interface WallRegion {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/**
 * The colliders of `region` (mapping units) of `wall` (createWall's, with the material's
 * seed, colors and maxLine) as a material with `options` draws it: one box per brick,
 * clipped to the region, so that their union is the region (less the gaps). The boxes
 * lie in the mapping's plane (x along u, y along v, z out of the face): with 'uv', place
 * them where the mesh's UVs put that plane; a world or triplanar mapping's world boxes
 * come from wallWorldColliders. RangeError naming a bad argument.
 */
export function wallColliders(wall: Wall, region: WallRegion, options?: WallColliderOptions): WallCollider[] {
  if (typeof wall !== 'object' || wall === null || typeof (wall as Partial<Wall>).bricksIn !== 'function') throw new TypeError(`wallColliders takes wall, a Wall (createWall's), got ${formatValue(wall)}`);
  const [x0, y0, x1, y1] = finiteFields('wallColliders', 'region', region, ['x0', 'y0', 'x1', 'y1'], '') as [number, number, number, number];
  if (!(x0 < x1 && y0 < y1)) throw new RangeError(`region must have x0 < x1 and y0 < y1, got [${x0}, ${x1}) x [${y0}, ${y1})`);
  const o = checkOptions('wallColliders', options, [...MATERIAL_KNOWN, 'depth', 'gap', 'mergeRows', 'material', 'baseMaterial', 'view']);
  // Every option of the material checked as the material checks it, though only its placement shapes the boxes.
  materialSettings('wallColliders', Object.fromEntries(MATERIAL_KNOWN.filter((k) => o[k] !== undefined).map((k) => [k, o[k]])), () => null);
  if (o.openings && o.openings !== wall) throw new RangeError('wallColliders was given options whose openings are another wall than its wall: pass the laid wall the material draws (options.openings) as wall');
  for (const k of ['seed', 'colors', 'maxLine'] as const) {
    if (o[k] !== undefined && o[k] !== wall[k]) throw new RangeError(`wallColliders was given a wall of ${k} ${wall[k]} with options of ${k} ${formatValue(o[k])}: make the wall with the material's seed, colors and maxLine`);
  }
  const { scale, ox, oy, look } = placement(o);
  const depth = checkNumber('depth', o.depth, 1 / scale[1], (v) => v > 0 && v <= 1e6, '(0, 1e6]');
  const gap = checkNumber('gap', o.gap, 0, (v) => v >= 0 && v < 1e6, '[0, 1e6)');
  const mergeRows = checkBoolean('mergeRows', o.mergeRows, false);
  // Units to cells and back, as the materials map them (mappedPoint); the region checked in the units it was given in.
  const kx = scale[0] / look.aspect, ky = scale[1];
  const toU = (cx: number) => (cx - ox) / kx, toV = (cy: number) => (cy - oy) / ky;
  const cells = ([['x0', x0, ox, kx], ['y0', y0, oy, ky], ['x1', x1, ox, kx], ['y1', y1, oy, ky]] as const).map(([name, v, origin, k]) => {
    const c = origin + v * k;
    if (!(Math.abs(c) < COORD_LIMIT)) throw new RangeError(`region.${name} must lie on the wall's domain, |origin + ${name} x scale| < 2^23 cells, got ${formatValue(v)} (${c} cells)`);
    return c;
  }) as [number, number, number, number];
  const across = Math.ceil(cells[2]) - Math.floor(cells[0]), up = Math.ceil(cells[3]) - Math.floor(cells[1]);
  if (across * up > 2 ** 20) throw new RangeError(`wallColliders takes a region of at most 2^20 cells, got ${across * up} (${across} x ${up} cells for region [${x0}, ${x1}) x [${y0}, ${y1})): split it`);
  const boxes: { u0: number; v0: number; u1: number; v1: number; bricks: Brick[] }[] = [];
  for (const b of wall.bricksIn(...cells)) {
    // An opening's hole has no stone to stand on or bump into (docs/OPENINGS.md); a fill is mortar, solid.
    if (b.kind === 'hole') continue;
    const u0 = Math.max(x0, toU(b.x0)), u1 = Math.min(x1, toU(b.x1)), v0 = Math.max(y0, toV(b.y0)), v1 = Math.min(y1, toV(b.y1));
    if (u0 < u1 && v0 < v1) boxes.push({ u0, v0, u1, v1, bricks: [b] });
  }
  let out = boxes;
  if (mergeRows) {
    boxes.sort((a, b) => a.v0 - b.v0 || a.v1 - b.v1 || a.u0 - b.u0);
    out = [];
    for (const b of boxes) {
      const last = out[out.length - 1];
      if (last && last.v0 === b.v0 && last.v1 === b.v1 && last.u1 === b.u0) (last.u1 = b.u1), last.bricks.push(...b.bricks);
      else out.push(b);
    }
  }
  const half = gap / 2;
  // A box too thin to have a size (a region narrower than a float's step, say) is no collider.
  return out
    .map((b): WallCollider => ({ center: [(b.u0 + b.u1) / 2, (b.v0 + b.v1) / 2, -depth / 2], halfExtents: [(b.u1 - b.u0) / 2 - half, (b.v1 - b.v0) / 2 - half, depth / 2], bricks: b.bricks }))
    .filter((c) => c.halfExtents[0] > 0 && c.halfExtents[1] > 0 && c.halfExtents[2] > 0);
}

/** A face of an axis-aligned box: the axis its normal runs along, and which way. */
export type WallFace = '+x' | '-x' | '+y' | '-y' | '+z' | '-z';
const FACES: readonly WallFace[] = ['+x', '-x', '+y', '-y', '+z', '-z'];

/** One box in world space: its centre and half extents along the world axes, the bricks it covers, and the face that draws them. */
export interface WallWorldCollider extends WallCollider {
  face: WallFace;
}

/** Options of wallWorldColliders: wallColliders' (the mapping 'world', 'triplanar' or 'box'), and the faces wanted. */
export interface WallWorldColliderOptions extends WallColliderOptions {
  /** The faces of the box to cover, a list of '+x', '-x', '+y', '-y', '+z', '-z'; default all six. */
  faces?: readonly WallFace[] | undefined;
}

/**
 * The colliders of an axis-aligned world-space box (`{ min, max }` of { x, y, z }: a
 * three.js Box3 will do, say of a floor slab or of a wall) drawn with mapping 'world' or
 * 'triplanar': for each face asked, one box per brick as that face draws it (the
 * projection along its axis, as the shader's), reaching `depth` inward from the face, in
 * world coordinates. Flat faces of a triplanar mesh draw their one projection, so the
 * same boxes hold. With 'box', `box` and the colliders lie in the mesh's frame (its axes,
 * world units: mapping 'box''s): the mesh's scaled bounding box in, colliders out for a
 * rigid body at the mesh's position and rotation. RangeError naming a bad argument.
 */
export function wallWorldColliders(wall: Wall, box: { min: { x: number; y: number; z: number }; max: { x: number; y: number; z: number } }, options?: WallWorldColliderOptions): WallWorldCollider[] {
  if (typeof box !== 'object' || box === null) throw new TypeError(`wallWorldColliders takes box, a { min, max } of { x, y, z } (a three.js Box3), got ${formatValue(box)}`);
  const lo = finiteFields('wallWorldColliders', 'box.min', readField('box.min', box, 'min'), ['x', 'y', 'z'], ' (a three.js vector)');
  const hi = finiteFields('wallWorldColliders', 'box.max', readField('box.max', box, 'max'), ['x', 'y', 'z'], ' (a three.js vector)');
  if (!lo.every((v, k) => v < hi[k]!)) throw new RangeError(`box must have min < max on every axis, got min (${lo.join(', ')}) and max (${hi.join(', ')})`);
  const o = checkOptions('wallWorldColliders', options, [...MATERIAL_KNOWN, 'depth', 'gap', 'mergeRows', 'material', 'baseMaterial', 'view', 'faces']);
  const mapping = o.mapping === undefined ? 'uv' : o.mapping;
  if (mapping === 'cylinder') throw new RangeError("wallWorldColliders gives boxes of flat faces, and mapping 'cylinder' curves the wall round its mesh: give the column or tower one cylinder collider");
  if (mapping !== 'world' && mapping !== 'triplanar' && mapping !== 'box') throw new RangeError(`wallWorldColliders needs mapping 'world', 'triplanar' or 'box' (the wall laid by position), got ${formatValue(o.mapping)}: for 'uv', wallColliders gives the boxes in UV units`);
  const asked = o.faces === undefined ? FACES : ownElements('faces', o.faces);
  if (!asked || asked.length === 0 || !asked.every((f) => FACES.includes(f as WallFace)) || new Set(asked).size !== asked.length) {
    throw new RangeError(`faces must be a list of distinct faces, each one of ${FACES.join(', ')}, got ${formatValue(o.faces)}`);
  }
  const { faces: _, ...rest } = o;
  const out: WallWorldCollider[] = [];
  for (const face of asked as WallFace[]) {
    const k = face[1] === 'x' ? 0 : face[1] === 'y' ? 1 : 2, negative = face[0] === '-';
    // The face's rectangle in its projection's (u, v), and the face's plane along the axis.
    const [ua, va] = projectWorld(k, negative, lo[0]!, lo[1]!, lo[2]!), [ub, vb] = projectWorld(k, negative, hi[0]!, hi[1]!, hi[2]!);
    const at = negative ? lo[k]! : hi[k]!, inward = negative ? 1 : -1;
    for (const c of wallColliders(wall, { x0: Math.min(ua, ub), y0: Math.min(va, vb), x1: Math.max(ua, ub), y1: Math.max(va, vb) }, rest)) {
      // z of the face's boxes runs out of the face: -depth to 0 is inward from `at`.
      const center = unprojectWorld(k, negative, c.center[0], c.center[1], at - inward * c.center[2]);
      const half = unprojectWorld(k, false, c.halfExtents[0], c.halfExtents[1], c.halfExtents[2]).map(Math.abs) as [number, number, number];
      out.push({ center, halfExtents: half, bricks: c.bricks, face });
    }
  }
  return out;
}
