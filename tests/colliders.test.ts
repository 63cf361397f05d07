// wallColliders: one box per brick of a region, their union the region (less the gaps),
// rows merged on request, in the units the materials map the wall in; and the cannon-es
// and Rapier examples (examples/physics/), run as they are.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall, door, windowOpening } from '../src/index.js';
import RAPIER from '@dimforge/rapier3d-compat';
import * as THREE from 'three';
import { wallMeshPoint, wallColliders, wallPoint, wallWorldColliders, wallWorldPoint, type WallCollider, type WallFace, type WallWorldCollider } from '../src/three.js';
import { presets } from '../src/core/shading.js';
import { dropBall } from '../examples/physics/cannon.js';
import { dropBallRapier } from '../examples/physics/rapier.js';

/** The boxes whose faces hold point (x, y), grown by `e` on each side (centre and half extents round: e > 0 finds every box touching it, e < 0 only boxes it is well inside). */
const within = (boxes: WallCollider[], x: number, y: number, e: number) =>
  boxes.filter((b) => Math.abs(x - b.center[0]) <= b.halfExtents[0] + e && Math.abs(y - b.center[1]) <= b.halfExtents[1] + e);
/** The box holding (x, y), checking that every point lies in one box (covered) and in no two (no overlap). */
function containing(boxes: WallCollider[], x: number, y: number): WallCollider[] {
  expect(within(boxes, x, y, 1e-12).length).toBeGreaterThanOrEqual(1);
  expect(within(boxes, x, y, -1e-12).length).toBeLessThanOrEqual(1);
  return within(boxes, x, y, 1e-12);
}

