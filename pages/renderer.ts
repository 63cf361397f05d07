// Renderer harness: every view against the core, pixel for pixel; bad input; dispose;
// context loss before its event; a drawing buffer smaller than the canvas.
import { createShading, createTileableWall, createWall, door, windowOpening, type OpeningOptions, type Shading, type Wall } from '../src/index.js';
import { createWallRenderer, VIEWS, type Camera, type WallRenderer, type WallView } from '../src/render/renderer.js';
import { NOT_OBJECTS, is, isBelow, isInt, or, probe, revoked, trapProxy } from '../tests/attacks.js';

/**
 * A shading whose every pixel follows from the core's brick: no noise, no corners, no
 * material, flat tones from a two-colour palette; a gap 0.1 wide, a bevel 0.1 wide.
 */
const PLAIN: Shading = createShading({
  palette: [{ color: [0.8, 0.2, 0.4], weight: 1 }, { color: [0.2, 0.6, 1], weight: 3 }],
  jitter: 0, gradient: 0, mortarWidth: 0.1, mortarNoise: 0, mortarColor: [0.1, 0.3, 0.2], mortarGlow: 0, cornerRadius: 0, bevel: 0.1,
  chips: 0, highlight: 0, scratches: 0, stamps: 0, grain: 0, tilt: 0, relief: 2, roughness: 0.4, glass: 0,
});

/** shaders/surface.glsl's wallShoulder: up to 0.9 as it is, the largest channel rolled off above, the hue kept. */
function shoulder(c: readonly number[]): number[] {
  const m = Math.max(...c, 1e-6);
  const t = m > 0.9 ? 0.9 + (0.1 * (m - 0.9)) / (m - 0.9 + 0.1) : m;
  return c.map((v) => (v * t) / m);
}

/** The canvas's pixels, bottom row first (gl_FragCoord order), RGBA8. */
function pixelsOf(c: HTMLCanvasElement | OffscreenCanvas): Uint8Array {
  const g = c.getContext('webgl2') as WebGL2RenderingContext;
  const out = new Uint8Array(g.drawingBufferWidth * g.drawingBufferHeight * 4);
  g.readPixels(0, 0, g.drawingBufferWidth, g.drawingBufferHeight, g.RGBA, g.UNSIGNED_BYTE, out);
  return out;
}

function sum(p: Uint8Array): number {
  let s = 0;
  for (let k = 0; k < p.length; k++) s = (s * 31 + p[k]!) % 1000000007;
  return s;
}

type Period = { width: number; height: number } | null;

function draw(view: WallView, camera: Camera, width: number, height: number, tileable: Period = null, shading: Shading = PLAIN, openings: Wall | null = null): { px: Uint8Array; canvas: HTMLCanvasElement } {
  const canvas = document.createElement('canvas');
  const r = createWallRenderer(canvas, { seed: 5, colors: 5, maxLine: 3, view, shading, tileable, openings });
  r.resize(width, height);
  r.render(camera);
  const px = pixelsOf(canvas);
  r.dispose();
  return { px, canvas };
}

const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);

/**
 * Each view against what its name says, computed from the core at every pixel centre:
 * the number of pixels that differ by more than `tol` in a channel, and the first.
 */
