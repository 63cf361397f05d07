// Filtering harness (issue 16): the look at one sample against the same look drawn at
// 8x the resolution and box-filtered (the truth), with and without `antialias`; each
// feature's resolution independence; point samples; colours kept; clipping.
import { createShading, presets, SHADING_FEATURES, type PresetName, type Shading } from '../src/index.js';
import { createWallRenderer, type Camera, type WallRendererOptions } from '../src/render/renderer.js';

/** The test canvas; the truth is drawn at TRUTH times each side. */
const W = 48, H = 32, TRUTH = 8;

/** The renderer's picture of `options` under `camera` on a w x h canvas, RGBA8, bottom row first. */
function draw(options: WallRendererOptions, camera: Camera, w = W, h = H): Uint8Array {
  const canvas = document.createElement('canvas');
  const r = createWallRenderer(canvas, options);
  r.resize(w, h);
  r.render(camera);
  const g = canvas.getContext('webgl2')!;
  const out = new Uint8Array(w * h * 4);
  g.readPixels(0, 0, w, h, g.RGBA, g.UNSIGNED_BYTE, out);
  r.dispose();
  return out;
}

/** Rec. 709 luminance of pixel k of an RGBA8 picture, 0 to 255. */
const luminance = (p: ArrayLike<number>, k: number) => 0.2126 * p[k]! + 0.7152 * p[k + 1]! + 0.0722 * p[k + 2]!;

/** The luminance of each pixel of a W x H picture: drawn at TRUTH x TRUTH the resolution (antialiased) and box-filtered. */
function truth(options: WallRendererOptions, camera: Camera): Float64Array {
  const big = draw({ ...options, antialias: true, samples: 1 }, { ...camera, scale: camera.scale * TRUTH }, W * TRUTH, H * TRUTH);
  const out = new Float64Array(W * H);
  for (let y = 0; y < H * TRUTH; y++) for (let x = 0; x < W * TRUTH; x++) {
    out[Math.floor(y / TRUTH) * W + Math.floor(x / TRUTH)]! += luminance(big, 4 * (y * W * TRUTH + x)) / (TRUTH * TRUTH);
  }
  return out;
}

/** Mean absolute luminance difference (0 to 255) of a W x H picture from the truth. */
function error(p: Uint8Array, t: Float64Array): number {
  let sum = 0;
  for (let k = 0; k < W * H; k++) sum += Math.abs(luminance(p, 4 * k) - t[k]!);
  return sum / (W * H);
}

/** The camera of a test at `scale` pixels per cell (away from 0 on both axes, not on a cell's corner). */
const at = (scale: number): Camera => ({ x: 10.37, y: -4.61, scale });

/**
 * For a preset at `scale` pixels per cell: the error from the truth of 1 sample
 * antialiased, of 1 sample and of 8 shared samples point-sampled.
 */
function errors(preset: PresetName | Shading, scale: number): { aa: number; point: number; point8: number } {
  const base: WallRendererOptions = { seed: 3, shading: preset };
  const camera = at(scale);
  const t = truth(base, camera);
  return {
    aa: error(draw({ ...base, antialias: true }, camera), t),
    point: error(draw({ ...base, antialias: false }, camera), t),
    point8: error(draw({ ...base, antialias: false, samples: 8 }, camera), t),
  };
}

/** Features that live in the mortar's gap: the others are tried on a wall without one. */
const IN_GAP = new Set(['mortarNoise', 'cornerRadius', 'chips', 'mortarGlow', 'highlight']);

/**
 * A preset with every feature off but `feature` at full strength (the glow at 1, the
 * radius at 0.2), one colour and no jitter, and a gap only for the features that need
 * one: so that what aliases is the feature itself, not the bricks' tones or the mortar.
 */
function only(feature: (typeof SHADING_FEATURES)[number] | null, preset: PresetName): Shading {
  const off = Object.fromEntries(SHADING_FEATURES.map((f) => [f, 0]));
  const on = feature === null ? {} : { [feature]: feature === 'cornerRadius' ? 0.2 : 1 };
  const tone = [{ color: presets[preset].palette[0]!.color, weight: 1 }];
  return createShading({ ...off, ...on, palette: tone, jitter: 0, mortarWidth: feature !== null && IN_GAP.has(feature) ? presets[preset].mortarWidth : 0 }, presets[preset]);
}

/** For each feature alone (and none) over `preset`: the antialiased and point-sampled errors from the truth at `scale`. */
function features(scale: number, preset: PresetName = 'castle'): Record<string, { aa: number; point: number }> {
  const out: Record<string, { aa: number; point: number }> = {};
  for (const f of [null, ...SHADING_FEATURES]) {
    const base: WallRendererOptions = { seed: 3, shading: only(f, preset) };
    const t = truth(base, at(scale));
    out[f ?? 'none'] = { aa: error(draw({ ...base, antialias: true }, at(scale)), t), point: error(draw({ ...base, antialias: false }, at(scale)), t) };
  }
  return out;
}

/**
 * A plain wall's albedo (no noise, no corners) close up: how many pixels are neither the
 * mortar's colour nor a palette colour, point-sampled and antialiased.
 */
