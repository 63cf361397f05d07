/**
 * The wall on a 2D canvas from the TypeScript core, where WebGL2 is missing: one query
 * per brick in view (`wall.brick(i, j)`, one brick per cell) in the bricks' tones, or
 * the tiles' orientations (Fig. 14).
 */
import { CELL_LIMIT, type Wall } from '../core/wall.js';
import { type Shading } from '../core/shading.js';
import { brickTone, toScreen, visibleRect, type Camera2, type Frame } from './view.js';

const css = (c: readonly number[]) => `rgb(${c.map((v) => Math.round(Math.min(1, v) * 255)).join(' ')})`;

/** Renders `wall` as `camera` sees it on `ctx`, in 'bricks' or 'orientation' mode. */
export function drawWall(ctx: CanvasRenderingContext2D, wall: Wall, shading: Shading, camera: Camera2, mode: 'bricks' | 'orientation'): void {
  const { width, height } = ctx.canvas;
  const f: Frame = { width, height, ratio: 1 };
  ctx.fillStyle = css(shading.mortarColor);
  ctx.fillRect(0, 0, width, height);
  const r = visibleRect(camera, f);
  const clamp = (c: number) => Math.max(-CELL_LIMIT, Math.min(CELL_LIMIT - 1, c));
  const i0 = clamp(Math.floor(r.x0) - 2), i1 = clamp(Math.ceil(r.x1) + 1), j0 = clamp(Math.floor(r.y0) - 2), j1 = clamp(Math.ceil(r.y1) + 1);
  const box = (x0: number, y0: number, x1: number, y1: number, inset: number) => {
    const [a, b] = toScreen(camera, f, x0, y1), [c, d] = toScreen(camera, f, x1, y0);
    ctx.fillRect(a + inset, b + inset, c - a - 2 * inset, d - b - 2 * inset);
  };
  for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) {
    if (mode === 'orientation') {
      ctx.fillStyle = wall.tile(i, j).orientation === 'vertical' ? '#d33' : '#ec3';
      box(i, j, i + 1, j + 1, 0);
    } else {
      const b = wall.brick(i, j);
      ctx.fillStyle = css(brickTone(b.random, shading));
      box(b.x0, b.y0, b.x1, b.y1, Math.max(0.5, (shading.mortarWidth / 2) * camera.scale));
    }
  }
}
