// The scene of examples/r3f, in numbers: main.tsx writes it in JSX with react-three-fiber,
// pages/r3f-three.ts with stochastic-wall/three as imperative code, and the browser test
// (e2e/r3f.spec.ts) compares the two pictures (examples/picture.ts). Nothing of React here.
import { createWall, presets, type Brick } from 'stochastic-wall';
import type { WallMaterialOptions } from 'stochastic-wall/three';

export const BACKGROUND = 0x9bb4cc;
export const CAMERA = { fov: 50, near: 0.1, far: 100, position: [1.2, 1.5, 2.6] as const, target: [0, 1.1, -1] as const };
export const SUN = { color: 0xfff2e0, intensity: 2.4, position: [3, 6, 4] as const };
export const SKY = { sky: 0xdfe8f0, ground: 0x6b5a48, intensity: 0.8 };
/** The ground (a 12 m square) and the wall (a box 6 x 2.4 x 0.3 m standing at z = -1), each with its look. */
export const GROUND = { size: 12, look: { seed: 3, maxLine: 3, mapping: 'world', scale: 2.5, shading: 'cobblestone' } satisfies WallMaterialOptions };
export const WALL = { size: [6, 2.4, 0.3] as const, position: [0, 1.2, -1] as const, look: { seed: 7, maxLine: 3, mapping: 'world', scale: 4 } satisfies WallMaterialOptions };
/** The outline of the brick under the pointer. */
export const OUTLINE = { color: 0xffd23f };

/** The core's wall the wall's look draws (its bricks, for picking). */
export const wallBricks = (look: WallMaterialOptions = WALL.look) => createWall({ seed: look.seed, maxLine: look.maxLine });

/**
 * The edges of brick `b` (four segments, as line-segment pairs) on the wall's front face (z = WALL.position[2] + half its depth,
 * a millimetre out), as the world mapping lays a +z face: cell x = world x * scale /
 * aspect, cell y = world y * scale (origin 0; the look's shading a preset's name or none).
 */
export function outlineEdges(b: Brick, look: WallMaterialOptions = WALL.look): number[] {
  const scale = look.scale ?? 8, [sx, sy] = typeof scale === 'number' ? [scale, scale] : scale;
  const aspect = presets[typeof look.shading === 'string' ? look.shading : 'castle'].aspect;
  const z = WALL.position[2] + WALL.size[2] / 2 + 0.001;
  const x = (c: number) => (c * aspect) / sx, y = (c: number) => c / sy;
  const corners = [[x(b.x0), y(b.y0)], [x(b.x1), y(b.y0)], [x(b.x1), y(b.y1)], [x(b.x0), y(b.y1)]] as const;
  return corners.flatMap((c, k) => [...c, z, ...corners[(k + 1) % 4]!, z]);
}
