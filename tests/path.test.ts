// A wall along a path (docs/PATHS.md): its mesh read back as a renderer draws it (each
// point's UV interpolated in the triangle under it), its bricks from the laid wall, its
// colliders in Rapier. The "done when": stones fold round every corner, no seam
// where a closed path closes, no triangle in an opening, no box in one, each box within
// 1 mm of its stone as drawn, and a ball resting on every face on the stone drawn there.
import { describe, expect, it } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { readmeExample } from './helpers.js';
import RAPIER from '@dimforge/rapier3d-compat';
import { wallPathColliders, wallPathMesh, type WallPathCollider, type WallPathMesh } from '../src/three.js';
import { createWallPath, type WallPath } from '../src/index.js';
import type { Brick } from '../src/index.js';

type V3 = [number, number, number];
const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** Triangles of a mesh: corners, uvs, normal, group's face. */
function triangles(m: WallPathMesh) {
  const out: { p: V3[]; uv: [number, number][]; n: V3; face: string }[] = [];
  for (const g of m.groups) {
    for (let k = g.start; k < g.start + g.count; k += 3) {
      const ids = [m.index[k]!, m.index[k + 1]!, m.index[k + 2]!];
      const p = ids.map((i) => [m.position[3 * i]!, m.position[3 * i + 1]!, m.position[3 * i + 2]!] as V3);
      out.push({ p, uv: ids.map((i) => [m.uv[2 * i]!, m.uv[2 * i + 1]!] as [number, number]), n: [m.normal[3 * ids[0]!]!, m.normal[3 * ids[0]! + 1]!, m.normal[3 * ids[0]! + 2]!], face: g.face });
    }
  }
  return out;
}

/** The UV a renderer draws at point q of the mesh's faces facing `n` (the triangle under it, interpolated), or null where no such face lies. */
function uvAt(tris: ReturnType<typeof triangles>, q: V3, n: V3, off = 1e-4): [number, number] | null {
  for (const t of tris) {
    if (dot(t.n, n) < 0.999) continue;
    const [a, b, c] = t.p as [V3, V3, V3];
    if (Math.abs(dot(sub(q, a), t.n)) > off) continue;
    const area = dot(cross(sub(b, a), sub(c, a)), t.n);
    const wa = dot(cross(sub(b, q), sub(c, q)), t.n) / area, wb = dot(cross(sub(c, q), sub(a, q)), t.n) / area, wc = 1 - wa - wb;
    if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
    return [wa * t.uv[0]![0] + wb * t.uv[1]![0] + wc * t.uv[2]![0], wa * t.uv[0]![1] + wb * t.uv[1]![1] + wc * t.uv[2]![1]];
  }
  return null;
}

/** A stone as a tileable wall repeats it: the same one in every period. */
function stoneOf(path: WallPath, b: Brick): string {
  const w = path.closed ? (path.wall as unknown as { width: number }).width : Infinity;
  const x0 = Number.isFinite(w) ? ((b.x0 % w) + w) % w : b.x0;
  return `${b.random.toFixed(12)} ${x0.toFixed(9)} ${b.y0.toFixed(9)} ${b.kind}`;
}

const SQUARE_OPENINGS = [{ at: 5, width: 1.2, top: 2.2 }, { at: 14, width: 1, bottom: 1, top: 2 }];
const square = () => createWallPath([[0, 0], [10, 0], [10, 8], [0, 8]], { height: 3, thickness: 0.5, closed: true, seed: 7, openings: SQUARE_OPENINGS });
const tower = () => createWallPath(Array.from({ length: 64 }, (_, k) => [3 * Math.cos((2 * Math.PI * k) / 64), -3 * Math.sin((2 * Math.PI * k) / 64)] as [number, number]), { height: 5, thickness: 0.6, closed: true, seed: 2, shading: 'cobblestone' });
const OPEN_OPENINGS = [{ at: 3, width: 1, top: 1.8, kind: 'door' as const }, { at: 5.5, width: 0.6, bottom: 0.8, top: 1.5, jambs: true }];
const open = () => createWallPath([[0, 0], [7, 0], [9, 4]], { height: 2, thickness: 0.4, seed: 5, openings: OPEN_OPENINGS });