function views(x = 10.25, y = -4.5, tileable: Period = null, openings: readonly OpeningOptions[] | null = null): Record<string, { checked: number; bad: number; first: string }> {
  const options = { seed: 5, colors: 5, maxLine: 3, ...(openings ? { openings } : {}) };
  const wall = tileable ? createTileableWall({ ...tileable, ...options }) : createWall(options);
  const laid = openings ? wall : null;
  const W = 128, H = 96;
  const camera = { x, y, scale: 16 };
  const close = { x, y, scale: 128 };
  /** The wall point at the centre of pixel (px, py), for a camera on a W x H canvas. */
  const at = (c: Camera, px: number, py: number) => [c.x + (px + 0.5 - W / 2) / c.scale, c.y + (py + 0.5 - H / 2) / c.scale] as const;
  const out: Record<string, { checked: number; bad: number; first: string }> = {};
  const bricks = draw('bricks', camera, W, H, tileable, PLAIN, laid).px;
  const surface = ['shaded', 'albedo', 'height', 'normal', 'roughness'];
  for (const view of VIEWS) {
    const c = surface.includes(view) ? close : camera;
    const px = draw(view, c, W, H, tileable, PLAIN, laid).px;
    const colourOf = new Map<string, number>();
    let checked = 0, bad = 0, first = '';
    for (let py = 0; py < H; py++) for (let qx = 0; qx < W; qx++) {
      const [x, y] = at(c, qx, py);
      const k = 4 * (py * W + qx);
      const got = [px[k]!, px[k + 1]!, px[k + 2]!];
      const b = wall.brickAt(x, y);
      let want: number[] | null = null, tol = 1;
      if (b.kind === 'hole') {
        // A hole shows the page behind: transparent, (0, 0, 0, 0) premultiplied.
        checked++;
        if (got.some((c) => c !== 0) || px[k + 3] !== 0) {
          if (!bad) first = `pixel (${qx}, ${py}) at (${x}, ${y}) in a hole: got ${got},${px[k + 3]}`;
          bad++;
        }
        continue;
      }
      if (px[k + 3] !== 255) {
        if (!bad) first = `pixel (${qx}, ${py}) at (${x}, ${y}) not in a hole: alpha ${px[k + 3]}`;
        bad++;
      }
      if (view === 'orientation') {
        want = wall.tile(Math.floor(x), Math.floor(y)).orientation === 'vertical' ? [217, 51, 51] : [237, 204, 51];
      } else if (view === 'uv') {
        want = [byte(b.u), byte(b.v), 0];
      } else if (view === 'distance') {
        want = [0, 1, 2].map(() => byte(2 * b.distance));
      } else if (view === 'structure') {
        // The colour of the edge whose triangle holds the point (ties on the diagonals skipped).
        const t = wall.tile(Math.floor(x), Math.floor(y));
        const dx = x - Math.floor(x) - 0.5, dy = y - Math.floor(y) - 0.5;
        if (Math.abs(Math.abs(dx) - Math.abs(dy)) > 1e-6) {
          const e = Math.abs(dx) > Math.abs(dy) ? (dx < 0 ? t.left : t.right) : dy < 0 ? t.bottom : t.top;
          const v = (e + 0.5) / wall.colors;
          want = [byte(v), byte(1 - v), byte(0.5 + 0.5 * Math.sin(6.2831 * v))];
          tol = 2;
        }
      } else if (view === 'bricks') {
        // One colour per brick, the same wherever the brick is hit.
        const rgb = (got[0]! << 16) | (got[1]! << 8) | got[2]!;
        const seen = colourOf.get(`${b.id}/${b.piece}`);
        if (seen === undefined) colourOf.set(`${b.id}/${b.piece}`, rgb);
        want = seen === undefined ? got : [seen >> 16, (seen >> 8) & 255, seen & 255];
        tol = 0;
      } else {
        // The surface: mortar within half the gap of a side, the stone's top beyond the
        // bevel, its tone the palette entry the brick's random value picks by weight
        // (1 : 3). Pixels within a pixel of either line are left out.
        // A fill (openings) is mortar all over; its shading is left out (the occlusion
        // below is that of a gap between two stones).
        const gap = PLAIN.mortarWidth / 2, pixel = 1 / c.scale, fill = b.kind === 'fill';
        const mortar = fill || b.distance < gap - pixel, top = !fill && b.distance > gap + PLAIN.bevel + pixel;
        const tone = PLAIN.palette[Math.fround(b.random * 4) >= 1 ? 1 : 0]!.color;
        if (view === 'albedo') want = mortar ? PLAIN.mortarColor.map(byte) : top ? tone.map(byte) : null;
        else if (view === 'height') want = mortar ? [0, 0, 0] : top ? [0, 1, 2].map(() => byte(0.85)) : null;
        else if (view === 'roughness') want = mortar ? [0, 1, 2].map(() => byte(0.95)) : top ? [0, 1, 2].map(() => byte(PLAIN.roughness)) : null;
        else if (view === 'normal') want = mortar || top ? [128, 128, 255] : null;
        else if (view === 'shaded' && !fill) {
          // A flat face lit shows its albedo (through the shoulder); the gap's walls shade
          // the mortar, 1 - 0.45 (d / half gap)^2 at distance d from the brick's side.
          // The specular term of a flat face is below 1/1000 for these roughnesses.
          const occlusion = 1 - 0.45 * (b.distance / gap) ** 2;
          want = mortar ? shoulder(PLAIN.mortarColor.map((a) => a * occlusion)).map(byte) : top ? shoulder(tone).map(byte) : null;
          tol = 3;
        }
      }
      if (!want) continue;
      checked++;
      if (want.some((w, n) => Math.abs(w - got[n]!) > tol)) {
        if (!bad) first = `pixel (${qx}, ${py}) at (${x}, ${y}): got ${got} want ${want}`;
        bad++;
      }
    }
    if (view === 'bricks') {
      // Different bricks mostly get different colours.
      if (new Set(colourOf.values()).size < 0.8 * colourOf.size) bad++, (first ||= `${new Set(colourOf.values()).size} colours for ${colourOf.size} bricks`);
      // And the bricks view is not the shaded one: there is no mortar in it.
      if (bricks.length !== px.length) bad++;
    }
    out[view] = { checked, bad, first };
  }
  return out;
}

