/**
 * The mesh of a wall along a path (docs/PATHS.md), as plain arrays: both faces with the
 * openings cut through, the top, an open path's two ends and every opening's reveals,
 * with UVs in the wall's cells. A face's u runs along it (mitred corners share theirs,
 * so a stone reaching a corner folds round it); an end or a reveal is a cut through the
 * two leaves, each half showing its leaf's stones folded back from the edge (mirrored),
 * so the cut stones of the face beside it show end on. Engine-free: three.js and any
 * other engine build their geometry from these arrays.
 */
import { alongFace, centre, frameOf, leafRise, leafU, type Leaf, type PathFrame, type WallPath } from './frame.js';

/** The kinds of face, in the order of their groups' material index: a game may give each its own material. */
export const WALL_PATH_FACES = ['side', 'top', 'end', 'reveal'] as const;
/** A kind of face of a wall along a path. */
export type WallPathFace = (typeof WALL_PATH_FACES)[number];

/** The mesh as arrays: positions, normals and UVs (cells) per vertex, triangles by index, and one group of triangles per kind of face present. */
export interface WallPathMesh {
  readonly position: Float32Array;
  readonly normal: Float32Array;
  readonly uv: Float32Array;
  readonly index: Uint32Array;
  /** start and count in indices; materialIndex the kind's place in WALL_PATH_FACES. */
  readonly groups: readonly { readonly start: number; readonly count: number; readonly materialIndex: number; readonly face: WallPathFace }[];
}

type P3 = readonly [number, number, number];
type UV = readonly [number, number];

/** Quads collected per kind of face. */
class Builder {
  readonly parts = WALL_PATH_FACES.map(() => ({ position: [] as number[], normal: [] as number[], uv: [] as number[], index: [] as number[] }));

  /** A quad p0 p1 p2 p3 (in order round it) facing `n`, wound counter-clockwise seen from the side it faces. */
  quad(face: WallPathFace, p: readonly [P3, P3, P3, P3], t: readonly [UV, UV, UV, UV], n: P3): void {
    const part = this.parts[WALL_PATH_FACES.indexOf(face)]!;
    const e1 = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]], e2 = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
    const facing = (e1[1]! * e2[2]! - e1[2]! * e2[1]!) * n[0] + (e1[2]! * e2[0]! - e1[0]! * e2[2]!) * n[1] + (e1[0]! * e2[1]! - e1[1]! * e2[0]!) * n[2];
    const order = facing >= 0 ? [0, 1, 2, 3] : [3, 2, 1, 0];
    const base = part.position.length / 3;
    for (const k of order) {
      part.position.push(...p[k]!);
      part.normal.push(...n);
      part.uv.push(...t[k]!);
    }
    part.index.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }

  mesh(): WallPathMesh {
    const count = (k: 'position' | 'uv' | 'index') => this.parts.reduce((s, p) => s + p[k].length, 0);
    const position = new Float32Array(count('position')), normal = new Float32Array(position.length), uv = new Float32Array(count('uv')), index = new Uint32Array(count('index'));
    const groups: { start: number; count: number; materialIndex: number; face: WallPathFace }[] = [];
    let v = 0, i = 0;
    this.parts.forEach((p, k) => {
      position.set(p.position, v * 3);
      normal.set(p.normal, v * 3);
      uv.set(p.uv, v * 2);
      index.set(p.index.map((x) => x + v), i);
      if (p.index.length) groups.push({ start: i, count: p.index.length, materialIndex: k, face: WALL_PATH_FACES[k]! });
      v += p.position.length / 3;
      i += p.index.length;
    });
    return { position, normal, uv, index, groups };
  }
}

/** The mesh of `path` (createWallPath's) as arrays; TypeError for anything else. */
export function wallPathMesh(path: WallPath): WallPathMesh {
  const f = frameOf(path, 'wallPathMesh');
  const b = new Builder();
  const segments = f.length.length;
  for (let i = 0; i < segments; i++) {
    for (const l of f.leaves) sideFace(b, f, l, i);
    topFace(b, f, i);
  }
  if (!f.closed) {
    cutFace(b, f, 'end', 0, 0, 1, 0, f.height);
    cutFace(b, f, 'end', segments - 1, f.before[segments]!, -1, 0, f.height);
  }
  for (const h of f.holes) {
    cutFace(b, f, 'reveal', h.segment, h.c0, -1, h.bottom, h.top);
    cutFace(b, f, 'reveal', h.segment, h.c1, 1, h.bottom, h.top);
    flatReveal(b, f, h.segment, h.c0, h.c1, h.top, 1);
    if (h.bottom > 0) flatReveal(b, f, h.segment, h.c0, h.c1, h.bottom, -1);
  }
  return b.mesh();
}