/** A face's outward normal and its corner points per segment, from the mesh: the side quads of each segment. */
function corners(path: WallPath) {
  const pts = path.points, n = pts.length, t = path.thickness / 2;
  const out: { at: V3; before: V3; after: V3; nb: V3; na: V3 }[] = [];
  for (let i = path.closed ? 0 : 1; i < (path.closed ? n : n - 1); i++) {
    const p = pts[i]!, a = pts[(i + n - 1) % n]!, b = pts[(i + 1) % n]!;
    const d0 = norm([p[0] - a[0], 0, p[1] - a[1]]), d1 = norm([b[0] - p[0], 0, b[1] - p[1]]);
    const n0: V3 = [d0[2], 0, -d0[0]], n1: V3 = [d1[2], 0, -d1[0]];
    const m = norm([n0[0] + n1[0], 0, n0[2] + n1[2]]), k = t / dot(m, n0);
    for (const sign of [-1, 1]) {
      const c: V3 = [p[0] + sign * k * m[0], 0, p[1] + sign * k * m[2]];
      out.push({ at: c, before: d0, after: d1, nb: [sign * n0[0], 0, sign * n0[2]], na: [sign * n1[0], 0, sign * n1[2]] });
    }
  }
  return out;
}
function norm(v: V3): V3 {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
}

describe('a wall along a path', () => {
  for (const [name, make] of [['a closed square path', square], ['a round tower of 64 segments', tower], ['an open path', open]] as const) {
    // A closed path's first corner is where it closes: its cells start again there (u = 0 on one face, the period on the other).
    it(`${name}: a stone reaching a corner folds round it (the same brick 1 mm either side, on both faces, up the corner)`, () => {
      const path = make(), tris = triangles(wallPathMesh(path));
      let same = 0, joint = 0;
      for (const c of corners(path)) {
        for (let y = 0.013; y < path.height; y += 0.0971) {
          const p: V3 = [c.at[0], y, c.at[2]];
          const uvA = uvAt(tris, [p[0] - c.before[0] * 1e-3, y, p[2] - c.before[2] * 1e-3], c.nb), uvB = uvAt(tris, [p[0] + c.after[0] * 1e-3, y, p[2] + c.after[2] * 1e-3], c.na);
          expect(uvA && uvB, `${c.at} at ${y}`).toBeTruthy();
          const a = path.wall.brickAt(...uvA!), b = path.wall.brickAt(...uvB!);
          if (a.kind === 'hole' || b.kind === 'hole') continue;
          if (stoneOf(path, a) === stoneOf(path, b)) same++;
          else {
            // Else a joint runs up the corner itself: one of the two stones ends within 1 mm of the point (in cells: 1 mm at the path's cells per unit, with room for a closed path's stretch).
            expect(Math.min(a.distance, b.distance), `${c.at} at ${y}`).toBeLessThan((1.5e-3 * path.scale) / path.material.scale[0]);
            joint++;
          }
        }
      }
      expect(same).toBeGreaterThan(10 * Math.max(1, joint));
    });
  }

});

/** Segment i's frame: its first point, direction, left normal (y up) and the centre line's length before it. */
function segment(path: WallPath, i: number) {
  const pts = path.points, n = pts.length;
  let before = 0;
  for (let k = 0; k < i; k++) before += Math.hypot(pts[(k + 1) % n]![0] - pts[k]![0], pts[(k + 1) % n]![1] - pts[k]![1]);
  const a = pts[i]!, b = pts[(i + 1) % n]!, d = norm([b[0] - a[0], 0, b[1] - a[1]]);
  return { p: [a[0], 0, a[1]] as V3, d, n: [d[2], 0, -d[0]] as V3, before };
}

/** The segment an opening at centre-line distance `at` lies on. */
function segmentAt(path: WallPath, at: number) {
  const n = path.closed ? path.points.length : path.points.length - 1;
  for (let i = n - 1; i >= 0; i--) if (segment(path, i).before <= at) return segment(path, i);
  throw new Error('no segment');
}