/**
 * A picture two periods wide of a tileable wall, in four views, the surface with the
 * castle look: the largest channel difference between its two halves, and the share of
 * pixels that differ by more than 2 (float32 rounds a side a period away differently,
 * which moves an edge pixel now and then; the structure itself repeats exactly).
 */
function seams(): Record<string, { worst: number; share: number }> {
  const period = { width: 16, height: 12 }, scale = 8;
  const W = 2 * period.width * scale, H = period.height * scale;
  const out: Record<string, { worst: number; share: number }> = {};
  for (const view of ['bricks', 'orientation', 'shaded', 'normal'] as const) {
    const px = draw(view, { x: 8003.25, y: -40.5, scale }, W, H, period, view === 'shaded' || view === 'normal' ? createShading() : PLAIN).px;
    let worst = 0, differ = 0;
    for (let y = 0; y < H; y++) for (let x = 0; x < W / 2; x++) {
      let d = 0;
      for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(px[4 * (y * W + x) + c]! - px[4 * (y * W + x + W / 2) + c]!));
      worst = Math.max(worst, d);
      differ += +(d > 2);
    }
    out[view] = { worst, share: differ / ((W / 2) * H) };
  }
  return out;
}

/** What each bad call throws: `name: message`, or 'no error'. */
function attempt(f: () => unknown): string {
  try {
    f();
    return 'no error';
  } catch (e) {
    return `${(e as Error).name}: ${(e as Error).message}`;
  }
}

