// The same floor in Rapier: one fixed cuboid collider per brick, and a ball dropped on it
// that comes to rest on the brick the core names under it (examples/physics/floor.ts).
import RAPIER from '@dimforge/rapier3d-compat';
import { floorColliders, restingOn } from './floor.js';

/** Drops a ball of `radius` at (x, y) on the 4 x 2 m floor and steps the world `steps` times (60 Hz, Rapier's default step). */
export async function dropBallRapier(x: number, y: number, radius = 0.05, steps = 240) {
  await RAPIER.init();
  const floor = floorColliders();
  const world = new RAPIER.World({ x: 0, y: 0, z: -9.82 });
  const body = world.createRigidBody(RAPIER.RigidBodyDesc.fixed());
  for (const c of floor.colliders) world.createCollider(RAPIER.ColliderDesc.cuboid(...c.halfExtents).setTranslation(...c.center), body);
  const ball = world.createRigidBody(RAPIER.RigidBodyDesc.dynamic().setTranslation(x, y, 0.5).setLinearDamping(0.5).setAngularDamping(0.5));
  world.createCollider(RAPIER.ColliderDesc.ball(radius), ball);
  for (let k = 0; k < steps; k++) world.step();
  const r = restingOn(floor, ball.translation(), Math.abs(ball.linvel().z));
  world.free();
  return r;
}
