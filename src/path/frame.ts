/**
 * A wall along a path as its consumers read it (docs/PATHS.md): the public WallPath, and
 * the geometry createWallPath keeps under it (the segments, their mitres, the two
 * leaves, the openings, the laid wall), with the mappings from a point of a face to the
 * wall's cells. The mesh and the colliders need only this, not the code that lays the
 * wall, so stochastic-wall/three and /tsl carry none of it.
 */
import type { Wall } from '../core/wall.js';
import type { TileableWall } from '../tileable/wall.js';
import { formatValue } from '../core/check.js';
import type { PresetName, ShadingChanges } from '../core/shading.js';

/** What a material needs to draw the path's mesh: spread it into wallMaterial's or wallNodeMaterial's options. */
export interface WallPathMaterialOptions {
  readonly seed: number;
  readonly colors: number;
  readonly maxLine: number;
  readonly shading: PresetName | ShadingChanges | undefined;
  readonly mapping: 'uv';
  readonly scale: readonly [number, number];
  readonly openings: Wall;
  readonly tileable: TileableWall | null;
}

/** A wall along a path, laid: its options in force, the wall of cells it is drawn from, and the material options that draw it. */
export interface WallPath {
  readonly points: readonly (readonly [number, number])[];
  readonly closed: boolean;
  readonly height: number;
  readonly thickness: number;
  readonly scale: number;
  readonly top: 'coping' | 'flat';
  /** The path's length along its centre line. */
  readonly length: number;
  /** The laid wall the faces are drawn from (a TileableWall for a closed path): for picking, wall.brickAt(...hit.uv). */
  readonly wall: Wall;
  readonly material: WallPathMaterialOptions;
}

/** A face of the wall: the side on the walker's right or left, going from the first point on. */
export type WallPathSide = 'right' | 'left';

/** One leaf: where its face lies and how its cells run along it. */
export interface Leaf {
  readonly side: WallPathSide;
  /** -1 for the right face, +1 for the left: the face lies at sign x thickness / 2 along each segment's left normal. */
  readonly sign: -1 | 1;
  /** Each corner's point on the face (the mitre), one per path point. */
  readonly corners: readonly (readonly [number, number])[];
  /** Each segment's length on the face, and the face's length before it. */
  readonly lengths: readonly number[];
  readonly before: readonly number[];
  /** The face's whole length. */
  readonly total: number;
  /** Cells per unit along the face. */
  readonly cells: number;
  /** The row of cells the face's foot lies on. */
  readonly band: number;
}

/** A resolved opening: its segment, its span along the centre line, its heights. */
export interface PathHole {
  readonly segment: number;
  readonly c0: number;
  readonly c1: number;
  readonly bottom: number;
  readonly top: number;
}

/** The geometry of a path: points, segments, mitres and the two leaves, shared by the mesh and the colliders. */
export interface PathFrame {
  readonly points: readonly (readonly [number, number])[];
  readonly closed: boolean;
  readonly height: number;
  readonly thickness: number;
  readonly top: 'coping' | 'flat';
  /** Cell heights per unit, up. */
  readonly up: number;
  /** Per segment: its direction, left normal (x, z), length and the centre line's length before it. */
  readonly dir: readonly (readonly [number, number])[];
  readonly normal: readonly (readonly [number, number])[];
  readonly length: readonly number[];
  readonly before: readonly number[];
  /** Per point: the mitre vector (a face's corner lies at point + sign x thickness / 2 x mitre). */
  readonly mitre: readonly (readonly [number, number])[];
  readonly leaves: readonly [Leaf, Leaf];
  /** The coping's cells per unit along the centre line, and its band's first row. */
  readonly copingCells: number;
  readonly copingBand: number;
  readonly holes: readonly PathHole[];
  readonly wall: Wall;
}

/** A frame before its openings and wall are laid: what placing them reads. */
export type PathGeometry = Omit<PathFrame, 'holes' | 'wall'>;

/** The frame of each wall path made. */
const frames = new WeakMap<WallPath, PathFrame>();

/** Keeps `frame` as the frame of `path` (createWallPath's). */
export function keepFrame(path: WallPath, frame: PathFrame): void {
  frames.set(path, frame);
}

/** The frame of a WallPath (createWallPath's); TypeError naming `who` for anything else. */
export function frameOf(path: WallPath, who: string): PathFrame {
  const f = typeof path === 'object' && path !== null ? frames.get(path) : undefined;
  if (!f) throw new TypeError(`${who} takes a wall path (createWallPath's), got ${formatValue(path)}`);
  return f;
}

/** The centre line's point at distance c along segment i. */
export function centre(f: PathGeometry, i: number, c: number): [number, number] {
  const p = f.points[i]!, d = f.dir[i]!, s = c - f.before[i]!;
  return [p[0] + s * d[0], p[1] + s * d[1]];
}

/** Where the foot of the centre line's point c (on segment i) lies along leaf `l`'s face of that segment, from its corner. */
export function alongFace(f: PathGeometry, l: Leaf, i: number, c: number): number {
  const m = f.mitre[i]!, d = f.dir[i]!;
  return c - f.before[i]! - l.sign * (f.thickness / 2) * (m[0] * d[0] + m[1] * d[1]);
}

/** The cell column (u) of the point `a` along leaf `l`'s face of segment i: rising along the face as one sees it from outside. */
export function leafU(l: Leaf, i: number, a: number): number {
  const arc = l.before[i]! + a;
  return l.sign < 0 ? arc * l.cells : (l.total - arc) * l.cells;
}

/** +1 where leaf `l`'s u rises along the path, -1 where it falls. */
export const leafRise = (l: Leaf) => -l.sign;