/** Bad input to set, render and resize, on one renderer. */
function badInput(): string[] {
  const c = document.createElement('canvas');
  const r = createWallRenderer(c, { seed: 1 });
  const calls: (() => unknown)[] = [
    () => r.set({ colours: 5 } as never),
    () => r.set({ seed: null } as never),
    () => r.set({ samples: '4' } as never),
    () => r.set({ antialias: 'no' } as never),
    () => r.set({ resolution: 0.05 }),
    () => r.set({ resolution: NaN }),
    () => r.set(Object.create(null, { view: { value: Object.create(null), enumerable: true } })),
    () => r.render({ x: NaN, y: 0, scale: 8 }),
    () => r.render({ x: 0, y: 2 ** 23, scale: 8 }),
    () => r.render({ x: 0, y: 0, scale: 0 }),
    () => r.render({ x: 0, y: 0, scale: Infinity }),
    () => r.render({ x: 0, y: 0, scale: 1e-3 }),
    () => r.render({ x: '0', y: 0, scale: 8 } as never),
    () => r.render({ x: 0, y: 0, scale: 8, zoom: 2 } as never),
    () => r.render(null as never),
    () => r.resize(0, 10),
    () => r.resize(10.5, 10),
    () => r.resize(10, 16385),
    () => r.resize(10, '20' as never),
    () => createWallRenderer(document.createElement('canvas'), { colours: 5 } as never),
    () => r.set({ shading: 'marble' } as never),
    () => r.set({ shading: null } as never),
    () => r.set({ shading: { relief: 9 } }),
    () => r.set({ shading: { palette: [] } }),
    () => r.set({ tileable: { width: 15, height: 16 } }),
    () => r.set({ tileable: { width: 16 } as never }),
    () => r.set({ tileable: 5 as never }),
    () => r.set({ maxLine: 30, tileable: { width: 16, height: 16 } }),
    () => r.renderTile({ x: 0, y: 0, scale: 4 }, { width: 0, height: 8, x: 0, y: 0 }),
    () => r.renderTile({ x: 0, y: 0, scale: 4 }, { width: 8, height: 8, x: -1, y: 0 }),
    () => r.renderTile({ x: 0, y: 0, scale: 4 }, { width: 8, height: 8, x: 0 } as never),
    () => r.renderTile({ x: 0, y: 0, scale: 4 }, { width: 8, height: 8, x: 0, y: 0, z: 1 } as never),
    () => r.renderTile({ x: 0, y: 0, scale: 4 }, null as never),
    () => r.renderTile({ x: 0, y: 0, scale: 0 }, { width: 8, height: 8, x: 0, y: 0 }),
    () => {
      r.set({ shading: { aspect: 0.25 } });
      r.render({ x: 0, y: 0, scale: 1 / 256 });
    },
    () => createWallRenderer(null as never),
    () => createWallRenderer({ getContext: () => null } as never),
    // A built period: it must be the wall in force.
    () => r.set({ tileable: createTileableWall({ width: 8, height: 8, seed: 2 }) }),
    () => r.set({ tileable: { ...createTileableWall({ width: 8, height: 8, seed: 1 }), blocks: new Int8Array(3) } }),
    // Openings: each field of each one named, as createWall names them; not with a tileable wall.
    () => r.set({ tileable: null, openings: [{ x0: 1, y0: 0, x1: 0, y1: 1 }] as never }),
    () => r.set({ tileable: null, openings: { seed: 1, openings: [] } as never }),
    // A wall laid around no openings draws as none; one of other options is refused still.
    () => r.set({ tileable: null, openings: createWall({ seed: 1, maxLine: 30 }) }),
    () => r.set({ tileable: null, openings: createWall({ seed: 1 }) }),
    () => r.set({ tileable: null, openings: createWall({ seed: 2, maxLine: 30, openings: [{ x0: 0, y0: 0, x1: 1, y1: 1 }] }) }),
    () => r.set({ holeColor: [0, 0, 2, 1] }),
    () => r.set({ holeColor: 'red' as never }),
    () => r.set({ tileable: { width: 8, height: 8 }, openings: createWall({ seed: 1, maxLine: 30, openings: [{ x0: 0, y0: 0, x1: 1, y1: 1 }] }) }),
    // Options on Object.prototype are no options: the renderer draws its defaults.
    () => {
      const proto = Object.prototype as Record<string, unknown>;
      Object.assign(proto, { seed: 'x', samples: 99, tileable: 7, shading: 3 });
      try {
        const polluted = createWallRenderer(document.createElement('canvas'));
        polluted.set({});
        polluted.dispose();
      } finally {
        for (const k of ['seed', 'samples', 'tileable', 'shading']) delete proto[k];
      }
    },
  ];
  r.resize(8, 8);
  const out = calls.map(attempt);
  // Nothing changed: the size is the last good one, and the renderer still draws.
  out.push(`${c.width}x${c.height}`);
  out.push(attempt(() => r.render({ x: 0.5, y: 0.5, scale: 4 })));
  r.dispose();
  return out;
}

/**
 * The attack values of tests/attacks.ts against createWallRenderer and every method and
 * option of a renderer on a 4 x 4 canvas: what went wrong, one line each.
 */
