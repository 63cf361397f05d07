// The playground: a live, unbounded view of the wall with pan, zoom and parameters,
// drawn on the GPU by the WebGL2 renderer; where WebGL2 is missing, by the core on a
// 2D canvas (bricks and orientation views only). Hover shows the core's brick there.
import { createWall, COORD_LIMIT, type Wall } from '../index.js';
import { createWallRenderer, MAX_CANVAS, type WallRenderer, type WallView } from '../render/renderer.js';
import { parseField } from '../core/parse.js';
import { drawWall, toWall, type View } from './draw.js';

const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
const form = document.querySelector<HTMLFormElement>('#controls')!;
const error = document.querySelector<HTMLParagraphElement>('#error')!;
const info = document.querySelector<HTMLParagraphElement>('#info')!;
const backend = document.querySelector<HTMLParagraphElement>('#backend')!;
const view: View = { cx: 0, cy: 0, scale: 36 };
let wall: Wall = createWall();
let mode: WallView = 'shaded';
let queued = false;
/** Farthest the view's centre may go: a cell inside the core's domain. */
const LIMIT = COORD_LIMIT - 1;

let gpu: WallRenderer | null = null;
let ctx: CanvasRenderingContext2D | null = null;
try {
  gpu = createWallRenderer(canvas);
  backend.textContent = 'WebGL2 shader';
} catch (e) {
  ctx = canvas.getContext('2d');
  backend.textContent = `canvas 2D (${(e as Error).message})`;
}

function redraw(): void {
  if (queued) return;
  queued = true;
  requestAnimationFrame(() => {
    queued = false;
    const size = (css: number) => Math.min(MAX_CANVAS, Math.max(1, Math.round(css * devicePixelRatio)));
    const width = size(canvas.clientWidth), height = size(canvas.clientHeight);
    const scale = view.scale * devicePixelRatio;
    if (gpu) {
      gpu.resize(width, height);
      gpu.render({ x: view.cx, y: view.cy, scale });
    } else if (ctx) {
      canvas.width = width;
      canvas.height = height;
      drawWall(ctx, wall, { ...view, scale }, mode === 'orientation' ? 'orientation' : 'bricks');
    }
  });
}

function readNumber(name: string): number {
  return parseField(name, (form.elements.namedItem(name) as HTMLInputElement).value, name === 'maxLine');
}

function rebuild(): void {
  const next = (form.elements.namedItem('view') as HTMLSelectElement).value as WallView;
  try {
    const options = { seed: readNumber('seed'), colors: readNumber('colors'), maxLine: readNumber('maxLine') };
    const built = createWall(options);
    gpu?.set({ ...options, view: next, samples: readNumber('samples') });
    wall = built;
    mode = next;
    error.hidden = true;
  } catch (e) {
    // Bad input is shown, never drawn as garbage: the canvas keeps the last good wall.
    error.textContent = (e as Error).message;
    error.hidden = false;
  }
  redraw();
}

form.addEventListener('input', rebuild);
form.addEventListener('submit', (e) => e.preventDefault());

let drag: { x: number; y: number } | null = null;
canvas.addEventListener('pointerdown', (e) => {
  drag = { x: e.clientX, y: e.clientY };
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener('pointerup', () => (drag = null));
canvas.addEventListener('pointermove', (e) => {
  if (drag) {
    view.cx -= (e.clientX - drag.x) / view.scale;
    view.cy += (e.clientY - drag.y) / view.scale;
    // The centre stays inside the core's domain, |x|, |y| < 2^23.
    view.cx = Math.max(-LIMIT, Math.min(LIMIT, view.cx));
    view.cy = Math.max(-LIMIT, Math.min(LIMIT, view.cy));
    drag = { x: e.clientX, y: e.clientY };
    redraw();
  }
  // A captured pointer can move far past the canvas, and past the domain's edge.
  const [x, y] = toWall(view, canvas.clientWidth, canvas.clientHeight, e.offsetX, e.offsetY);
  if (Math.abs(x) < COORD_LIMIT && Math.abs(y) < COORD_LIMIT) {
    const b = wall.brickAt(x, y);
    info.textContent = `brick (${b.i}, ${b.j})\n${(b.x1 - b.x0).toFixed(2)} x ${(b.y1 - b.y0).toFixed(2)} cells\nrandom ${b.random.toFixed(4)}`;
  } else {
    info.textContent = `(${x.toFixed(0)}, ${y.toFixed(0)}) is outside the wall's domain, |x|, |y| < 2^23`;
  }
});
canvas.addEventListener('wheel', (e) => {
  e.preventDefault();
  view.scale = Math.max(4, Math.min(400, view.scale * Math.exp(-e.deltaY * 0.001)));
  redraw();
}, { passive: false });
addEventListener('resize', redraw);
rebuild();
