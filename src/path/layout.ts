/**
 * A wall built along a path (docs/PATHS.md): a polyline on the ground raised to a height
 * and a thickness, its two faces two leaves of stones (each face's stones reach half the
 * wall in), mitred at every corner, laid in one wall's cells so that a stone reaching a
 * corner goes on round it. The wall is laid in bands of cells, one per face and one for
 * the coping, each cut clean by holes at its ends and along its top, so that every face
 * ends in whole stones as a mason's wall does; doors and windows are the core's frames,
 * laid into both leaves. A closed path is drawn from a tileable wall whose period is the
 * path's length in cells, so that it closes on itself with no seam.
 */
import { createWall, wallOptions, type Wall, type WallOptions } from '../core/wall.js';
import { createTileableWall, type TileableWall } from '../tileable/wall.js';
import { PERIOD_MAX } from '../tileable/period.js';
import { door, windowOpening, type JambOptions, type LintelOptions, type SillOptions } from '../core/frame.js';
import { checkMinPiece, type OpeningOptions } from '../core/opening.js';
import { shadingOption, type PresetName, type ShadingChanges } from '../core/shading.js';
import { checkBoolean, checkNumber, checkOptions, formatValue, ownElements } from '../core/check.js';
import { alongFace, keepFrame, leafU, type Leaf, type PathFrame, type PathGeometry, type PathHole, type WallPath, type WallPathSide } from './frame.js';

export type { WallPath, WallPathMaterialOptions, WallPathSide } from './frame.js';

/** An opening along a path: where its middle lies along the path, how wide and between which heights, in metres (the path's units), and what frames it. */
export interface WallPathOpening {
  /** Distance of the opening's middle from the path's first point along its centre line, in [0, the path's length). */
  at: number;
  /** Width, in (0, the straight run it lies on]. */
  width: number;
  /** Height of its foot above the ground, in [0, top); default 0. */
  bottom?: number | undefined;
  /** Height of its head, in (bottom, the wall's height). */
  top: number;
  /** 'door' (a lintel, no sill) or 'window' (a lintel and a sill); default 'door' where bottom is 0, else 'window'. */
  kind?: 'door' | 'window' | undefined;
  /** As door()'s and windowOpening()'s, in cell heights. */
  lintel?: LintelOptions | boolean | undefined;
  jambs?: JambOptions | boolean | undefined;
  sill?: SillOptions | boolean | undefined;
}

/** Options of createWallPath: the wall's size (metres, or the path's units), its stones' size and look, and its openings. */
export interface WallPathOptions extends WallOptions {
  /** Height above the ground, in (0, 1000]. */
  height: number;
  /** Thickness, in (0, 100]. */
  thickness: number;
  /** Join the last point to the first (a courtyard, a tower); default false (two end faces). */
  closed?: boolean | undefined;
  /** Cell heights per unit, in (0, 1024]; default 4 (a cell 0.25 m high). A closed path's cells along it are stretched a little so that its length is a whole, even number of cells. */
  scale?: number | undefined;
  /** The top face: 'coping' (default: a course of coping stones across it) or 'flat' (no stones, for a material of its own through its group). */
  top?: 'coping' | 'flat' | undefined;
  /** Doors and windows, at most 256, none overlapping another, each on one straight run of the path. */
  openings?: readonly WallPathOpening[] | undefined;
  /** The look (as the materials take it): its aspect sets the cells' width; default 'castle'. */
  shading?: PresetName | ShadingChanges | undefined;
  /** As createWall's; default MIN_PIECE. */
  minPiece?: number | undefined;
}

/** Largest |coordinate| of a path point: float32 positions keep a tenth of a millimetre there. */
const POINT_LIMIT = 1e5;
/** Most openings along one path. */
const OPENINGS_MAX = 256;
/** A hole row's height, in cells: between bands, and past a face's ends. */
const GAP = 1;
/** Most cells an open path's faces run along: the wall's domain with room to spare. */
const ALONG_MAX = 2 ** 22;