function attacks(): string[] {
  const c = document.createElement('canvas');
  const r = createWallRenderer(c, { seed: 1 });
  r.resize(4, 4);
  const camera = { x: 0.5, y: 0.5, scale: 4 };
  const tile = { width: 4, height: 4, x: 0, y: 0 };
  // An object of no own fields is no change (a Date included); a Proxy whose traps throw or a revoked one is refused.
  const keyless = (v: unknown) => typeof v === 'object' && v !== null && v !== trapProxy && v !== revoked && !Array.isArray(v) && Object.keys(v).length === 0;
  const wrong = [
    ...probe('createWallRenderer', (v) => createWallRenderer(v as never).dispose(), () => false),
    ...probe('createWallRenderer', (v) => createWallRenderer(document.createElement('canvas'), v as never).dispose(), or(is(undefined), keyless), NOT_OBJECTS),
    ...probe('set', (v) => r.set(v as never), or(is(undefined), keyless), NOT_OBJECTS),
    ...probe('seed', (v) => r.set({ seed: v as number }), or(is(undefined), isInt(0, 2 ** 20))),
    ...probe('colors', (v) => r.set({ colors: v as number }), or(is(undefined), isInt(3, 64))),
    ...probe('maxLine', (v) => r.set({ maxLine: v as number }), or(is(undefined, Infinity), isInt(1, 2 ** 20))),
    ...probe('view', (v) => r.set({ view: v as never }), is(undefined)),
    ...probe('samples', (v) => r.set({ samples: v as number }), or(is(undefined), isInt(1, 32))),
    ...probe('shading', (v) => r.set({ shading: v as never }), or(is(undefined), keyless)),
    ...probe('toneMap', (v) => r.set({ toneMap: v as never }), is(undefined, null)),
    ...probe('stampMap', (v) => r.set({ stampMap: v as never }), is(undefined, null)),
    ...probe('tileable', (v) => r.set({ tileable: v as never }), is(undefined, null)),
    ...probe('resolution', (v) => r.set({ resolution: v as number }), (v) => v === undefined || (typeof v === 'number' && v >= 1 / 16 && v <= 1)),
    ...probe('compiled', (v) => r.compiled(v as never), or(is(undefined), keyless), NOT_OBJECTS),
    ...probe('width', (v) => r.resize(v as number, 4), () => false),
    ...probe('height', (v) => r.resize(4, v as number), () => false),
    ...probe('render', (v) => r.render(v as never), is(undefined), NOT_OBJECTS),
    ...probe('x', (v) => r.render({ ...camera, x: v as number }), isBelow(2 ** 23)),
    ...probe('y', (v) => r.render({ ...camera, y: v as number }), isBelow(2 ** 23)),
    ...probe('scale', (v) => r.render({ ...camera, scale: v as number }), (v) => typeof v === 'number' && v >= 1 / 256 && v <= 65536),
    ...probe('renderTile', (v) => r.renderTile(camera, v as never), () => false, NOT_OBJECTS),
    ...probe('width', (v) => r.renderTile(camera, { ...tile, width: v as number }), isInt(1, 2 ** 24)),
    ...probe('x', (v) => r.renderTile(camera, { ...tile, x: v as number }), isInt(0, 2 ** 24)),
  ];
  r.dispose();
  return wrong;
}

/**
 * Renderers made and disposed in a loop never evict a live one: its context stays, and
 * it draws what it drew before. After dispose, every method throws.
 */
function disposeLoop(n: number): { keptLost: boolean; same: boolean; after: string[] } {
  const keep = document.createElement('canvas');
  const live = createWallRenderer(keep, { view: 'bricks' });
  live.resize(32, 32);
  const camera = { x: 3.5, y: 2.5, scale: 8 };
  live.render(camera);
  const before = sum(pixelsOf(keep));
  let last: WallRenderer | null = null;
  for (let k = 0; k < n; k++) {
    const c = document.createElement('canvas');
    c.width = c.height = 8;
    last = createWallRenderer(c, { seed: k });
    last.render({ x: k, y: 0, scale: 2 });
    last.dispose();
  }
  live.render(camera);
  const same = sum(pixelsOf(keep)) === before;
  const after = [() => last!.render(camera), () => last!.set({ seed: 1 }), () => last!.resize(4, 4), () => last!.dispose()].map(attempt);
  const keptLost = keep.getContext('webgl2')!.isContextLost();
  live.dispose();
  return { keptLost, same, after };
}

