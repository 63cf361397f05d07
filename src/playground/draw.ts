/**
 * Draws a wall on a 2D canvas from the TypeScript core: one query per brick in view
 * (`wall.brick(i, j)`, one brick per cell), so it stays live while panning.
 */
import { CELL_LIMIT, type Wall } from '../index.js';

/** What part of the plane the canvas shows. */
export interface View {
  /** Cell coordinates at the canvas centre. */
  cx: number;
  cy: number;
  /** Pixels per cell. */
  scale: number;
}

/** Canvas pixel (px, py) to wall coordinates; y grows up on the wall, down on the canvas. */
export function toWall(view: View, width: number, height: number, px: number, py: number): [number, number] {
  return [view.cx + (px - width / 2) / view.scale, view.cy - (py - height / 2) / view.scale];
}

function brickColour(r: number): string {
  // Warm stone tones, varied by the brick's random value (paper §3.2, colour per brick id).
  const hue = 20 + 25 * r;
  const light = 38 + 30 * ((r * 7.31) % 1);
  return `hsl(${hue.toFixed(1)} 28% ${light.toFixed(1)}%)`;
}

/** Renders `wall` in `view` on `ctx`, in 'bricks' or 'orientation' mode. */
export function drawWall(ctx: CanvasRenderingContext2D, wall: Wall, view: View, mode: 'bricks' | 'orientation'): void {
  const { width, height } = ctx.canvas;
  ctx.fillStyle = '#3a3430';
  ctx.fillRect(0, 0, width, height);
  const [x0, y1] = toWall(view, width, height, 0, 0);
  const [x1, y0] = toWall(view, width, height, width, height);
  const px = (x: number) => (x - view.cx) * view.scale + width / 2;
  const py = (y: number) => (view.cy - y) * view.scale + height / 2;
  // Cells in view, kept inside the domain of tile and brick.
  const clamp = (c: number) => Math.max(-CELL_LIMIT, Math.min(CELL_LIMIT - 1, c));
  const i0 = clamp(Math.floor(x0) - 2), i1 = clamp(Math.ceil(x1) + 1), j0 = clamp(Math.floor(y0) - 2), j1 = clamp(Math.ceil(y1) + 1);
  if (mode === 'orientation') {
    for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) {
      ctx.fillStyle = wall.tile(i, j).orientation === 'vertical' ? '#d33' : '#ec3';
      ctx.fillRect(px(i), py(j + 1), view.scale + 0.5, view.scale + 0.5);
    }
    return;
  }
  const mortar = Math.max(1, view.scale * 0.04);
  for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) {
    const b = wall.brick(i, j);
    ctx.fillStyle = brickColour(b.random);
    ctx.fillRect(px(b.x0) + mortar / 2, py(b.y1) + mortar / 2, (b.x1 - b.x0) * view.scale - mortar, (b.y1 - b.y0) * view.scale - mortar);
  }
}