/** Area of the part of a polygon where every `planes` function is positive (Sutherland-Hodgman, linear functions). */
function clippedArea(poly: V3[], planes: ((q: V3) => number)[]): number {
  let cur = poly;
  for (const f of planes) {
    const next: V3[] = [];
    cur.forEach((a, k) => {
      const b = cur[(k + 1) % cur.length]!, fa = f(a), fb = f(b);
      if (fa > 0) next.push(a);
      if (fa > 0 !== fb > 0) {
        const t = fa / (fa - fb);
        next.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
      }
    });
    cur = next;
    if (cur.length < 3) return 0;
  }
  let area: V3 = [0, 0, 0];
  for (let k = 1; k + 1 < cur.length; k++) area = [...area.map((v, j) => v + cross(sub(cur[k]!, cur[0]!), sub(cur[k + 1]!, cur[0]!))[j]!)] as V3;
  return Math.hypot(...area) / 2;
}

/** The box's axes in world space: x, y, z turned by its quaternion (a turn about y). */
function axes(b: WallPathCollider): [V3, V3, V3] {
  const [, qy, , qw] = b.quaternion, phi = 2 * Math.atan2(qy, qw);
  return [[Math.cos(phi), 0, -Math.sin(phi)], [0, 1, 0], [Math.sin(phi), 0, Math.cos(phi)]];
}

/** True when point q lies in box b (grown by `grow`). */
function holds(b: WallPathCollider, q: V3, grow = 0): boolean {
  const r = sub(q, b.center), ax = axes(b);
  return ax.every((a, k) => Math.abs(dot(r, a)) <= b.halfExtents[k]! + grow);
}

/** True when box b meets the open volume of an opening (its span along the run, between its heights, through the wall), shrunk by eps: separating axes in the ground plane, and the heights. */
function meets(b: WallPathCollider, seg: ReturnType<typeof segment>, c0: number, c1: number, y0: number, y1: number, thickness: number, eps: number): boolean {
  if (b.center[1] + b.halfExtents[1] <= y0 + eps || b.center[1] - b.halfExtents[1] >= y1 - eps) return false;
  const mid: V3 = [seg.p[0] + ((c0 + c1) / 2 - seg.before) * seg.d[0], 0, seg.p[2] + ((c0 + c1) / 2 - seg.before) * seg.d[2]];
  const [bx, , bz] = axes(b), boxAxes: [V3, number][] = [[bx, b.halfExtents[0]], [bz, b.halfExtents[2]]];
  const holeAxes: [V3, number][] = [[seg.d, (c1 - c0) / 2 - eps], [seg.n, thickness / 2 - eps]];
  const r = sub([b.center[0], 0, b.center[2]], mid);
  for (const [axis] of [...boxAxes, ...holeAxes]) {
    const reach = [...boxAxes, ...holeAxes].reduce((s, [a, h]) => s + Math.abs(dot(a, axis)) * h, 0);
    if (Math.abs(dot(r, axis)) >= reach) return false;
  }
  return true;
}