/**
 * set() and render() in the same task as a loss, before the lost event: no error; the
 * change waits, and once restored the picture is that of the new settings.
 */
async function lostBeforeEvent(): Promise<{ errors: string[]; restored: boolean; equal: boolean }> {
  const camera = { x: -2.5, y: 7.25, scale: 8 };
  const reference = document.createElement('canvas');
  const ref = createWallRenderer(reference, { seed: 4, view: 'uv' });
  ref.resize(40, 24);
  ref.render(camera);
  const want = sum(pixelsOf(reference));
  ref.dispose();

  const c = document.createElement('canvas');
  const r = createWallRenderer(c, { seed: 4, view: 'bricks' });
  r.resize(40, 24);
  r.render(camera);
  const ext = c.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
  const lost = new Promise((ok) => c.addEventListener('webglcontextlost', ok, { once: true }));
  ext.loseContext();
  const errors = [attempt(() => r.set({ view: 'uv', samples: 2 })), attempt(() => r.set({ samples: 1 })), attempt(() => r.render(camera))].filter((e) => e !== 'no error');
  await lost;
  await new Promise((ok) => setTimeout(ok, 0));
  const restored = new Promise((ok) => c.addEventListener('webglcontextrestored', ok, { once: true }));
  ext.restoreContext();
  await restored;
  await new Promise((ok) => setTimeout(ok, 0));
  const equal = sum(pixelsOf(c)) === want;
  const back = !r.contextLost;
  r.dispose();
  return { errors, restored: back, equal };
}

/**
 * A canvas wider than the largest drawing buffer: the renderer draws the view at the
 * buffer's size, so buffer pixel (px, py) shows the cell under canvas pixel
 * (px, py) * canvas / buffer. Checked with the orientation view against the core.
 */
function smallBuffer(): { canvas: number[]; buffer: number[]; checked: number; bad: number; first: string } {
  const wall = createWall({ seed: 2, maxLine: 4 });
  const c = document.createElement('canvas');
  const r = createWallRenderer(c, { seed: 2, maxLine: 4, view: 'orientation' });
  const gl = c.getContext('webgl2')!;
  const width = Math.min(16384, gl.getParameter(gl.MAX_VIEWPORT_DIMS)[0] + 3808);
  r.resize(width, 8);
  const camera = { x: 101.5, y: -3.25, scale: 4 };
  r.render(camera);
  const bw = gl.drawingBufferWidth, bh = gl.drawingBufferHeight;
  const px = pixelsOf(c);
  r.dispose();
  let checked = 0, bad = 0, first = '';
  for (let py = 0; py < bh; py++) for (let qx = 0; qx < bw; qx++) {
    // The canvas point under the centre of buffer pixel (qx, py), in wall coordinates.
    const x = camera.x + ((qx + 0.5) * (width / bw) - width / 2) / camera.scale;
    const y = camera.y + ((py + 0.5) * (8 / bh) - 4) / camera.scale;
    if (Math.abs(x - Math.round(x)) < 0.01 || Math.abs(y - Math.round(y)) < 0.01) continue;
    const vertical = wall.tile(Math.floor(x), Math.floor(y)).orientation === 'vertical';
    const k = 4 * (py * bw + qx);
    checked++;
    if ((px[k] === 217) !== vertical) {
      if (!bad) first = `buffer pixel (${qx}, ${py}) at (${x}, ${y}): got ${px.subarray(k, k + 3)}, core says ${vertical ? 'vertical' : 'horizontal'}`;
      bad++;
    }
  }
  return { canvas: [width, 8], buffer: [bw, bh], checked, bad, first };
}