describe('wallColliders', () => {
  const wall = createWall({ seed: 5, colors: 4, maxLine: 3 });
  const options = { seed: 5, maxLine: 3, scale: [6, 4] as [number, number], origin: [30, -12] as [number, number] };
  const region = { x0: -0.7, y0: 0.3, x1: 2.1, y1: 1.9 };

  it('gives one box per brick of the region, each the brick (clipped) in mapping units, their union the region', () => {
    const boxes = wallColliders(wall, region, options);
    const [cx0, cy0] = wallPoint({ x: region.x0, y: region.y0 }, options), [cx1, cy1] = wallPoint({ x: region.x1, y: region.y1 }, options);
    const bricks = wall.bricksIn(cx0, cy0, cx1, cy1);
    expect(boxes.length).toBe(bricks.length);
    expect(new Set(boxes.map((b) => b.bricks[0]!.id)).size).toBe(boxes.length);
    const area = boxes.reduce((a, b) => a + 4 * b.halfExtents[0] * b.halfExtents[1], 0);
    expect(area).toBeCloseTo((region.x1 - region.x0) * (region.y1 - region.y0), 9);
    fc.assert(fc.property(fc.double({ min: region.x0, max: region.x1, noNaN: true }), fc.double({ min: region.y0, max: region.y1, noNaN: true }), (x, y) => {
      fc.pre(x < region.x1 && y < region.y1);
      // One box holds each point, and it is the brick the core names there.
      expect(containing(boxes, x, y).map((b) => b.bricks[0]!.id)).toContain(wall.brickAt(...wallPoint({ x, y }, options)).id);
    }), { numRuns: 2000 });
    for (const b of boxes) expect(b.center[2]).toBeCloseTo(-b.halfExtents[2]);
    expect(boxes[0]!.halfExtents[2]).toBeCloseTo(1 / 8); // depth: one cell height, 1 / scale[1]
  });

  it('gives no box in a hole: a wall laid around a door and a window, boxes for its stones and fills only', () => {
    const laid = createWall({ seed: 5, colors: 4, maxLine: 3, openings: [...door({ x: 0.4, y: 0, width: 1.5, height: 3 }), ...windowOpening({ x: 3.2, y: 1, width: 1.2, height: 1.4 })] });
    const o = { seed: 5, maxLine: 3 }, r = { x0: -2, y0: -1, x1: 6, y1: 5 };
    const boxes = wallColliders(laid, r, o);
    const holes = laid.openings.filter((h) => h.kind === 'hole');
    const inHole = (x: number, y: number) => holes.some((h) => h.x0 <= x && x < h.x1 && h.y0 <= y && y < h.y1);
    // Boxes are in mapping units; the wall's openings in cells (wallPoint maps one to the other).
    const [ox, oy] = wallPoint({ x: 0, y: 0 }, o), [ux, uy] = wallPoint({ x: 1, y: 1 }, o), kx = ux - ox, ky = uy - oy;
    for (const b of boxes) {
      expect(b.bricks.every((k) => k.kind !== 'hole')).toBe(true);
      expect(inHole(...wallPoint({ x: b.center[0], y: b.center[1] }, o))).toBe(false);
    }
    const area = boxes.reduce((a, b) => a + 4 * b.halfExtents[0] * b.halfExtents[1], 0) * kx * ky;
    const [cx0, cy0] = wallPoint({ x: r.x0, y: r.y0 }, o), [cx1, cy1] = wallPoint({ x: r.x1, y: r.y1 }, o);
    const clip = (h: (typeof holes)[number]) => Math.max(0, Math.min(h.x1, cx1) - Math.max(h.x0, cx0)) * Math.max(0, Math.min(h.y1, cy1) - Math.max(h.y0, cy0));
    expect(area).toBeCloseTo((cx1 - cx0) * (cy1 - cy0) - holes.reduce((a, h) => a + clip(h), 0), 6);
    expect(boxes.some((b) => b.bricks[0]!.kind === 'stone' && b.bricks[0]!.opening >= 0)).toBe(true); // the lintels and the sill stand
    // The material's own options will do, openings and all; those of another laid wall are refused.
    expect(wallColliders(laid, r, { ...o, colors: 4, openings: laid })).toEqual(boxes);
    expect(() => wallColliders(laid, r, { ...o, colors: 4, openings: createWall({ seed: 5, maxLine: 3, openings: [{ x0: 0, y0: 0, x1: 1, y1: 1 }] }) })).toThrow('wallColliders was given options whose openings are another wall than its wall');
  });

  it('merges the bricks of a row into one box, with the same union; a gap shrinks every box', () => {
    const boxes = wallColliders(wall, region, options), merged = wallColliders(wall, region, { ...options, mergeRows: true });
    expect(merged.length).toBeLessThan(boxes.length);
    expect(merged.reduce((n, b) => n + b.bricks.length, 0)).toBe(boxes.length);
    const area = (bs: WallCollider[]) => bs.reduce((a, b) => a + 4 * b.halfExtents[0] * b.halfExtents[1], 0);
    expect(area(merged)).toBeCloseTo(area(boxes), 9);
    fc.assert(fc.property(fc.double({ min: region.x0, max: region.x1, noNaN: true }), fc.double({ min: region.y0, max: region.y1, noNaN: true }), (x, y) => {
      fc.pre(x < region.x1 && y < region.y1);
      expect(containing(merged, x, y).flatMap((b) => b.bricks.map((k) => k.id))).toContain(wall.brickAt(...wallPoint({ x, y }, options)).id);
    }), { numRuns: 1000 });
    const gapped = wallColliders(wall, region, { ...options, gap: 0.01, depth: 0.3 });
    for (const [k, b] of gapped.entries()) {
      expect(b.halfExtents[0]).toBeCloseTo(boxes[k]!.halfExtents[0] - 0.005, 12);
      expect(b.halfExtents[2]).toBe(0.15);
    }
  });

  it('maps as the materials do: the aspect of the shading, the origin, a number scale', () => {
    const b = wallColliders(wall, { x0: 0, y0: 0, x1: 1, y1: 1 }, { seed: 5, maxLine: 3, scale: 3, shading: 'magma' });
    const cells = b.map((c) => c.bricks[0]!).map((k) => (Math.min(k.x1, 3 / presets.magma.aspect) - Math.max(k.x0, 0)) * (Math.min(k.y1, 3) - Math.max(k.y0, 0)));
    expect(cells.reduce((a, c) => a + c, 0)).toBeCloseTo((3 / presets.magma.aspect) * 3, 9);
  });

  it('refuses bad arguments, naming them', () => {
    const bad: [unknown, unknown, unknown, string][] = [
      [null, region, {}, 'wallColliders takes wall, a Wall'],
      [wall, { x0: 0, y0: 0, x1: 0, y1: 1 }, {}, 'region must have x0 < x1 and y0 < y1'],
      [wall, { x0: 0, y0: NaN, x1: 1, y1: 1 }, {}, 'region.y0 must be a finite number, got NaN'],
      [wall, region, { depth: 0 }, 'depth must be a number in (0, 1e6], got 0'],
      [wall, region, { gap: -1 }, 'gap must be a number in [0, 1e6), got -1'],
      [wall, region, { mergeRows: 'yes' }, 'mergeRows must be true or false'],
      [wall, region, { scale: [1, 0] }, 'scale[1] must be a number in (0, 1048576], got 0'],
      [wall, region, { deep: 1 }, 'unknown option "deep"'],
      // In the user's terms: the region's field, its value as given, the cells it meets.
      [wall, { x0: 0, y0: 0, x1: 0, y1: 1 }, {}, 'region must have x0 < x1 and y0 < y1, got [0, 0) x [0, 1)'],
      [wall, { x0: 0, y0: 0, x1: 1e300, y1: 1 }, {}, "region.x1 must lie on the wall's domain, |origin + x1 x scale| < 2^23 cells, got 1e+300"],
      [wall, { x0: 0, y0: 0, x1: 2000, y1: 2000 }, { scale: 1 }, 'wallColliders takes a region of at most 2^20 cells, got 4000000 (2000 x 2000 cells for region [0, 2000) x [0, 2000)): split it'],
      // Every option of the material checked, and the wall made with its seed, colors and maxLine.
      [wall, region, { samples: 99 }, 'samples must be an integer in [1, 32], got 99'],
      [wall, region, { antialias: 'no' }, 'antialias must be true or false'],
      [wall, region, { seed: wall.seed + 1 }, `wallColliders was given a wall of seed ${wall.seed} with options of seed ${wall.seed + 1}`],
      [wall, region, { maxLine: wall.maxLine + 1 }, 'wallColliders was given a wall of maxLine'],
    ];
    for (const [w, r, o, message] of bad) expect(() => wallColliders(w as never, r as never, o as never)).toThrow(message);
  });

  it('gives no box of zero size: a region narrower than a float step has none', () => {
    expect(wallColliders(wall, { x0: 0, y0: 0, x1: 5e-324, y1: 1 })).toEqual([]);
    for (const c of wallColliders(wall, { x0: 0, y0: 0, x1: 1e-300, y1: 1 })) for (const h of c.halfExtents) expect(h).toBeGreaterThan(0);
  });
});

