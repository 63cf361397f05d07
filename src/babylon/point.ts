// Picking on Babylon.js: the wall point (cells) under a pick, for the core's brickAt.
import type { PickingInfo } from '@babylonjs/core/Collisions/pickingInfo.js';
import { formatValue } from '../core/check.js';
import { wallMeshPoint, wallPoint, wallWorldPoint, worldMatrix } from '../materials/point.js';
import type { WallPluginOptions } from './plugin.js';

/**
 * The wall point (cells) that a mesh drawn with the plugin's `options` shows under `pick`
 * (scene.pick's PickingInfo): its UV for 'uv'; its world point and normal for 'world' and
 * 'triplanar' (the dominant projection), in the picked mesh's frame for 'box' and 'cylinder', x mirrored
 * in a left-handed scene as the plugin mirrors it. Null when nothing was hit. `wall.brickAt(...point)` names the brick.
 */
export function wallPickPoint(pick: PickingInfo, options?: WallPluginOptions): [number, number] | null {
  if (!pick || typeof pick !== 'object' || !('hit' in pick)) throw new TypeError(`wallPickPoint takes a Babylon PickingInfo (scene.pick's), got ${formatValue(pick)}`);
  if (!pick.hit || !pick.pickedMesh || !pick.pickedPoint) return null;
  const { view: _view, ...o } = options ?? {};
  if ((o.mapping ?? 'uv') === 'uv') {
    const uv = pick.getTextureCoordinates();
    return uv ? wallPoint(uv, o) : null;
  }
  const n = pick.getNormal(true, true);
  if (!n) return null;
  const m = pick.pickedMesh.getScene().useRightHandedSystem ? 1 : -1;
  const p = pick.pickedPoint, mirrored = { x: m * p.x, y: p.y, z: p.z }, normal = { x: m * n.x, y: n.y, z: n.z };
  if (o.mapping === 'box' || o.mapping === 'cylinder') {
    // The frame the plugin's vertex code takes: the picked mesh's (or thin instance's) world
    // matrix, mirrored as the point is (D M D, D flipping x: then the frame's x is mirrored too).
    const mesh = pick.pickedMesh as typeof pick.pickedMesh & { thinInstanceGetWorldMatrices?(): { m: ArrayLike<number> }[] };
    const thin = pick.thinInstanceIndex >= 0 ? mesh.thinInstanceGetWorldMatrices?.()[pick.thinInstanceIndex] : undefined;
    const frame = Array.from(worldMatrix('wallPickPoint', thin ?? pick.pickedMesh.getWorldMatrix()), (v, k) => ((k % 4 === 0) !== (k < 4) ? m * v : v));
    return wallMeshPoint(mirrored, normal, frame, o);
  }
  return wallWorldPoint(mirrored, normal, o);
}