/**
 * A reduced resolution: each pixel of a 64 x 40 canvas drawn at resolution 1/k equals the
 * pixel (floor(x / k), floor(y / k)) of a 64/k x 40/k canvas drawn at full resolution and a
 * k times smaller scale; back at resolution 1 it equals a fresh full-resolution picture.
 */
function reducedResolution(): { bad: Record<string, number>; back: boolean; low: number } {
  const options = { seed: 6, maxLine: 3, shading: 'cobblestone' as const };
  const camera = { x: -3.25, y: 7.5, scale: 16 };
  const draw = (w: number, h: number, scale: number, resolution: number) => {
    const c = document.createElement('canvas');
    const r = createWallRenderer(c, { ...options, resolution });
    r.resize(w, h);
    r.render({ ...camera, scale });
    const px = pixelsOf(c);
    return { r, px };
  };
  const bad: Record<string, number> = {};
  for (const k of [2, 4]) {
    const small = draw(64 / k, 40 / k, 16 / k, 1), big = draw(64, 40, 16, 1 / k);
    small.r.dispose();
    let n = 0;
    for (let y = 0; y < 40; y++) for (let x = 0; x < 64; x++) for (let c = 0; c < 4; c++) {
      n += +(big.px[4 * (y * 64 + x) + c] !== small.px[4 * (Math.floor(y / k) * (64 / k) + Math.floor(x / k)) + c]);
    }
    bad[`1/${k}`] = n;
    if (k === 4) {
      big.r.set({ resolution: 1 });
      big.r.render({ ...camera, scale: 16 });
      const again = pixelsOf(big.r.canvas);
      const full = draw(64, 40, 16, 1);
      const back = sum(again) === sum(full.px);
      full.r.dispose();
      big.r.dispose();
      return { bad, back, low: sum(again) === sum(big.px) ? 1 : 0 };
    }
    big.r.dispose();
  }
  throw new Error('unreachable');
}

/** A renderer on an OffscreenCanvas draws what one on a page's canvas draws, pixel for pixel. */
function offscreen(): boolean {
  const options = { seed: 3, maxLine: 2, shading: 'mosaic' as const };
  const a = createWallRenderer(new OffscreenCanvas(48, 32), options), b = createWallRenderer(document.createElement('canvas'), options);
  for (const r of [a, b]) {
    r.resize(48, 32);
    r.render({ x: 2.5, y: -1, scale: 12 });
  }
  const same = sum(pixelsOf(a.canvas)) === sum(pixelsOf(b.canvas));
  a.dispose();
  b.dispose();
  return same;
}

/** compiled(): false for a program not built yet, true once set() built it and for what needs no new program; bad options throw as set does. */
function compiledCheck(): (boolean | string)[] {
  const r = createWallRenderer(document.createElement('canvas'), { seed: 1 });
  const out: (boolean | string)[] = [r.compiled({ seed: 9, resolution: 0.5 }), r.compiled({ view: 'normal' })];
  r.set({ view: 'normal' });
  out.push(r.compiled({ view: 'normal' }), r.compiled({ view: 'shaded' }), r.compiled({ shading: 'stainedGlass' }));
  try {
    r.compiled({ samples: 0 });
  } catch (e) {
    out.push(String(e));
  }
  r.dispose();
  return out;
}

/**
 * The same pictures with ten fields set on Object.prototype (as a page's other code may
 * set them): a plain wall, a tileable one, a tone map, drawn with and without the fields,
 * and whether each pair is the same, pixel for pixel.
 */
