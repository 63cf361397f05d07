// Picking on Babylon.js: the wall point (cells) under a pick, for the core's brickAt.
import type { PickingInfo } from '@babylonjs/core/Collisions/pickingInfo.js';
import { formatValue } from '../core/check.js';
import { wallPoint, wallWorldPoint, worldMatrix } from '../materials/point.js';
import { toBoxFrame } from '../materials/box.js';
import type { WallPluginOptions } from './plugin.js';

/**
 * The wall point (cells) that a mesh drawn with the plugin's `options` shows under `pick`
 * (scene.pick's PickingInfo): its UV for 'uv'; its world point and normal for 'world' and
 * 'triplanar' (the dominant projection), in the picked mesh's frame for 'box', x mirrored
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
  let p: { x: number; y: number; z: number } = pick.pickedPoint, d: { x: number; y: number; z: number } = n;
  if (o.mapping === 'box') {
    // The frame the plugin's vertex code takes: the picked mesh's (or thin instance's) world matrix.
    const mesh = pick.pickedMesh as typeof pick.pickedMesh & { thinInstanceGetWorldMatrices?(): { m: ArrayLike<number> }[] };
    const thin = pick.thinInstanceIndex >= 0 ? mesh.thinInstanceGetWorldMatrices?.()[pick.thinInstanceIndex] : undefined;
    const frame = worldMatrix('wallPickPoint', thin ?? pick.pickedMesh.getWorldMatrix());
    const [px, py, pz] = toBoxFrame(frame, p.x, p.y, p.z, true), [nx, ny, nz] = toBoxFrame(frame, d.x, d.y, d.z, false);
    p = { x: px, y: py, z: pz };
    d = { x: nx, y: ny, z: nz };
  }
  // In its frame, 'box' projects as 'world' does.
  return wallWorldPoint({ x: m * p.x, y: p.y, z: p.z }, { x: m * d.x, y: d.y, z: d.z }, o.mapping === 'box' ? { ...o, mapping: 'world' } : o);
}