describe('a wall along a path: its openings and colliders', () => {
  const cases = [['a closed square path', square, SQUARE_OPENINGS], ['an open path', open, OPEN_OPENINGS], ['a round tower', tower, []]] as const;
  for (const [name, make, openings] of cases) {
    it(`${name}: no triangle lies in an opening, and no collider box meets one`, () => {
      const path = make(), mesh = wallPathMesh(path), tris = triangles(mesh), boxes = wallPathColliders(path);
      expect(boxes.length).toBeGreaterThan(100);
      for (const o of openings as readonly { at: number; width: number; bottom?: number; top: number }[]) {
        const seg = segmentAt(path, o.at), c0 = o.at - o.width / 2, c1 = o.at + o.width / 2, y0 = o.bottom ?? 0, e = 1e-6;
        const local = (q: V3) => ({ s: seg.before + dot(sub(q, seg.p), seg.d), w: dot(sub(q, seg.p), seg.n) });
        const planes = [(q: V3) => local(q).s - c0 - e, (q: V3) => c1 - e - local(q).s, (q: V3) => q[1] - y0 - e, (q: V3) => o.top - e - q[1], (q: V3) => path.thickness - Math.abs(local(q).w)];
        for (const t of tris) expect(clippedArea(t.p, planes), `a ${t.face} triangle in the opening at ${o.at}`).toBe(0);
        // The faces round it are there: a point on the face just beside the hole has a triangle.
        const beside: V3 = [seg.p[0] + (c0 - 0.01 - seg.before) * seg.d[0] - seg.n[0] * path.thickness / 2, (y0 + o.top) / 2, seg.p[2] + (c0 - 0.01 - seg.before) * seg.d[2] - seg.n[2] * path.thickness / 2];
        expect(uvAt(tris, beside, [-seg.n[0], 0, -seg.n[2]])).not.toBeNull();
        // The openings' boxes, shrunk by 0.1 mm (the openings are laid on a grid of 2^-16 cells, nudged off mortar lines by 2^-12).
        const inside = boxes.filter((b) => meets(b, seg, c0, c1, y0, o.top, path.thickness, 1e-4));
        expect(inside.map((b) => `${b.face} ${b.center}`), `boxes in the opening at ${o.at}`).toEqual([]);
        // The reveals close the cut: both jambs and the head, and a window's sill.
        expect(tris.filter((t) => t.face === 'reveal' && Math.abs(local(t.p[0]!).s - c0) < 1e-6 && Math.abs(local(t.p[1]!).s - c0) < 1e-6).length).toBe(4);
      }
    });

    it(`${name}: every box lies on its stone as the mesh draws it, and the boxes tile each face`, () => {
      const path = make(), tris = triangles(wallPathMesh(path)), boxes = wallPathColliders(path);
      const areas = new Map<string, number>();
      for (const b of boxes) {
        const [x, y, z] = axes(b), h = b.halfExtents;
        // The face the box is drawn on: its local z (sides) or y (top), out of the wall.
        const out = b.face === 'top' ? y : z, [p, q] = b.face === 'top' ? [x, z] : [x, y], [hp, hq] = b.face === 'top' ? [h[0], h[2]] : [h[0], h[1]];
        const reach = b.face === 'top' ? h[1] : h[2];
        // 1 mm in from each corner (half a box thinner than 2 mm: a sliver of mortar the core leaves between a hole and a stone nudged off a mortar line).
        const ip = Math.min(1e-3, hp / 2), iq = Math.min(1e-3, hq / 2);
        for (const [sp, sq] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
          const at: V3 = [0, 1, 2].map((k) => b.center[k]! + out[k]! * reach + p[k]! * sp! * (hp - ip) + q[k]! * sq! * (hq - iq)) as V3;
          const uv = uvAt(tris, at, out);
          expect(uv, `${b.face} box ${b.center}: its face`).not.toBeNull();
          expect(stoneOf(path, path.wall.brickAt(...uv!)), `${b.face} box ${b.center}`).toBe(stoneOf(path, b.bricks[0]!));
        }
        const key = `${b.face} ${b.segment}`;
        areas.set(key, (areas.get(key) ?? 0) + 4 * hp * hq);
      }
      // Each face's boxes cover it: its length by the height, less its openings (the top: its runs' straight parts).
      const n = path.closed ? path.points.length : path.points.length - 1;
      for (let i = 0; i < n; i++) {
        const seg = segment(path, i), next = segment(path, (i + 1) % path.points.length), prev = segment(path, (i + n - 1) % n);
        const holes = (openings as readonly { at: number; width: number; bottom?: number; top: number }[]).filter((o) => segmentAt(path, o.at).before === seg.before).reduce((s, o) => s + o.width * (o.top - (o.bottom ?? 0)), 0);
        const l = Math.hypot(next.p[0] - seg.p[0], next.p[2] - seg.p[2]) || (i === n - 1 && !path.closed ? Math.hypot(path.points[n]![0] - seg.p[0], path.points[n]![1] - seg.p[2]) : 0);
        // The faces' mitred lengths: half the thickness times tan(turn / 2) at each corner, outward longer.
        const half = (a: V3, b: V3) => (-path.thickness / 2) * (cross(a, b)[1] / (1 + dot(a, b)));
        const t0 = i === 0 && !path.closed ? 0 : half(prev.d, seg.d), t1 = i === n - 1 && !path.closed ? 0 : half(seg.d, next.d);
        for (const [side, sign] of [['right', -1], ['left', 1]] as const) {
          const face = l + sign * (t0 + t1);
          expect(areas.get(`${side} ${i}`), `${side} face of segment ${i}`).toBeCloseTo(face * path.height - holes, 3);
        }
        expect(areas.get(`top ${i}`), `top of segment ${i}`).toBeCloseTo((l - Math.abs(t0) - Math.abs(t1)) * path.thickness, 3);
      }
    });
  }

  it('Rapier: a ball falling onto every face, and onto the top, rests on it within 1 mm, on the box of the stone drawn under it; one thrown through a door passes', async () => {
    await RAPIER.init();
    const path = square(), tris = triangles(wallPathMesh(path)), boxes = wallPathColliders(path), r = 0.03;
    const drops: { from: V3; out: V3; face: WallPathCollider['face'] }[] = [];
    for (let i = 0; i < 4; i++) {
      const seg = segment(path, i);
      for (const [face, sign] of [['right', -1], ['left', 1]] as const) {
        for (const [along, y] of [[2.7, 0.61], [7.3, 2.45]] as const) {
          const out: V3 = [sign * seg.n[0], 0, sign * seg.n[2]], on = dot(sub(seg.p, seg.p), out) + path.thickness / 2 + 0.3;
          drops.push({ from: [seg.p[0] + along * seg.d[0] + out[0] * on, y, seg.p[2] + along * seg.d[2] + out[2] * on], out, face });
        }
      }
      drops.push({ from: [seg.p[0] + 4.1 * seg.d[0] + 0.07 * seg.n[0], path.height + 0.3, seg.p[2] + 4.1 * seg.d[2] + 0.07 * seg.n[2]], out: [0, 1, 0], face: 'top' });
    }
    for (const { from, out, face } of drops) {
      const world = new RAPIER.World({ x: -9.81 * out[0], y: -9.81 * out[1], z: -9.81 * out[2] });
      const body = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
      for (const c of boxes) {
        const [x, y, z, w] = c.quaternion;
        world.createCollider(RAPIER.ColliderDesc.cuboid(...c.halfExtents).setTranslation(...c.center).setRotation({ x, y, z, w }), body);
      }
      const ball = world.createRigidBody(RAPIER.RigidBodyDesc.dynamic().setTranslation(...from).setLinearDamping(2).setAngularDamping(2));
      world.createCollider(RAPIER.ColliderDesc.ball(r), ball);
      for (let s = 0; s < 240; s++) world.step();
      const t = ball.translation(), rest: V3 = [t.x, t.y, t.z];
      world.free();
      // Its radius out of the face drawn under it.
      const foot: V3 = [rest[0] - out[0] * r, rest[1] - out[1] * r, rest[2] - out[2] * r];
      const uv = uvAt(tris, foot, out, 1e-3);
      expect(uv, `${face} from ${from}: on the face within 1 mm`).not.toBeNull();
      const plane = tris.find((x) => dot(x.n, out) > 0.999 && Math.abs(dot(sub(foot, x.p[0]!), x.n)) < 1e-2)!;
      expect(Math.abs(dot(sub(foot, plane.p[0]!), plane.n)), `${face} from ${from}`).toBeLessThan(1e-3);
      const inside: V3 = [foot[0] - out[0] * 1e-4, foot[1] - out[1] * 1e-4, foot[2] - out[2] * 1e-4];
      const under = boxes.filter((b) => b.face === face && holds(b, inside, 1e-6)).map((b) => stoneOf(path, b.bricks[0]!));
      expect(under, `${face} from ${from}`).toContain(stoneOf(path, path.wall.brickAt(...uv!)));
    }
    // Through the door of the first run (at 5 m, 1.2 wide), and against the stones beside it.
    const world = new RAPIER.World({ x: 0, y: 0, z: 0 });
    const body = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
    for (const c of boxes) world.createCollider(RAPIER.ColliderDesc.cuboid(...c.halfExtents).setTranslation(...c.center).setRotation({ x: c.quaternion[0], y: c.quaternion[1], z: c.quaternion[2], w: c.quaternion[3] }), body);
    const thrown = (x: number) => {
      const ball = world.createRigidBody(RAPIER.RigidBodyDesc.dynamic().setTranslation(x, 1.1, -1).setLinvel(0, 0, 4));
      world.createCollider(RAPIER.ColliderDesc.ball(0.1).setRestitution(0.5), ball);
      return ball;
    };
    const through = thrown(5), stopped = thrown(3);
    for (let s = 0; s < 120; s++) world.step();
    expect(through.translation().z).toBeGreaterThan(1);
    expect(stopped.translation().z).toBeLessThan(-0.25);
    world.free();
  });
});

