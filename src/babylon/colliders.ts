// The wall's colliders as a Havok shape (Babylon's physics v2): one box per brick, as
// wallColliders and wallWorldColliders give them (docs/BABYLON.md).
import { PhysicsShapeBox, PhysicsShapeContainer } from '@babylonjs/core/Physics/v2/physicsShape.js';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector.pure.js';
import type { Scene } from '@babylonjs/core/scene.js';
import { formatValue, isArray } from '../core/check.js';
import type { WallCollider } from '../materials/colliders.js';

/**
 * A PhysicsShapeContainer of one PhysicsShapeBox per collider of `colliders`
 * (wallWorldColliders' boxes, or wallColliders' placed by the caller), for a static
 * PhysicsBody at the world's origin: `body.shape = wallPhysicsShape(colliders, scene)`.
 * The boxes are read in the right-handed world the wall's world mappings read; in a
 * left-handed scene (Babylon's default) x is mirrored, as the plugin mirrors it, so that
 * each box lies under the brick it is drawn on. The scene needs a physics plugin
 * (Havok) enabled. TypeError for what is not an array of colliders.
 */
export function wallPhysicsShape(colliders: readonly WallCollider[], scene: Scene): PhysicsShapeContainer {
  if (!isArray(colliders)) throw new TypeError(`wallPhysicsShape takes the colliders of wallColliders or wallWorldColliders, got ${formatValue(colliders)}`);
  // Every box checked before any is made: no half-built shape left in the physics engine.
  for (const [k, c] of colliders.entries()) {
    const ok = c && isArray(c.center) && isArray(c.halfExtents) && c.center.length === 3 && c.halfExtents.length === 3 && [...c.center, ...c.halfExtents].every(Number.isFinite) && c.halfExtents.every((h) => h > 0);
    if (!ok) throw new TypeError(`colliders[${k}] must have a centre and positive half extents, three finite numbers each, got ${formatValue(c)}`);
  }
  const mirror = scene.useRightHandedSystem ? 1 : -1;
  const shape = new PhysicsShapeContainer(scene);
  for (const c of colliders) {
    const [x, y, z] = c.center, [hx, hy, hz] = c.halfExtents;
    shape.addChild(new PhysicsShapeBox(new Vector3(mirror * x, y, z), Quaternion.Identity(), new Vector3(2 * hx, 2 * hy, 2 * hz), scene));
  }
  return shape;
}
