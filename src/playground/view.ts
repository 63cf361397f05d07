/**
 * Where the view is: the playground's camera on its canvas, in the renderer's convention
 * (the camera's cell lies at the pixel corner floor(width / 2), floor(height / 2) from
 * the bottom-left, a cell is `aspect` heights wide), so that a point under the pointer
 * is the point the GPU drew there.
 */
import type { Rgb, Shading } from '../core/shading.js';
import { COORD_LIMIT } from '../core/wall.js';
import type { PlaygroundState } from './params.js';

/** The camera: the cell coordinates at the centre, CSS pixels per cell height, and the cell aspect. */
export interface Camera2 {
  x: number;
  y: number;
  scale: number;
  aspect: number;
}

/** The canvas: its drawing-buffer size and device pixels per CSS pixel. */
export interface Frame {
  width: number;
  height: number;
  ratio: number;
}

/** A rectangle of the wall, in cells: [x0, x1) x [y0, y1). */
export interface Rect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** The wall point at CSS pixel (cx, cy) from the canvas's top-left. */
export function toWall(c: Camera2, f: Frame, cx: number, cy: number): [number, number] {
  const s = c.scale * f.ratio;
  return [c.x + (cx * f.ratio - Math.floor(f.width / 2)) / (s * c.aspect), c.y + (f.height - cy * f.ratio - Math.floor(f.height / 2)) / s];
}

/** The CSS pixel from the canvas's top-left where wall point (x, y) is drawn. */
export function toScreen(c: Camera2, f: Frame, x: number, y: number): [number, number] {
  const s = c.scale * f.ratio;
  return [(Math.floor(f.width / 2) + (x - c.x) * s * c.aspect) / f.ratio, (f.height - Math.floor(f.height / 2) - (y - c.y) * s) / f.ratio];
}

/** The part of the wall the canvas shows. */
export function visibleRect(c: Camera2, f: Frame): Rect {
  const [x0, y1] = toWall(c, f, 0, 0);
  const [x1, y0] = toWall(c, f, f.width / f.ratio, f.height / f.ratio);
  return { x0, y0, x1, y1 };
}

/** A colour in [0, 1] as #rrggbb (a tone brighter than 1, jittered up, is clipped). */
export const hexOf = (c: readonly number[]) => `#${c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, '0')).join('')}`;

/** The thumbnails' size in pixels (thumbs.worker.ts), and their camera (below). */
export const THUMB_WIDTH = 64, THUMB_HEIGHT = 40;

/** The palette entry (0-based) a brick's random value picks, by weight, as wallTone (shaders/surface.glsl) does. */
export function paletteEntry(random: number, s: Shading): number {
  const total = s.palette.reduce((t, e) => t + e.weight, 0);
  const u = random * total;
  let start = 0, k = 0;
  s.palette.forEach((e, n) => {
    if (u >= start) k = n;
    start += e.weight;
  });
  return k;
}

/** A brick's tone from its random value, as wallTone (shaders/surface.glsl) picks it: by weight, brightness jittered. */
export function brickTone(random: number, s: Shading): Rgb {
  const color = s.palette[paletteEntry(random, s)]!.color;
  const jitter = 1 + s.jitter * 0.8 * (((random * 4096) % 1) - 0.5);
  return color.map((v) => v * jitter) as unknown as Rgb;
}

/** The camera of every preset thumbnail (thumbs.worker.ts): a few bricks near the origin, 14 pixels per cell. */
export const THUMB_CAMERA = Object.freeze({ x: 0.5, y: 0.25, scale: 14 });

/** `s` with its centre kept where the whole view of frame `f` lies inside the domain, |x|, |y| < 2^23. */
export function clampCentre(s: PlaygroundState, f: Frame): PlaygroundState {
  const hx = f.width / f.ratio / 2 / (s.scale * s.shading.aspect) + 1, hy = f.height / f.ratio / 2 / s.scale + 1;
  const lx = COORD_LIMIT - hx, ly = COORD_LIMIT - hy;
  return { ...s, x: Math.max(-lx, Math.min(lx, s.x)), y: Math.max(-ly, Math.min(ly, s.y)) };
}
