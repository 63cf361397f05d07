// The floor both physics examples drop a ball on: a 4 x 2 m wall laid flat (its face at
// z = 0, z up), one static box per brick (wallColliders), and the brick a resting ball
// lies on, found twice: among the boxes and by the core, as a material with these
// options draws it.
import { createWall } from 'stochastic-wall';
import { wallColliders, wallPoint } from 'stochastic-wall/three';

/** The floor's options: 4 cell heights per metre, boxes 0.1 m deep, 4 mm apart. */
export const FLOOR = { seed: 7, maxLine: 3, scale: 4, gap: 0.004, depth: 0.1 } as const;

/** The floor's wall and its colliders. */
export function floorColliders() {
  const wall = createWall({ seed: FLOOR.seed, maxLine: FLOOR.maxLine });
  return { wall, colliders: wallColliders(wall, { x0: 0, y0: 0, x1: 4, y1: 2 }, FLOOR) };
}

/** Where a ball came to rest: the box under it and the brick the core names there. */
export function restingOn({ wall, colliders }: ReturnType<typeof floorColliders>, p: { x: number; y: number; z: number }, fall: number) {
  const under = colliders.find((c) => Math.abs(p.x - c.center[0]) <= c.halfExtents[0] && Math.abs(p.y - c.center[1]) <= c.halfExtents[1]);
  return { boxes: colliders.length, rest: [p.x, p.y, p.z], fall, under: under?.bricks[0]?.id, core: wall.brickAt(...wallPoint(p, FLOOR)).id };
}