describe("README's path example", () => {
  it('runs and prints what it says', async () => {
    const { code, expected } = readmeExample('path');
    const file = join(mkdtempSync(join(tmpdir(), 'readme-path-')), 'example.ts'), lines: string[] = [];
    const src = code.replace("'stochastic-wall/three'", JSON.stringify(resolve(__dirname, '../src/three.ts'))).replace("'stochastic-wall'", JSON.stringify(resolve(__dirname, '../src/index.ts'))).replaceAll('console.log(', '__log(');
    writeFileSync(file, `const __log = (...a: unknown[]) => (globalThis as any).__readmePath.push(a.join(' '));\n${src}`);
    (globalThis as unknown as { __readmePath: string[] }).__readmePath = lines;
    await import(pathToFileURL(file).href);
    expect(lines).toEqual(expected);
  });
});

describe('createWallPath refuses what it cannot build, naming the argument', () => {
  const ok = { height: 3, thickness: 0.5 };
  it.each([
    [[[0, 0]], ok, 'path must be an array of 2 to 65536 [x, z] points'],
    [[[0, 0], [0, 0]], ok, 'path[0] and path[1] must be apart'],
    [[[0, 0], [4, 0], [4, 4], [0, 0]], { ...ok, closed: true }, 'a closed path joins its last point to its first'],
    [[[0, 0], [4, 0], [0, 0.2]], ok, 'the path turns by 177 degrees at path[1]'],
    [[[0, 0], [0.3, 0], [0.3, 4]], { height: 3, thickness: 1 }, 'too short for a wall 1 thick'],
    // A figure of eight, a path that comes back alongside itself closer than its thickness, and a closed one that folds over its start.
    [[[0, 0], [4, 4], [4, 0], [0, 4]], ok, 'the path runs into itself: the wall along the segment from path[0] overlaps the wall along the segment from path[2] (a wall 0.5 thick)'],
    [[[0, 0], [6, 0], [6, 0.6], [1, 0.4]], ok, 'the wall along the segment from path[0] overlaps the wall along the segment from path[2]'],
    [[[0, 0], [6, 0], [0, 4], [6, 4]], { ...ok, closed: true }, 'the path runs into itself: the wall along the segment from path[1] overlaps the wall along the segment from path[3]'],
    [[[0, 0], [4, 0]], { height: 0, thickness: 0.5 }, 'height must be a number in (0, 1000]'],
    [[[0, 0], [4, 0]], { ...ok, top: 'round' }, "top must be 'coping' or 'flat'"],
    [[[0, 0], [4, 0]], { ...ok, openings: [{ at: 2, width: 1, top: 3 }] }, "openings[0].top must be a number in (0, 3) (above its bottom, below the wall's top)"],
    [[[0, 0], [4, 0], [4, 4]], { ...ok, openings: [{ at: 4, width: 1, top: 2 }] }, 'openings[0] must lie on one straight run of the path'],
    [[[0, 0], [8, 0]], { ...ok, openings: [{ at: 2, width: 1, top: 2 }, { at: 2.5, width: 1, top: 2 }] }, 'openings[0] and openings[1] overlap along the path'],
    [[[0, 0], [8, 0], [8, 8], [0, 8]], { ...ok, closed: true, openings: [{ at: 0.8, width: 1, top: 2, jambs: true }] }, "with its frame must not cross the closed path's first point"],
    [[[0, 0], [800, 0], [800, 800], [0, 800]], { ...ok, closed: true }, "a closed path's length must be at most 4096 cells round"],
  ] as const)('%j %j', (points, options, message) => {
    expect(() => createWallPath(points as never, options as never)).toThrow(message);
  });
  it('takes nothing but a wall path in the mesh and the colliders', () => {
    expect(() => wallPathMesh({} as never)).toThrow(TypeError);
    expect(() => wallPathColliders(open(), { depth: 1 })).toThrow('depth must be a number in (0, 0.4]');
  });
});
