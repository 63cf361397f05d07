/**
 * The colliders of a wall along a path (docs/PATHS.md), in world space: one oriented box
 * per stone piece as each face draws it, clipped to the face's segment (a stone folding
 * round a corner gives a box on each side), reaching `depth` in from the face; none in
 * an opening. Shaped for Rapier (ColliderDesc.cuboid(...halfExtents), setTranslation,
 * setRotation of the quaternion) and cannon-es (a Box, its quaternion).
 */
import type { Brick } from '../core/brick.js';
import { checkNumber, checkOptions } from '../core/check.js';
import { frameOf, leafU, type Leaf, type PathFrame, type WallPath, type WallPathSide } from './frame.js';

/** One box: centre, half extents along its own axes (x along the face as u runs, y up, z out of the face), its rotation, the pieces it covers and the face that draws them. */
export interface WallPathCollider {
  center: [number, number, number];
  halfExtents: [number, number, number];
  /** The box's rotation, [x, y, z, w] (a turn about y). */
  quaternion: [number, number, number, number];
  bricks: Brick[];
  face: WallPathSide | 'top';
  /** The path's segment the box lies on. */
  segment: number;
}

/** Options of wallPathColliders. */
export interface WallPathColliderOptions {
  /** How far a box reaches in from its face, in (0, the wall's thickness]; default half the thickness (each leaf's stones). The top's boxes reach at most the wall's height down. */
  depth?: number | undefined;
  /** Mortar left between neighbouring boxes (each shrunk by gap / 2 along the face), in [0, 1); default 0. */
  gap?: number | undefined;
}

/** The quaternion of a turn about y taking x to the ground direction (x, z). */
function turn(x: number, z: number): [number, number, number, number] {
  const phi = Math.atan2(-z, x);
  return [0, Math.sin(phi / 2), 0, Math.cos(phi / 2)];
}

/** Every stone piece of `path` as its faces draw it, as world boxes; a 'coping' top gives its stones' boxes too, on each run's straight part (square to it: the mitred corners' triangles are the faces' boxes only). */
export function wallPathColliders(path: WallPath, options?: WallPathColliderOptions): WallPathCollider[] {
  const f = frameOf(path, 'wallPathColliders');
  const o = checkOptions('wallPathColliders', options, ['depth', 'gap']);
  const depth = checkNumber('depth', o.depth, f.thickness / 2, (v) => v > 0 && v <= f.thickness, `(0, ${f.thickness}] (the wall's thickness)`);
  const gap = checkNumber('gap', o.gap, 0, (v) => v >= 0 && v < 1, '[0, 1)');
  const out: WallPathCollider[] = [];
  for (let i = 0; i < f.length.length; i++) {
    for (const l of f.leaves) sideBoxes(f, l, i, depth, gap, out);
    if (f.top === 'coping') topBoxes(f, i, Math.min(depth, f.height), gap, out);
  }
  return out;
}

/** Leaf `l`'s boxes on segment i. */
function sideBoxes(f: PathFrame, l: Leaf, i: number, depth: number, gap: number, out: WallPathCollider[]): void {
  const length = l.lengths[i]!, H = f.height * f.up;
  const ua = leafU(l, i, 0), ub = leafU(l, i, length);
  // Along the face from a cell column (leafU's inverse).
  const alongOf = (u: number) => (l.sign < 0 ? u / l.cells : l.total - u / l.cells) - l.before[i]!;
  const c = l.corners[i]!, d = f.dir[i]!, n = f.normal[i]!;
  const out3: [number, number] = [l.sign * n[0], l.sign * n[1]];
  const q = l.sign < 0 ? turn(d[0], d[1]) : turn(-d[0], -d[1]);
  for (const b of f.wall.bricksIn(Math.min(ua, ub), l.band, Math.max(ua, ub), l.band + H)) {
    if (b.kind === 'hole') continue;
    const e0 = alongOf(b.x0), e1 = alongOf(b.x1);
    const a0 = Math.max(0, Math.min(e0, e1)), a1 = Math.min(length, Math.max(e0, e1));
    const y0 = Math.max(0, (b.y0 - l.band) / f.up), y1 = Math.min(f.height, (b.y1 - l.band) / f.up);
    const hx = (a1 - a0) / 2 - gap / 2, hy = (y1 - y0) / 2 - gap / 2;
    if (!(hx > 0 && hy > 0)) continue;
    const am = (a0 + a1) / 2;
    out.push({
      center: [c[0] + am * d[0] - out3[0] * (depth / 2), (y0 + y1) / 2, c[1] + am * d[1] - out3[1] * (depth / 2)],
      halfExtents: [hx, hy, depth / 2],
      quaternion: q,
      bricks: [{ ...b }],
      face: l.side,
      segment: i,
    });
  }
}

/** The coping's boxes on segment i's straight part (where the whole top is the run's), `depth` down from the top. */
function topBoxes(f: PathFrame, i: number, depth: number, gap: number, out: WallPathCollider[]): void {
  const j = (i + 1) % f.points.length, d = f.dir[i]!, n = f.normal[i]!, p = f.points[i]!, half = f.thickness / 2;
  const clear = (k: number) => half * Math.abs(f.mitre[k]![0] * d[0] + f.mitre[k]![1] * d[1]);
  const s0 = clear(i), s1 = f.length[i]! - clear(j);
  if (!(s0 < s1)) return;
  const k = f.copingCells, u0 = (f.before[i]! + s0) * k, u1 = (f.before[i]! + s1) * k;
  for (const b of f.wall.bricksIn(u0, f.copingBand, u1, f.copingBand + f.thickness * f.up)) {
    if (b.kind === 'hole') continue;
    const a0 = Math.max(s0, b.x0 / k - f.before[i]!), a1 = Math.min(s1, b.x1 / k - f.before[i]!);
    const w0 = Math.max(-half, (b.y0 - f.copingBand) / f.up - half), w1 = Math.min(half, (b.y1 - f.copingBand) / f.up - half);
    const hx = (a1 - a0) / 2 - gap / 2, hz = (w1 - w0) / 2 - gap / 2;
    if (!(hx > 0 && hz > 0)) continue;
    const am = (a0 + a1) / 2, wm = (w0 + w1) / 2;
    out.push({
      center: [p[0] + am * d[0] + wm * n[0], f.height - depth / 2, p[1] + am * d[1] + wm * n[1]],
      halfExtents: [hx, depth / 2, hz],
      quaternion: turn(d[0], d[1]),
      bricks: [{ ...b }],
      face: 'top',
      segment: i,
    });
  }
}