/** A wall along `points` (a polyline of [x, z] on the ground) laid as `options` asks; RangeError (or TypeError) naming the bad argument, its range and why. */
export function createWallPath(points: readonly (readonly [number, number])[], options: WallPathOptions): WallPath {
  if (options === undefined) throw new TypeError('createWallPath takes an options object with at least { height, thickness }, got undefined');
  const o = checkOptions('createWallPath', options, ['height', 'thickness', 'closed', 'scale', 'top', 'openings', 'seed', 'colors', 'maxLine', 'shading', 'minPiece'], 'an options object { height, thickness, closed, scale, top, openings, seed, colors, maxLine, shading, minPiece }');
  const height = checkNumber('height', o.height, undefined, (v) => v > 0 && v <= 1000, '(0, 1000]');
  const thickness = checkNumber('thickness', o.thickness, undefined, (v) => v > 0 && v <= 100, '(0, 100]');
  const closed = checkBoolean('closed', o.closed, false);
  const up = checkNumber('scale', o.scale, 4, (v) => v > 0 && v <= 1024, '(0, 1024]');
  const top = o.top === undefined ? 'coping' : o.top;
  if (top !== 'coping' && top !== 'flat') throw new RangeError(`top must be 'coping' or 'flat', got ${formatValue(o.top)}`);
  const w = wallOptions({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const aspect = shadingOption(o.shading).aspect;
  const minPiece = checkMinPiece(o.minPiece);
  const pts = checkPoints(points, closed);
  const g = segments(pts, closed, thickness);
  // Cells along: the look's cell is `aspect` cell heights wide.
  const along = up / aspect;
  const total = g.before[g.length.length]!;
  let period = 0;
  if (closed) {
    // A whole, even number of cells round (the tileable wall's period), each face and the coping stretched to it.
    period = 2 * Math.max(2, Math.round((total * along) / 2));
    if (period > PERIOD_MAX) throw new RangeError(`a closed path's length must be at most ${PERIOD_MAX} cells round (the tileable wall's longest period), got ${total} units at ${along} cells per unit (${period} cells): lower scale or shorten the path`);
  }
  const H = height * up, T = thickness * up;
  const bands = [0, H + GAP, 2 * H + 2 * GAP] as const;
  const leaves = ([-1, 1] as const).map((sign, k) => leaf(g, pts, closed, thickness, sign, k === 0 ? 'right' : 'left', closed ? period : 0, along, bands[k]!)) as [Leaf, Leaf];
  const copingCells = closed ? period / total : along;
  if (!closed && Math.max(...leaves.map((l) => l.total * l.cells), total * copingCells) > ALONG_MAX) {
    throw new RangeError(`an open path's faces must run at most 2^22 cells, got ${Math.round(Math.max(...leaves.map((l) => l.total)) * along)}: lower scale or shorten the path`);
  }
  const frame0: PathGeometry = { points: pts, closed, height, thickness, top, up, ...g, leaves, copingCells, copingBand: bands[2] };
  const holes = checkHoles(o.openings, frame0, height);
  // Both faces' bands, the coping's, and a hole row over each.
  const rows = 2 * H + T + 3 * GAP;
  if (closed && rows > PERIOD_MAX) throw new RangeError(`a closed path's wall must be at most ${PERIOD_MAX} cells up in all (both faces, the coping and a row over each: 2 x height x scale + thickness x scale + 3), got ${rows}: lower scale or height`);
  const list = bandHoles(frame0, H, T, closed ? period : 0);
  // Each opening's frame laid into both leaves, over the bands' holes.
  (o.openings ?? []).forEach((given, k) => {
    const h = holes[k]!;
    for (const l of leaves) {
      const ua = leafU(l, h.segment, alongFace(frame0, l, h.segment, h.c0)), ub = leafU(l, h.segment, alongFace(frame0, l, h.segment, h.c1));
      const at = { x: Math.min(ua, ub), y: l.band + h.bottom * up, width: Math.abs(ub - ua), height: (h.top - h.bottom) * up, lintel: given.lintel, jambs: given.jambs };
      const kind = given.kind === undefined ? (h.bottom === 0 ? 'door' : 'window') : given.kind;
      const framed = kind === 'window' ? windowOpening({ ...at, sill: given.sill }) : door(at);
      if (closed && framed.some((r) => r.x0 < 0 || r.x1 > period)) {
        throw new RangeError(`openings[${k}] with its frame must not cross the closed path's first point (where its cells start again), got cells [${Math.min(...framed.map((r) => r.x0))}, ${Math.max(...framed.map((r) => r.x1))}] of [0, ${period}]: move it along`);
      }
      list.push(...framed);
    }
  });
  const wall = closed
    ? createTileableWall({ width: period, height: 2 * Math.ceil(rows / 2), ...w, openings: list, minPiece })
    : createWall({ ...w, openings: list, minPiece });
  const frame: PathFrame = Object.freeze({ ...frame0, holes, wall });
  const out: WallPath = Object.freeze({
    points: pts,
    closed,
    height,
    thickness,
    scale: up,
    top,
    length: total,
    wall,
    material: Object.freeze({ ...w, shading: o.shading, mapping: 'uv' as const, scale: Object.freeze([aspect, 1] as const), openings: wall, tileable: closed ? (wall as TileableWall) : null }),
  });
  keepFrame(out, frame);
  return out;
}

/** The path's points, checked and frozen. */
function checkPoints(points: unknown, closed: boolean): readonly (readonly [number, number])[] {
  const list = ownElements('path', points);
  const least = closed ? 3 : 2;
  if (!list || list.length < least || list.length > 2 ** 16) throw new RangeError(`path must be an array of ${least} to 65536 [x, z] points${closed ? ' (closed)' : ''}, got ${formatValue(points)}${list ? ` of ${list.length}` : ''}`);
  return Object.freeze(list.map((p, k) => {
    const xz = ownElements(`path[${k}]`, p);
    if (!xz || xz.length !== 2) throw new RangeError(`path[${k}] must be an [x, z] point, two numbers, got ${formatValue(p)}`);
    const [x, z] = xz.map((v, a) => checkNumber(`path[${k}][${a}]`, v, undefined, (n) => Math.abs(n) < POINT_LIMIT, `(-${POINT_LIMIT}, ${POINT_LIMIT})`));
    return Object.freeze([x!, z!] as const);
  }));
}

/** The segments of the path, their mitres, checked: no zero-length segment, no turn so sharp that a face folds back. */
function segments(pts: readonly (readonly [number, number])[], closed: boolean, thickness: number) {
  const n = closed ? pts.length : pts.length - 1;
  const dir: [number, number][] = [], normal: [number, number][] = [], length: number[] = [], before = [0];
  for (let i = 0; i < n; i++) {
    const a = pts[i]!, b = pts[(i + 1) % pts.length]!;
    const dx = b[0] - a[0], dz = b[1] - a[1], l = Math.hypot(dx, dz);
    if (!(l > 1e-6)) throw new RangeError(`path[${i}] and path[${(i + 1) % pts.length}] must be apart, got both at [${a[0]}, ${a[1]}]${closed && i === n - 1 ? ': a closed path joins its last point to its first, so leave the first out at the end' : ''}`);
    dir.push([dx / l, dz / l]);
    // Left of the walker, y up: up x along.
    normal.push([dz / l, -dx / l]);
    length.push(l);
    before.push(before[i]! + l);
  }
  const mitre = pts.map((_, i): [number, number] => {
    // An open path's ends are square to their segment.
    if (!closed && (i === 0 || i === n)) return [...normal[i === 0 ? 0 : n - 1]!];
    const a = normal[(i + n - 1) % n]!, b = normal[i % n]!, dot = a[0] * b[0] + a[1] * b[1];
    // The mitre's length grows as 1 / cos(turn / 2): a turn past 154 degrees is refused.
    if (!(1 + dot >= 0.1)) throw new RangeError(`the path turns by ${Math.round((Math.acos(Math.max(-1, Math.min(1, dot))) * 180) / Math.PI)} degrees at path[${i}]: at most 154 degrees, so that the faces' mitred corner stays near it`);
    return [(a[0] + b[0]) / (1 + dot), (a[1] + b[1]) / (1 + dot)];
  });
  // Each face's segment must keep a length once its corners are mitred.
  for (let i = 0; i < n; i++) {
    const d = dir[i]!, m0 = mitre[i]!, m1 = mitre[(i + 1) % pts.length]!;
    const s0 = m0[0] * d[0] + m0[1] * d[1], s1 = m1[0] * d[0] + m1[1] * d[1];
    for (const sign of [-1, 1]) {
      if (!(length[i]! + sign * (thickness / 2) * (s1 - s0) > 1e-6)) throw new RangeError(`the segment from path[${i}] is too short for a wall ${thickness} thick: its ${sign < 0 ? 'right' : 'left'} face vanishes between the mitred corners; thin the wall or lengthen the segment`);
    }
  }
  uncrossed(pts, closed, thickness, mitre);
  return { dir, normal, length, before, mitre };
}

/**
 * Refuses a path whose wall runs into itself: the footprint of each segment, the convex
 * quadrilateral between its faces' mitred corners, may touch only its neighbours'. (Two
 * segments close along the centre line, as round a tower of many, are kept apart by the
 * quads between them.) Candidates from a grid, then the separating axis test.
 */
function uncrossed(pts: readonly (readonly [number, number])[], closed: boolean, thickness: number, mitre: readonly (readonly [number, number])[]): void {
  const n = closed ? pts.length : pts.length - 1;
  const corner = (i: number, sign: number): [number, number] => {
    const p = pts[i % pts.length]!, m = mitre[i % pts.length]!;
    return [p[0] + sign * (thickness / 2) * m[0], p[1] + sign * (thickness / 2) * m[1]];
  };
  const quads = Array.from({ length: n }, (_, i) => [corner(i, -1), corner(i + 1, -1), corner(i + 1, 1), corner(i, 1)]);
  const box = quads.map((q) => [Math.min(...q.map((c) => c[0])), Math.max(...q.map((c) => c[0])), Math.min(...q.map((c) => c[1])), Math.max(...q.map((c) => c[1]))] as const);
  // A grid of cells about a segment's size: each quad is met only by those in its cells.
  const sizes = box.map((q) => Math.max(q[1] - q[0], q[3] - q[2])).sort((x, y) => x - y);
  const cell = Math.max(thickness, sizes[sizes.length >> 1]!);
  const grid = new Map<string, number[]>();
  // Overlap deeper than this (metres) is a crossing; touching, and rounding, are not.
  const EPS = 1e-6 * Math.max(1, thickness);
  const adjacent = (i: number, j: number) => Math.abs(i - j) === 1 || (closed && Math.abs(i - j) === n - 1);
  for (let i = 0; i < n; i++) {
    const [x0, x1, z0, z1] = box[i]!;
    const met = new Set<number>();
    for (let cx = Math.floor(x0 / cell); cx <= Math.floor(x1 / cell); cx++) {
      for (let cz = Math.floor(z0 / cell); cz <= Math.floor(z1 / cell); cz++) {
        const key = `${cx},${cz}`;
        const there = grid.get(key);
        for (const j of there ?? []) met.add(j);
        if (there) there.push(i);
        else grid.set(key, [i]);
      }
    }
    for (const j of met) {
      if (adjacent(i, j) || box[j]![0] >= x1 - EPS || x0 >= box[j]![1] - EPS || box[j]![2] >= z1 - EPS || z0 >= box[j]![3] - EPS) continue;
      if (overlap(quads[i]!, quads[j]!, EPS)) throw new RangeError(`the path runs into itself: the wall along the segment from path[${j}] overlaps the wall along the segment from path[${i}] (a wall ${thickness} thick); keep them apart`);
    }
  }
}

/** True when convex polygons `p` and `q` overlap by more than `eps` across every axis of their edges. */
function overlap(p: readonly (readonly [number, number])[], q: readonly (readonly [number, number])[], eps: number): boolean {
  for (const poly of [p, q]) {
    for (let k = 0; k < poly.length; k++) {
      const a = poly[k]!, b = poly[(k + 1) % poly.length]!;
      const ax = a[1] - b[1], az = b[0] - a[0], l = Math.hypot(ax, az);
      if (!(l > 0)) continue;
      let p0 = Infinity, p1 = -Infinity, q0 = Infinity, q1 = -Infinity;
      for (const c of p) {
        const t = (c[0] * ax + c[1] * az) / l;
        p0 = Math.min(p0, t);
        p1 = Math.max(p1, t);
      }
      for (const c of q) {
        const t = (c[0] * ax + c[1] * az) / l;
        q0 = Math.min(q0, t);
        q1 = Math.max(q1, t);
      }
      if (Math.min(p1, q1) - Math.max(p0, q0) <= eps) return false;
    }
  }
  return true;
}

/** Leaf `sign`'s face: its corners, its segments' lengths, and its cells along (stretched to `period` round where closed). */
function leaf(g: ReturnType<typeof segments>, pts: readonly (readonly [number, number])[], closed: boolean, thickness: number, sign: -1 | 1, side: WallPathSide, period: number, along: number, band: number): Leaf {
  const corners = pts.map((p, i) => [p[0] + sign * (thickness / 2) * g.mitre[i]![0], p[1] + sign * (thickness / 2) * g.mitre[i]![1]] as const);
  const lengths = g.length.map((_, i) => {
    const a = corners[i]!, b = corners[(i + 1) % pts.length]!;
    return Math.hypot(b[0] - a[0], b[1] - a[1]);
  });
  const before = [0];
  for (const l of lengths) before.push(before[before.length - 1]! + l);
  const total = before[before.length - 1]!;
  return Object.freeze({ side, sign, corners: Object.freeze(corners), lengths, before, total, cells: closed ? period / total : along, band });
}

/** The openings along the path, checked: each on one straight run, clear of the corners' mitres and of each other, below the wall's top. */
function checkHoles(value: unknown, f: PathGeometry, height: number): PathHole[] {
  if (value === undefined) return [];
  const list = ownElements('openings', value);
  if (!list || list.length > OPENINGS_MAX) throw new RangeError(`openings must be an array of at most ${OPENINGS_MAX} { at, width, bottom, top, kind } objects, got ${formatValue(value)}`);
  const total = f.before[f.length.length]!;
  const holes = list.map((given, k): PathHole => {
    const name = `openings[${k}]`;
    const o = checkOptions(name, given as WallPathOpening, ['at', 'width', 'bottom', 'top', 'kind', 'lintel', 'jambs', 'sill']);
    const at = checkNumber(`${name}.at`, o.at, undefined, (v) => v >= 0 && v < total, `[0, ${total}) (the path's length)`);
    const width = checkNumber(`${name}.width`, o.width, undefined, (v) => v > 0 && v <= total, `(0, ${total}]`);
    const bottom = checkNumber(`${name}.bottom`, o.bottom, 0, (v) => v >= 0 && v < height, `[0, ${height})`);
    const top = checkNumber(`${name}.top`, o.top, undefined, (v) => v > bottom && v < height, `(${bottom}, ${height}) (above its bottom, below the wall's top)`);
    if (o.kind !== undefined && o.kind !== 'door' && o.kind !== 'window') throw new RangeError(`${name}.kind must be 'door' or 'window', got ${formatValue(o.kind)}`);
    const c0 = at - width / 2, c1 = at + width / 2;
    const i = f.before.findIndex((b, s) => s < f.length.length && c0 >= b && c0 < f.before[s + 1]!);
    // Clear of both corners' mitres on both faces: a cut through the wall square to its run.
    const clear = (p: number) => (f.thickness / 2) * Math.abs(f.mitre[p % f.points.length]![0] * f.dir[i]![0] + f.mitre[p % f.points.length]![1] * f.dir[i]![1]);
    const lo = i < 0 ? NaN : f.before[i]! + clear(i), hi = i < 0 ? NaN : f.before[i + 1]! - clear(i + 1);
    if (!(c0 >= lo && c1 <= hi)) throw new RangeError(`${name} must lie on one straight run of the path, clear of its corners' mitres: its span [${c0}, ${c1}] along the path${i < 0 ? ' leaves the path' : ` leaves the run [${lo}, ${hi}] of the segment from path[${i}]`}`);
    return { segment: i, c0, c1, bottom, top };
  });
  const sorted = holes.map((h, k) => ({ ...h, k })).sort((a, b) => a.c0 - b.c0);
  for (let k = 1; k < sorted.length; k++) {
    const a = sorted[k - 1]!, b = sorted[k]!;
    if (b.c0 < a.c1) throw new RangeError(`openings[${a.k}] and openings[${b.k}] overlap along the path ([${a.c0}, ${a.c1}] and [${b.c0}, ${b.c1}]): give each its own span`);
  }
  return holes;
}

/** The holes that cut each band clean: a row over each (the wall's top, the coping's side), and an open path's ends. */
function bandHoles(f: PathGeometry, H: number, T: number, period: number): OpeningOptions[] {
  const lengths = [...f.leaves.map((l) => l.total * l.cells), f.before[f.length.length]! * f.copingCells];
  const spans = [[f.leaves[0].band, H], [f.leaves[1].band, H], [f.copingBand, T]] as const;
  const out: OpeningOptions[] = [];
  spans.forEach(([band, size], k) => {
    const end = lengths[k]!;
    if (period) {
      out.push({ x0: 0, y0: band + size, x1: period, y1: band + size + GAP, kind: 'hole' });
    } else {
      out.push({ x0: -2 * GAP, y0: band + size, x1: end + 2 * GAP, y1: band + size + GAP, kind: 'hole' });
      out.push({ x0: -2 * GAP, y0: band - GAP, x1: 0, y1: band + size + GAP, kind: 'hole' }, { x0: end, y0: band - GAP, x1: end + 2 * GAP, y1: band + size + GAP, kind: 'hole' });
    }
  });
  return out;
}
