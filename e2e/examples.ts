// The no-engine examples (examples/webgl2, examples/webgpu) draw each pixel as its
// brick's random value in grey, darker in the mortar: their pixels against the core's
// bricks at every pixel centre, in Node.
import { createWall } from '../src/index.js';

/** The view the examples export as `example.VIEW`. */
export interface ExampleView { x: number; y: number; scale: number; seed: number; colors: number; maxLine: number }

/**
 * The red channel of each pixel of a W x H RGBA picture (rows from the bottom, or from
 * the top when `fromTop`) against the grey of the core's brick at its centre; pixels on
 * the mortar's edge itself are not checked.
 */
export function coreBricks(px: ArrayLike<number>, W: number, H: number, v: ExampleView, fromTop: boolean): { checked: number; bad: number; first: string } {
  const wall = createWall({ seed: v.seed, colors: v.colors, maxLine: v.maxLine });
  let checked = 0, bad = 0, first = '';
  for (let row = 0; row < H; row++) for (let x = 0; x < W; x++) {
    const y = fromTop ? H - 1 - row : row;
    const b = wall.brickAt(v.x + (x + 0.5 - W / 2) / v.scale, v.y + (y + 0.5 - H / 2) / v.scale);
    if (Math.abs(b.distance - 0.04) < 1e-6) continue;
    const grey = 0.35 + 0.5 * b.random;
    const want = Math.round((b.distance < 0.04 ? 0.4 * grey : grey) * 255);
    checked++;
    if (Math.abs(px[4 * (row * W + x)]! - want) > 1) {
      if (!bad) first = `pixel (${x}, ${row} from the ${fromTop ? 'top' : 'bottom'}): got ${px[4 * (row * W + x)]}, want ${want}`;
      bad++;
    }
  }
  return { checked, bad, first };
}