describe('the physics examples: cannon-es and Rapier', () => {
  it.each([
    ['cannon-es', async (x: number, y: number) => dropBall(x, y)],
    ['Rapier', dropBallRapier],
  ])('%s rests a dropped ball on the floor of brick boxes, on the brick the core names under it', async (_, drop) => {
    for (const [x, y] of [[1.3, 0.7], [3.1, 1.55], [2.2, 0.9]] as const) {
      const r = await drop(x, y);
      expect(r.boxes).toBeGreaterThan(100);
      expect(r.rest[2]).toBeCloseTo(0.05, 2); // on the face (z = 0), its radius above
      expect(r.fall).toBeLessThan(0.01); // at rest on it (it may roll off a gap's edge)
      expect(r.under).toBe(r.core);
    }
  });
});

describe('wallWorldColliders: world boxes of a box drawn with a world or triplanar mapping', () => {
  const NORMALS: Record<WallFace, [number, number, number]> = { '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1] };
  /** The box of `boxes` that holds point p (within 1e-9), or none. */
  const holding = (boxes: WallWorldCollider[], p: [number, number, number]) => boxes.filter((b) => b.center.every((c, k) => Math.abs(p[k]! - c) <= b.halfExtents[k]! + 1e-9));

  it('each face\'s boxes reach depth inward from it and tile it, each box the brick wallWorldPoint names at its face', () => {
    const options = { seed: 8, colors: 5, maxLine: 3, mapping: 'world', scale: 2, origin: [3, -7], shading: 'ashlar', depth: 0.25 } as const;
    const wall = createWall({ seed: 8, colors: 5, maxLine: 3 });
    const box = { min: { x: -1.5, y: 0.25, z: 2 }, max: { x: 1, y: 2, z: 3.5 } };
    const boxes = wallWorldColliders(wall, box, options);
    const lo = [box.min.x, box.min.y, box.min.z], hi = [box.max.x, box.max.y, box.max.z];
    for (const face of Object.keys(NORMALS) as WallFace[]) {
      const n = NORMALS[face], k = n.findIndex((v) => v !== 0), at = n[k]! > 0 ? hi[k]! : lo[k]!;
      const mine = boxes.filter((b) => b.face === face);
      expect(mine.length, face).toBeGreaterThan(4);
      let area = 0;
      for (const b of mine) {
        // From the face inward, depth deep.
        expect(Math.abs(b.center[k]! - (at - n[k]! * 0.125)), face).toBeLessThan(1e-12);
        expect(b.halfExtents[k]).toBeCloseTo(0.125, 12);
        area += (4 * b.halfExtents.reduce((p, h) => p * h, 1)) / b.halfExtents[k]!;
        // The brick under the box's middle, as the face draws it.
        const p = [...b.center] as [number, number, number];
        p[k] = at;
        const brick = wall.brickAt(...wallWorldPoint({ x: p[0], y: p[1], z: p[2] }, { x: n[0], y: n[1], z: n[2] }, options));
        expect(b.bricks.map((x) => x.id), face).toContain(brick.id);
      }
      const side = [0, 1, 2].filter((a) => a !== k).reduce((p, a) => p * (hi[a]! - lo[a]!), 1);
      expect(area, face).toBeCloseTo(side, 9);
    }
    expect(wallWorldColliders(wall, box, { ...options, faces: ['+y'] }).every((b) => b.face === '+y')).toBe(true);
    expect(wallWorldColliders(wall, box, { ...options, mapping: 'triplanar' })).toEqual(boxes);
  });

  it("with mapping 'box', the boxes lie in the mesh's frame: placed at the mesh's position and rotation, each lies under the brick wallMeshPoint names at its face", () => {
    const options = { seed: 4, colors: 6, maxLine: 4, mapping: 'box', scale: 3, depth: 0.1 } as const;
    const wall = createWall({ seed: 4, colors: 6, maxLine: 4 });
    const mesh = new THREE.Object3D();
    mesh.position.set(3, 1, -2);
    mesh.rotation.set(0.3, 0.9, -0.4);
    mesh.scale.set(2, 1, 0.5);
    mesh.updateMatrixWorld();
    // A 1.4 x 1.2 x 1.6 box geometry on that mesh: its bounding box, scaled, in the frame.
    const half = new THREE.Vector3(0.7, 0.6, 0.8).multiply(mesh.scale);
    const boxes = wallWorldColliders(wall, { min: half.clone().negate(), max: half }, options);
    // A rigid body's pose: the mesh's position and rotation, no scale.
    const pose = new THREE.Matrix4().compose(mesh.position, mesh.quaternion, new THREE.Vector3(1, 1, 1));
    expect(boxes.length).toBeGreaterThan(30);
    for (const b of boxes) {
      const n = NORMALS[b.face], k = n.findIndex((v) => v !== 0);
      const face = new THREE.Vector3(...b.center).setComponent(k, n[k]! * half.getComponent(k)).applyMatrix4(pose);
      const normal = new THREE.Vector3(...n).applyQuaternion(mesh.quaternion);
      expect(b.bricks.map((x) => x.id), b.face).toContain(wall.brickAt(...wallMeshPoint(face, normal, mesh.matrixWorld, options)).id);
    }
  });

  it('Rapier: a ball falling onto any face rests on it, within 1 mm of the face, on the box of the brick the core names there', async () => {
    await RAPIER.init();
    const options = { seed: 3, colors: 4, maxLine: 2, mapping: 'world', scale: 4, shading: 'cobblestone', depth: 0.2 } as const;
    const wall = createWall({ seed: 3, colors: 4, maxLine: 2 });
    // A block 4 m a side standing on y = 0.
    const box = { min: { x: -2, y: 0, z: -2 }, max: { x: 2, y: 4, z: 2 } };
    const boxes = wallWorldColliders(wall, box, options);
    const r = 0.03;
    for (const face of Object.keys(NORMALS) as WallFace[]) {
      const n = NORMALS[face], k = n.findIndex((v) => v !== 0);
      const at = n[k]! > 0 ? [2, 4, 2][k]! : [-2, 0, -2][k]!;
      // Gravity towards the face from outside it.
      const world = new RAPIER.World({ x: -9.81 * n[0], y: -9.81 * n[1], z: -9.81 * n[2] });
      const body = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
      for (const c of boxes) world.createCollider(RAPIER.ColliderDesc.cuboid(...c.halfExtents).setTranslation(...c.center), body);
      for (const [a, b] of [[0.31, -0.77], [-1.13, 0.42], [1.52, 1.21]] as const) {
        // On the face at (a, b) halves of the way from its middle to its sides, 0.5 m out of it.
        const middle = [0, 2, 0], half = [2, 2, 2], start = [...middle] as [number, number, number];
        const others = [0, 1, 2].filter((x) => x !== k);
        start[others[0]!] = middle[others[0]!]! + (a / 2) * half[others[0]!]!;
        start[others[1]!] = middle[others[1]!]! + (b / 2) * half[others[1]!]!;
        start[k] = at + n[k]! * 0.5;
        const ball = world.createRigidBody(RAPIER.RigidBodyDesc.dynamic().setTranslation(...start).setLinearDamping(2).setAngularDamping(2));
        world.createCollider(RAPIER.ColliderDesc.ball(r), ball);
        for (let s = 0; s < 240; s++) world.step();
        const t = ball.translation(), rest: [number, number, number] = [t.x, t.y, t.z];
        world.removeRigidBody(ball);
        // On the face, its radius out of it.
        expect(Math.abs(rest[k]! - (at + n[k]! * r)), `${face} at ${a}, ${b}`).toBeLessThan(1e-3);
        // On the box of the brick the core names under it.
        const foot = [...rest] as [number, number, number];
        foot[k] = at - n[k]! * 1e-4;
        const under = holding(boxes.filter((c) => c.face === face), foot);
        const core = wall.brickAt(...wallWorldPoint({ x: foot[0], y: foot[1], z: foot[2] }, { x: n[0], y: n[1], z: n[2] }, options));
        expect(under.flatMap((c) => c.bricks.map((x) => x.id)), `${face} at ${a}, ${b}`).toContain(core.id);
      }
      world.free();
    }
  });

  it('Rapier: a ball thrown at a thin wall laid around a door passes through the door and bounces off the stones', async () => {
    await RAPIER.init();
    const laid = createWall({ seed: 5, openings: [{ x0: -0.5, y0: 0, x1: 0.5, y1: 2.5, kind: 'hole' }] });
    const options = { seed: 5, mapping: 'world', scale: 1, openings: laid, faces: ['+z'], depth: 0.2 } as const;
    const boxes = wallWorldColliders(laid, { min: { x: -3, y: 0, z: -0.2 }, max: { x: 3, y: 3, z: 0 } }, options);
    // No box in the hole.
    expect(holding(boxes, [0, 1, -0.1])).toEqual([]);
    const world = new RAPIER.World({ x: 0, y: 0, z: 0 });
    const body = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
    for (const c of boxes) world.createCollider(RAPIER.ColliderDesc.cuboid(...c.halfExtents).setTranslation(...c.center), body);
    const thrown = (x: number) => {
      const ball = world.createRigidBody(RAPIER.RigidBodyDesc.dynamic().setTranslation(x, 1.2, 1).setLinvel(0, 0, -3));
      world.createCollider(RAPIER.ColliderDesc.ball(0.1).setRestitution(0.5), ball);
      return ball;
    };
    const through = thrown(0), stopped = thrown(2);
    for (let s = 0; s < 120; s++) world.step();
    expect(through.translation().z).toBeLessThan(-0.5);
    expect(stopped.translation().z).toBeGreaterThan(0);
    world.free();
  });

  it('refuses what it cannot place, naming the argument', () => {
    const wall = createWall({ seed: 1 });
    const box = { min: { x: 0, y: 0, z: 0 }, max: { x: 1, y: 1, z: 1 } };
    expect(() => wallWorldColliders(wall, box, { mapping: 'cylinder' })).toThrow("wallWorldColliders gives boxes of flat faces, and mapping 'cylinder' curves the wall round its mesh: give the column or tower one cylinder collider");
    expect(() => wallWorldColliders(wall, box)).toThrow("wallWorldColliders needs mapping 'world', 'triplanar' or 'box' (the wall laid by position), got undefined: for 'uv', wallColliders gives the boxes in UV units");
    expect(() => wallWorldColliders(wall, box, { mapping: 'world', faces: ['+w' as never] })).toThrow('faces must be a list of distinct faces, each one of +x, -x, +y, -y, +z, -z, got');
    expect(() => wallWorldColliders(wall, box, { mapping: 'world', faces: [] })).toThrow(RangeError);
    expect(() => wallWorldColliders(wall, box, { mapping: 'world', faces: ['+x', '+x'] })).toThrow(RangeError);
    expect(() => wallWorldColliders(wall, { min: { x: 0, y: 0, z: 0 }, max: { x: 1, y: 0, z: 1 } }, { mapping: 'world' })).toThrow('box must have min < max on every axis, got min (0, 0, 0) and max (1, 0, 1)');
    expect(() => wallWorldColliders(wall, null as never, { mapping: 'world' })).toThrow(TypeError);
    expect(() => wallWorldColliders(wall, { min: { x: 0, y: 0 }, max: { x: 1, y: 1, z: 1 } } as never, { mapping: 'world' })).toThrow('box.min.z must be a finite number, got undefined');
  });
});
