// A wall laid as a floor in cannon-es: one static box per brick (wallColliders), and a
// ball dropped on it that comes to rest on the brick the core names under it. The same
// boxes suit Rapier: ColliderDesc.cuboid(...halfExtents).setTranslation(...center).
import * as CANNON from 'cannon-es';
import { createWall } from 'stochastic-wall';
import { wallColliders, wallPoint } from 'stochastic-wall/three';

/** Drops a ball of `radius` at (x, y) on a 4 x 2 m floor and steps the world `steps` times (60 Hz). */
export function dropBall(x: number, y: number, radius = 0.05, steps = 240) {
  const options = { seed: 7, maxLine: 3, scale: 4, gap: 0.004, depth: 0.1 }; // 4 cell heights per metre
  const wall = createWall({ seed: 7, maxLine: 3 });
  const colliders = wallColliders(wall, { x0: 0, y0: 0, x1: 4, y1: 2 }, options);
  // The wall's plane is x, y and its face at z = 0: a floor with z up.
  const world = new CANNON.World({ gravity: new CANNON.Vec3(0, 0, -9.82) });
  const floor = new CANNON.Body({ mass: 0 });
  for (const c of colliders) floor.addShape(new CANNON.Box(new CANNON.Vec3(...c.halfExtents)), new CANNON.Vec3(...c.center));
  world.addBody(floor);
  // Damped as rolling on stone is: a ball landing on a gap's edge rolls a little, then stops.
  const ball = new CANNON.Body({ mass: 1, shape: new CANNON.Sphere(radius), position: new CANNON.Vec3(x, y, 0.5), linearDamping: 0.5, angularDamping: 0.5 });
  world.addBody(ball);
  for (let k = 0; k < steps; k++) world.step(1 / 60);
  // The box the ball rests on, and the brick the core finds there (as a material with these options draws it).
  const p = ball.position;
  const under = colliders.find((c) => Math.abs(p.x - c.center[0]) <= c.halfExtents[0] && Math.abs(p.y - c.center[1]) <= c.halfExtents[1]);
  return { boxes: colliders.length, rest: [p.x, p.y, p.z], fall: Math.abs(ball.velocity.z), under: under?.bricks[0]?.id, core: wall.brickAt(...wallPoint(p, options)).id };
}