/** Leaf `l`'s face of segment i: its rectangle (along the face, up) less the openings, in quads between their sides. */
function sideFace(b: Builder, f: PathFrame, l: Leaf, i: number): void {
  const holes = f.holes.filter((h) => h.segment === i).map((h) => ({ a0: alongFace(f, l, i, h.c0), a1: alongFace(f, l, i, h.c1), y0: h.bottom, y1: h.top }));
  const length = l.lengths[i]!;
  const as = [...new Set([0, length, ...holes.flatMap((h) => [h.a0, h.a1])])].sort((x, y) => x - y);
  const ys = [...new Set([0, f.height, ...holes.flatMap((h) => [h.y0, h.y1])])].sort((x, y) => x - y);
  const c = l.corners[i]!, d = f.dir[i]!, nrm = f.normal[i]!;
  const n: P3 = [l.sign * nrm[0], 0, l.sign * nrm[1]];
  const at = (a: number, y: number): P3 => [c[0] + a * d[0], y, c[1] + a * d[1]];
  const uv = (a: number, y: number): UV => [leafU(l, i, a), l.band + y * f.up];
  for (let x = 0; x + 1 < as.length; x++) {
    for (let y = 0; y + 1 < ys.length; y++) {
      const a0 = as[x]!, a1 = as[x + 1]!, y0 = ys[y]!, y1 = ys[y + 1]!;
      const am = (a0 + a1) / 2, ym = (y0 + y1) / 2;
      if (holes.some((h) => am > h.a0 && am < h.a1 && ym > h.y0 && ym < h.y1)) continue;
      b.quad('side', [at(a0, y0), at(a1, y0), at(a1, y1), at(a0, y1)], [uv(a0, y0), uv(a1, y0), uv(a1, y1), uv(a0, y1)], n);
    }
  }
}

/** The top of segment i: the quad between both faces' corners, its UVs the coping band's (the centre line's cells along, across in cell heights) projected square to the run, or none for 'flat'. */
function topFace(b: Builder, f: PathFrame, i: number): void {
  const j = (i + 1) % f.points.length, [r, l] = f.leaves;
  const quad = [r.corners[i]!, r.corners[j]!, l.corners[j]!, l.corners[i]!];
  const p = f.points[i]!, d = f.dir[i]!, n = f.normal[i]!;
  const uv = ([x, z]: readonly [number, number]): UV => {
    if (f.top === 'flat') return [0, 0];
    const s = (x - p[0]) * d[0] + (z - p[1]) * d[1], w = (x - p[0]) * n[0] + (z - p[1]) * n[1];
    return [(f.before[i]! + s) * f.copingCells, f.copingBand + (w + f.thickness / 2) * f.up];
  };
  b.quad('top', quad.map(([x, z]) => [x, f.height, z] as const) as unknown as [P3, P3, P3, P3], quad.map(uv) as unknown as [UV, UV, UV, UV], [0, 1, 0]);
}

/**
 * A cut square across the wall at centre-line distance c of segment i, from y0 to y1: an
 * open path's end or an opening's jamb. `wall` is +1 where the wall lies at larger c,
 * -1 where at smaller; the cut faces away from it. Each leaf's half shows that leaf's
 * stones folded back from the face's edge: u runs into the wall as the cut goes in.
 */
function cutFace(b: Builder, f: PathFrame, face: 'end' | 'reveal', i: number, c: number, wall: 1 | -1, y0: number, y1: number): void {
  const d = f.dir[i]!, nrm = f.normal[i]!, [x, z] = centre(f, i, c), half = f.thickness / 2;
  const n: P3 = [-wall * d[0], 0, -wall * d[1]];
  for (const l of f.leaves) {
    const edge = leafU(l, i, alongFace(f, l, i, c)), step = wall * leafRise(l) * l.cells;
    const at = (e: number, y: number): P3 => [x + (l.sign * half - l.sign * e) * nrm[0], y, z + (l.sign * half - l.sign * e) * nrm[1]];
    const uv = (e: number, y: number): UV => [edge + step * e, l.band + y * f.up];
    b.quad(face, [at(0, y0), at(half, y0), at(half, y1), at(0, y1)], [uv(0, y0), uv(half, y0), uv(half, y1), uv(0, y1)], n);
  }
}

/** An opening's soffit (`wall` +1: the wall above, facing down) or sill (-1: the wall below, facing up) at height y, from c0 to c1 along segment i. */
function flatReveal(b: Builder, f: PathFrame, i: number, c0: number, c1: number, y: number, wall: 1 | -1): void {
  const nrm = f.normal[i]!, half = f.thickness / 2;
  for (const l of f.leaves) {
    const at = (c: number, e: number): P3 => {
      const [x, z] = centre(f, i, c), w = l.sign * half - l.sign * e;
      return [x + w * nrm[0], y, z + w * nrm[1]];
    };
    const uv = (c: number, e: number): UV => [leafU(l, i, alongFace(f, l, i, c)), l.band + (y + wall * e) * f.up];
    b.quad('reveal', [at(c0, 0), at(c1, 0), at(c1, half), at(c0, half)], [uv(c0, 0), uv(c1, 0), uv(c1, half), uv(c0, half)], [0, -wall, 0]);
  }
}

/** What wallPathGeometry needs of an engine's geometry: three.js's BufferGeometry has it. */
export interface GeometryLike {
  setAttribute(name: string, attribute: never): unknown;
  setIndex(index: never): unknown;
  addGroup(start: number, count: number, materialIndex?: number): void;
}

/** `mesh` into a new geometry of the engine's classes (three.js's BufferGeometry and BufferAttribute, from 'three' or 'three/webgpu'). */
export function geometryOf<G extends GeometryLike>(mesh: WallPathMesh, Geometry: new () => G, Attribute: new (array: Float32Array | Uint32Array, itemSize: number) => unknown): G {
  const g = new Geometry();
  g.setAttribute('position', new Attribute(mesh.position, 3) as never);
  g.setAttribute('normal', new Attribute(mesh.normal, 3) as never);
  g.setAttribute('uv', new Attribute(mesh.uv, 2) as never);
  g.setIndex(new Attribute(mesh.index, 1) as never);
  for (const group of mesh.groups) g.addGroup(group.start, group.count, group.materialIndex);
  return g;
}
