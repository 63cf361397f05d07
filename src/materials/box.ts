// The frame of mapping 'box' (docs/THREE.md, "Mappings"): a mesh's own axes, in world
// units. For a world matrix M = [A | t] with A = R S (a rotation times the scale along the
// mesh's axes, the column lengths of A), a world point p lies in it at R^T (p - t) =
// S^-1 A^T (p - t), and a world normal n points along S^-1 A^T n: the mesh's rotation and
// position taken off, its scale kept, so that bricks keep their world size on a scaled
// mesh. The shaders compute the same (materials/fragment.ts, three/chunks.ts,
// tsl/material.ts, babylon/plugin.ts), from the same world position and normal.

/** A 4 x 4 world matrix, column-major (three.js's Matrix4.elements, Babylon's Matrix.m). */
export type WorldMatrix = ArrayLike<number>;

/** S^-1 A^T (v - t) of `m` (t taken off only when `point`), the box frame of a world point or normal. */
export function toBoxFrame(m: WorldMatrix, x: number, y: number, z: number, point: boolean): [number, number, number] {
  const k = point ? 1 : 0;
  const dx = x - k * m[12]!, dy = y - k * m[13]!, dz = z - k * m[14]!;
  const out: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    const ax = m[4 * c]!, ay = m[4 * c + 1]!, az = m[4 * c + 2]!;
    out[c] = (ax * dx + ay * dy + az * dz) / Math.hypot(ax, ay, az);
  }
  return out;
}

