// A wall laid as a floor in cannon-es: one static box per brick, and a ball dropped on it
// that comes to rest on the brick the core names under it (examples/physics/floor.ts).
import * as CANNON from 'cannon-es';
import { floorColliders, restingOn } from './floor.js';

/** Drops a ball of `radius` at (x, y) on the 4 x 2 m floor and steps the world `steps` times (60 Hz). */
export function dropBall(x: number, y: number, radius = 0.05, steps = 240) {
  const floor = floorColliders();
  const world = new CANNON.World({ gravity: new CANNON.Vec3(0, 0, -9.82) });
  const body = new CANNON.Body({ mass: 0 });
  for (const c of floor.colliders) body.addShape(new CANNON.Box(new CANNON.Vec3(...c.halfExtents)), new CANNON.Vec3(...c.center));
  world.addBody(body);
  // Damped as rolling on stone is: a ball landing on a gap's edge rolls a little, then stops.
  const ball = new CANNON.Body({ mass: 1, shape: new CANNON.Sphere(radius), position: new CANNON.Vec3(x, y, 0.5), linearDamping: 0.5, angularDamping: 0.5 });
  world.addBody(ball);
  for (let k = 0; k < steps; k++) world.step(1 / 60);
  return restingOn(floor, ball.position, Math.abs(ball.velocity.z));
}