function polluted(): { same: boolean[]; errors: string[] } {
  const tone = Object.assign(document.createElement('canvas'), { width: 4, height: 4 });
  const g = tone.getContext('2d')!;
  g.fillStyle = '#c84';
  g.fillRect(0, 0, 2, 4);
  const pictures = () => [
    draw('shaded', { x: 3.5, y: -2, scale: 12 }, 48, 32).px,
    draw('bricks', { x: 3.5, y: -2, scale: 12 }, 48, 32, { width: 8, height: 6 }).px,
    (() => {
      const canvas = document.createElement('canvas');
      const r = createWallRenderer(canvas, { seed: 5, toneMap: { image: tone, cells: 8 }, samples: 2 });
      r.resize(48, 32);
      r.render({ x: 0, y: 0, scale: 12 });
      const px = pixelsOf(canvas);
      r.dispose();
      return px;
    })(),
  ];
  const clean = pictures().map(sum);
  const keys = ['scale', 'color', 'length', 'src', 'width', 'height', 'min', 'mag', 'wrap', 'type'];
  const proto = Object.prototype as Record<string, unknown>;
  const errors: string[] = [];
  let dirty: number[] = [];
  keys.forEach((k, n) => (proto[k] = n + 1));
  try {
    dirty = pictures().map(sum);
  } catch (e) {
    errors.push(String(e));
  } finally {
    for (const k of keys) delete proto[k];
  }
  return { same: clean.map((c, k) => c === dirty[k]), errors };
}

/** A facade around (x, y): a door with quoins, a window with its sill, a set plaque and a few small openings, some overlapping, in the 8 x 6 cells a 128 x 96 view at 16 px a cell shows. */
function facade(x: number, y: number): OpeningOptions[] {
  return [
    ...door({ x: x - 3.3, y: y - 2.9, width: 1.3, height: 2.7, jambs: true }),
    ...windowOpening({ x: x + 0.6, y: y - 1.2, width: 1.1, height: 1.3 }),
    { x0: x - 1.1, y0: y + 1.2, x1: x + 0.2, y1: y + 1.9, kind: 'stone' },
    { x0: x + 2.2, y0: y - 2.7, x1: x + 3.05, y1: y - 1.6 },
    { x0: x + 2.7, y0: y - 2.2, x1: x + 3.6, y1: y - 0.9, kind: 'stone' },
    { x0: x + 2.4, y0: y + 0.7, x1: x + 2.55, y1: y + 0.83 },
  ];
}

/**
 * renderTileFloatAsync against renderTileFloat: the same floats for tiles of a height map
 * and of the lit view (three reads in flight at once, each its own tile); a bad tile and a
 * disposed renderer reject with the messages the others throw.
 */
async function floatAsync(): Promise<{ differ: number[]; nonZero: boolean; rejected: string[] }> {
  const c = document.createElement('canvas');
  const r = createWallRenderer(c, { seed: 6, maxLine: 3, view: 'height' });
  r.resize(32, 24);
  const camera = { x: -3.25, y: 7.5, scale: 16 };
  const tiles = [{ width: 96, height: 48, x: 0, y: 0 }, { width: 96, height: 48, x: 64, y: 24 }, { width: 96, height: 48, x: 32, y: 0 }];
  const pending = tiles.map((t) => r.renderTileFloatAsync(camera, t));
  const late = await Promise.all(pending);
  const now = tiles.map((t) => r.renderTileFloat(camera, t));
  const differ = late.map((a, k) => a.reduce((n, v, i) => n + +(v !== now[k]![i]), 0));
  r.set({ view: 'shaded' });
  const lit = await r.renderTileFloatAsync(camera, tiles[1]!);
  differ.push(lit.reduce((n, v, i) => n + +(v !== r.renderTileFloat(camera, tiles[1]!)[i]), 0));
  const rejected: string[] = [];
  for (const bad of [() => r.renderTileFloatAsync(camera, { width: 0, height: 8, x: 0, y: 0 }), () => (r.dispose(), r.renderTileFloatAsync(camera, tiles[0]!))]) {
    await bad().then(() => rejected.push('resolved'), (e: Error) => rejected.push(`${e.name}: ${e.message}`));
  }
  return { differ, nonZero: late[0]!.some((v) => v > 0 && v < 1), rejected };
}

Object.assign(window, { rendererTest: { facade, polluted, views, seams, badInput, attacks, disposeLoop, lostBeforeEvent, smallBuffer, reducedResolution, compiledCheck, offscreen, floatAsync, ready: true } });