function edges(): { point: number; aa: number; total: number } {
  const s = createShading({ ...Object.fromEntries(SHADING_FEATURES.map((f) => [f, 0])), palette: [{ color: [0.8, 0.2, 0.4], weight: 1 }, { color: [0.2, 0.6, 1], weight: 1 }], jitter: 0, mortarWidth: 0.1, mortarColor: [0.1, 0.3, 0.2] });
  const colours = [s.mortarColor, ...s.palette.map((e) => e.color)].map((c) => c.map((v) => Math.round(v * 255)));
  const count = (p: Uint8Array) => {
    let n = 0;
    for (let k = 0; k < p.length; k += 4) if (!colours.some((c) => c.every((v, i) => Math.abs(v - p[k + i]!) <= 1))) n++;
    return n;
  };
  const camera = at(24);
  return { point: count(draw({ shading: s, view: 'albedo', antialias: false }, camera)), aa: count(draw({ shading: s, view: 'albedo', antialias: true }, camera)), total: W * H };
}

/**
 * Colours kept: a flat lit stone shows its palette colour and the middle of a wide gap
 * its mortar colour (the worst channel difference, 0 to 255, over pixels whose core
 * distance is on a stone's flat top or within a tenth of the gap of its middle).
 */
function colours(): { stone: number; mortar: number; checked: [number, number] } {
  const s = createShading({
    ...Object.fromEntries(SHADING_FEATURES.map((f) => [f, 0])),
    palette: [{ color: [0.75, 0.13, 0.16], weight: 1 }, { color: [0.13, 0.31, 0.75], weight: 1 }], jitter: 0, mortarWidth: 0.3, mortarColor: [0.85, 0.82, 0.77], bevel: 0.05,
  });
  const camera = { x: 3.3, y: 1.7, scale: 64 };
  const p = draw({ shading: s, seed: 2 }, camera);
  const a = draw({ shading: s, seed: 2, view: 'albedo' }, camera);
  const d = draw({ shading: s, seed: 2, view: 'distance' }, camera);
  let stone = 0, mortar = 0;
  const checked: [number, number] = [0, 0];
  for (let k = 0; k < p.length; k += 4) {
    const distance = d[k]! / 255 / 2; // the distance view is 2 x the core's distance
    if (distance > 0.15 + 0.05 + 0.05) {
      checked[0]++;
      for (let i = 0; i < 3; i++) stone = Math.max(stone, Math.abs(p[k + i]! - a[k + i]!));
    } else if (distance < 0.015) {
      checked[1]++;
      for (let i = 0; i < 3; i++) mortar = Math.max(mortar, Math.abs(p[k + i]! - Math.round(s.mortarColor[i]! * 255)));
    }
  }
  return { stone, mortar, checked };
}

/** For each preset at 4 samples: the share of pixels with a channel at 0 or 255. */
function clipping(): Record<string, number> {
  const out: Record<string, number> = {};
  for (const name of Object.keys(presets) as PresetName[]) {
    const p = draw({ shading: name, samples: 4, seed: 1 }, at(24), 96, 64);
    let n = 0;
    for (let k = 0; k < p.length; k += 4) if ([0, 1, 2].some((i) => p[k + i] === 255 || p[k + i] === 0)) n++;
    out[name] = n / (p.length / 4);
  }
  return out;
}

(window as unknown as { filterTest: object }).filterTest = { ready: true, errors, features, edges, colours, clipping };

/** The truth, one antialiased sample and one point sample side by side, each pixel `zoom` x `zoom`, as a PNG data URL (for looking, not for testing). */
function sideBySide(preset: PresetName | Shading, scale: number, zoom = 6): string {
  const base: WallRendererOptions = { seed: 3, shading: preset };
  const camera = at(scale);
  const big = draw({ ...base, antialias: true }, { ...camera, scale: camera.scale * TRUTH }, W * TRUTH, H * TRUTH);
  const box = new Float64Array(W * H * 3);
  for (let y = 0; y < H * TRUTH; y++) for (let x = 0; x < W * TRUTH; x++) for (let i = 0; i < 3; i++) {
    box[3 * (Math.floor(y / TRUTH) * W + Math.floor(x / TRUTH)) + i]! += big[4 * (y * W * TRUTH + x) + i]! / (TRUTH * TRUTH);
  }
  const pictures = [Uint8Array.from({ length: W * H * 4 }, (_, k) => (k % 4 === 3 ? 255 : box[3 * (k >> 2) + (k % 4)]!)), draw({ ...base, antialias: true }, camera), draw({ ...base, antialias: false }, camera)];
  const c = document.createElement('canvas');
  c.width = 3 * W * zoom + 2 * zoom;
  c.height = H * zoom;
  const g = c.getContext('2d')!;
  pictures.forEach((p, n) => {
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const k = 4 * ((H - 1 - y) * W + x);
      g.fillStyle = `rgb(${p[k]},${p[k + 1]},${p[k + 2]})`;
      g.fillRect(n * (W + 1) * zoom + x * zoom, y * zoom, zoom, zoom);
    }
  });
  return c.toDataURL('image/png');
}
Object.assign((window as unknown as { filterTest: object }).filterTest, { sideBySide });
