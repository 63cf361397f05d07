// Shading harness (issue 9): presets, what each parameter changes, the normal against
// finite differences of the height, and supersampling (the shared-structure loop
// against the per-sample reference, and aliasing against 64 samples).
import * as twgl from 'twgl.js';
import { createShading, createWall, presets, SHADING_FEATURES, type PresetName, type Shading } from '../src/index.js';
import { createWallRenderer, type Camera, type WallRendererOptions } from '../src/render/renderer.js';
import { compileProgram, fragmentSource, viewFragment } from '../src/render/programs.js';
import { packShading, shadingFeatures } from '../src/core/shading.js';
import { dappingKind } from '../src/core/dapping.js';
import { glslMaxLine } from '../src/library/constants.js';
import { VIEWS, type WallView } from '../src/library/views.js';
import { drawFloat as drawFloatIn } from './float.js';

const W = 96, H = 64;

/** A canvas's pixels, bottom row first, RGBA8. */
function pixelsOf(c: HTMLCanvasElement): Uint8Array {
  const g = c.getContext('webgl2')!;
  const out = new Uint8Array(g.drawingBufferWidth * g.drawingBufferHeight * 4);
  g.readPixels(0, 0, g.drawingBufferWidth, g.drawingBufferHeight, g.RGBA, g.UNSIGNED_BYTE, out);
  return out;
}

/** The renderer's picture, and its PNG (data URL) when asked. */
function draw(options: WallRendererOptions, camera: Camera, png = false, w = W, h = H): { px: number[]; png: string } {
  const canvas = document.createElement('canvas');
  const r = createWallRenderer(canvas, options);
  r.resize(w, h);
  r.render(camera);
  const px = [...pixelsOf(canvas)];
  const url = png ? canvas.toDataURL('image/png') : '';
  r.dispose();
  return { px, png: url };
}

const CAMERA: Camera = { x: 10.25, y: -4.5, scale: 24 };

/** Each preset: its PNG, how many distinct colours, and how many pixels differ from each other preset. */
function presetPictures(): Record<string, { png: string; distinct: number; differs: Record<string, number> }> {
  const names = Object.keys(presets) as PresetName[];
  const pics = names.map((p) => draw({ seed: 3, shading: p, samples: 2 }, CAMERA, true));
  const out: Record<string, { png: string; distinct: number; differs: Record<string, number> }> = {};
  names.forEach((name, i) => {
    const px = pics[i]!.px;
    const colours = new Set<number>();
    for (let k = 0; k < px.length; k += 4) colours.add((px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!);
    const differs: Record<string, number> = {};
    names.forEach((other, j) => {
      if (j === i) return;
      let n = 0;
      for (let k = 0; k < px.length; k += 4) if (px[k] !== pics[j]!.px[k] || px[k + 1] !== pics[j]!.px[k + 1] || px[k + 2] !== pics[j]!.px[k + 2]) n++;
      differs[other] = n / (W * H);
    });
    out[name] = { png: pics[i]!.png, distinct: colours.size, differs };
  });
  return out;
}

/**
 * Pixels that change between shading `a` and `b` in view `view`, against the core's
 * distance from the pixel centre to its brick's sides: the largest distance of a
 * changed pixel, how many changed, and how many pixels at least `far` from the sides
 * and at most `near` from them changed.
 */
function locality(a: Partial<Shading>, b: Partial<Shading>, view: WallView, near: number, far: number) {
  const wall = createWall({ seed: 3 });
  const camera: Camera = { x: 10.25, y: -4.5, scale: 64 };
  const pa = draw({ seed: 3, shading: a, view }, camera).px, pb = draw({ seed: 3, shading: b, view }, camera).px;
  let changed = 0, maxDistance = 0, nearChanged = 0, nearCount = 0, farChanged = 0, farCount = 0;
  for (let py = 0; py < H; py++) for (let qx = 0; qx < W; qx++) {
    const x = camera.x + (qx + 0.5 - W / 2) / camera.scale, y = camera.y + (py + 0.5 - H / 2) / camera.scale;
    const d = wall.brickAt(x, y).distance;
    const k = 4 * (py * W + qx);
    const diff = pa[k] !== pb[k] || pa[k + 1] !== pb[k + 1] || pa[k + 2] !== pb[k + 2];
    if (diff) changed++, (maxDistance = Math.max(maxDistance, d));
    if (d <= near) nearCount++, diff && nearChanged++;
    if (d >= far) farCount++, diff && farChanged++;
  }
  return { changed, maxDistance, nearChanged, nearCount, farChanged, farCount };
}

const canvas = document.createElement('canvas');
const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true })!;
if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no EXT_color_buffer_float');
const vao = gl.createVertexArray();

/** Draws program `p` into a w x h RGBA32F target and reads it back. */
function drawFloat(p: twgl.ProgramInfo, uniforms: Record<string, unknown>, w: number, h: number): Float32Array {
  return drawFloatIn(gl, vao, p, uniforms, w, h);
}

/** The uniforms of the renderer's program for `camera` on a w x h canvas (as WallRenderer.render). */
function uniformsFor(s: Shading, camera: Camera, w: number, h: number, seed = 3) {
  const px = 1 / (camera.scale * s.aspect), py = 1 / camera.scale;
  const ox = Math.floor(camera.x), oy = Math.floor(camera.y);
  return { u_origin: [ox, oy], u_offset: [camera.x - ox - (w / 2) * px, camera.y - oy - (h / 2) * py], u_scale: [px, py], u_params: [seed, 4, glslMaxLine(2)], u_shading: packShading(s) };
}

const programs = new Map<string, twgl.ProgramInfo>();
function viewProgram(view: WallView, samples: number, features: number, perSample: boolean, antialias = true): twgl.ProgramInfo {
  const key = `${view}/${samples}/${features}/${perSample}/${antialias}`;
  let p = programs.get(key);
  if (!p) programs.set(key, (p = compileProgram(gl, viewFragment({ view: VIEWS.indexOf(view), dappingKind: dappingKind(2), samples, features, perSample, antialias }))));
  return p;
}

const ALL = (1 << SHADING_FEATURES.length) - 1;

/** The picture of a view at `samples` per pixel, float, from the shared loop or the per-sample reference. */
function picture(view: WallView, s: Shading, camera: Camera, samples: number, perSample: boolean, features = shadingFeatures(s), antialias = true): Float32Array {
  return drawFloat(viewProgram(view, samples, features, perSample, antialias), uniformsFor(s, camera, W, H), W, H);
}

/** The largest channel difference between two pictures, in units of 1/255. */
function worst(a: Float32Array, b: Float32Array): number {
  let m = 0;
  for (let k = 0; k < a.length; k++) if (k % 4 !== 3) m = Math.max(m, Math.abs(a[k]! - b[k]!));
  return m * 255;
}

/** The shared-structure loop against the per-sample reference: worst difference per case. */
function sharedEqualsPerSample(): Record<string, number> {
  const out: Record<string, number> = {};
  for (const scale of [5, 40]) {
    const camera = { x: 10.25, y: -4.5, scale };
    for (const view of ['shaded', 'albedo', 'normal', 'uv'] as const) {
      for (const samples of [2, 8, 32]) {
        const s = presets.castle;
        out[`${view} x${samples} at ${scale} px/cell`] = worst(picture(view, s, camera, samples, false), picture(view, s, camera, samples, true));
      }
    }
  }
  return out;
}

/** Mean absolute difference from a 64-sample reference, for 1, 4 and 16 point samples (shaded castle, antialias off: what supersampling alone does). */
function aliasing(): Record<number, number> {
  const camera = { x: 10.25, y: -4.5, scale: 12 };
  const s = presets.castle;
  const ref = picture('shaded', s, camera, 64, true, shadingFeatures(s), false);
  const out: Record<number, number> = {};
  for (const n of [1, 4, 16]) {
    const p = picture('shaded', s, camera, n, false, shadingFeatures(s), false);
    let sum = 0;
    for (let k = 0; k < p.length; k++) if (k % 4 !== 3) sum += Math.abs(p[k]! - ref[k]!);
    out[n] = sum / (W * H * 3);
  }
  return out;
}

/**
 * For each feature and each of three presets (between them every feature is on in one):
 * the preset with that field 0, compiled out against compiled in: the worst difference.
 */
function featuresCompileOut(): Record<string, number> {
  const out: Record<string, number> = {};
  const camera = { x: 10.25, y: -4.5, scale: 24 };
  for (const base of ['castle', 'magma', 'stainedGlass'] as const) {
    for (const f of SHADING_FEATURES) {
      const s = createShading({ [f]: 0 } as Partial<Shading>, presets[base]);
      out[`${base} without ${f}`] = worst(picture('shaded', s, camera, 2, false), picture('shaded', s, camera, 2, false, ALL));
    }
  }
  return out;
}

/**
 * The analytic normal against central differences of the height (wallSurfaceAt, float
 * targets), away from where the height has a kink: the mortar's antialiased border,
 * and the medial lines of the rectangle where the nearest side changes.
 * Returns the worst and the 99th-percentile error of the slope, the pixels compared,
 * and the worst | |n| - 1 |.
 */
function normals(preset: PresetName | Shading, origin: [number, number]) {
  const s = typeof preset === 'string' ? presets[preset] : preset;
  const eps = 1e-4;
  const main = `precision highp float;
#include <shading>
uniform vec2 u_origin;
uniform vec2 u_offset;
uniform vec2 u_scale;
uniform vec3 u_params;
uniform vec4 u_shading[WALL_SHADING_SLOTS];
out vec4 outColor;
void main() {
  WallParams w = WallParams(u_params.x, u_params.y, u_params.z);
  WallShading s = wallShadingFromSlots(u_shading);
  vec2 p = u_offset + (floor(gl_FragCoord.xy) + 0.5) * u_scale;
  vec2 pixel = u_scale;
  WallBrick k = wallBrickAt(u_origin, p, w);
  WallSurface o = wallSurfaceAt(k, p, s, pixel);
  vec2 e = vec2(${eps} / s.aspect, ${eps});
  // The steps as float32 made them ((p + e) - (p - e) is exact: Sterbenz).
  vec2 hi_ = p + e, lo_ = p - e;
  WallSurface xp = wallSurfaceAt(k, vec2(hi_.x, p.y), s, pixel), xm = wallSurfaceAt(k, vec2(lo_.x, p.y), s, pixel);
  WallSurface yp = wallSurfaceAt(k, vec2(p.x, hi_.y), s, pixel), ym = wallSurfaceAt(k, vec2(p.x, lo_.y), s, pixel);
  vec2 fd = vec2(xp.height - xm.height, yp.height - ym.height) / ((hi_ - lo_) * vec2(s.aspect, 1.0));
  vec2 an = -o.normal.xy / o.normal.z / (0.1 * s.relief);
  vec2 asp = vec2(s.aspect, 1.0);
  vec2 d0 = (p - k.rect.xy) * asp, d1 = (k.rect.zw - p) * asp;
  vec2 v = min(d0, d1);
  float lo = min(min(o.stone, xp.stone), min(min(xm.stone, yp.stone), ym.stone));
  float hi = max(max(o.stone, xp.stone), max(max(xm.stone, yp.stone), ym.stone));
  bool smooth_ = (lo == 1.0 || hi == 0.0) && abs(v.x - v.y) > 4.0 * ${eps} && abs(d0.x - d1.x) > 4.0 * ${eps} && abs(d0.y - d1.y) > 4.0 * ${eps};
  outColor = vec4(length(fd - an) / max(1.0, length(an)), smooth_ ? 1.0 : 0.0, abs(length(o.normal) - 1.0), length(an));
}`;
  const p = compileProgram(gl, fragmentSource(main));
  const camera = { x: origin[0] + 0.25, y: origin[1] + 0.5, scale: 48 };
  const px = drawFloat(p, uniformsFor(s, camera, W, H), W, H);
  gl.deleteProgram(p.program);
  const errors: number[] = [];
  let unit = 0, steep = 0;
  for (let k = 0; k < px.length; k += 4) {
    unit = Math.max(unit, px[k + 2]!);
    if (px[k + 1] === 1) errors.push(px[k]!), px[k + 3]! > 0.5 && steep++;
  }
  errors.sort((a, b) => a - b);
  return { compared: errors.length, steep, worst: errors.at(-1) ?? 0, p99: errors[Math.floor(errors.length * 0.99)] ?? 0, unit };
}

/** The normal view decoded: the worst | |n| - 1 | over the picture (8-bit quantisation included). */
function normalView(preset: PresetName): number {
  const px = draw({ seed: 3, shading: preset, view: 'normal' }, CAMERA).px;
  let m = 0;
  for (let k = 0; k < px.length; k += 4) m = Math.max(m, Math.abs(Math.hypot(px[k]! / 127.5 - 1, px[k + 1]! / 127.5 - 1, px[k + 2]! / 127.5 - 1) - 1));
  return m;
}

Object.assign(window, { shadingTest: { ready: true, presetPictures, locality, sharedEqualsPerSample, aliasing, featuresCompileOut, normals, normalView } });

/** A canvas of w x h pixels filled by `paint`. */
function canvasOf(w: number, h: number, paint: (g: CanvasRenderingContext2D) => void): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = w;
  c.height = h;
  paint(c.getContext('2d')!);
  return c;
}

/**
 * A tone map: a 2 x 2 map of four colours repeating every 2 cells, against the core:
 * each stone's top shows the map (bilinear, repeating) under its brick's centre.
 * Near the origin and 2^23 away; returns pixels checked and the worst channel error.
 */
function toneMap(x: number, y: number): { checked: number; worst: number } {
  const colours = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]]; // image rows top first: (0,0) (1,0) / (0,1) (1,1)
  const image = canvasOf(2, 2, (g) => colours.forEach((c, k) => ((g.fillStyle = `rgb(${c})`), g.fillRect(k % 2, k >> 1, 1, 1))));
  const shading = createShading({ jitter: 0, gradient: 0, highlight: 0, scratches: 0, stamps: 0, grain: 0, chips: 0, mortarNoise: 0, cornerRadius: 0, mortarWidth: 0.1, bevel: 0.1 });
  const camera = { x, y, scale: 64 };
  const px = draw({ seed: 3, shading, view: 'albedo', toneMap: { image, cells: 2 } }, camera).px;
  const wall = createWall({ seed: 3 });
  // Texel (i, j) with j counted from the bottom (the texture is uploaded flipped).
  const texel = (i: number, j: number) => colours[((i % 2) + 2) % 2 + 2 * (1 - (((j % 2) + 2) % 2))]!;
  let checked = 0, worst = 0;
  for (let py = 0; py < H; py++) for (let qx = 0; qx < W; qx++) {
    const b = wall.brickAt(x + (qx + 0.5 - W / 2) / camera.scale, y + (py + 0.5 - H / 2) / camera.scale);
    if (b.distance < 0.05 + 0.1 + 2 / 64) continue;
    // The centre in texels (2 cells = 2 texels), less half a texel for bilinear filtering.
    const u = ((b.x0 + b.x1) / 2) % 2 - 0.5, v = ((b.y0 + b.y1) / 2) % 2 - 0.5;
    const i = Math.floor(u), j = Math.floor(v), fu = u - i, fv = v - j;
    const want = [0, 1, 2].map((c) => (texel(i, j)[c]! * (1 - fu) + texel(i + 1, j)[c]! * fu) * (1 - fv) + (texel(i, j + 1)[c]! * (1 - fu) + texel(i + 1, j + 1)[c]! * fu) * fv);
    const k = 4 * (py * W + qx);
    worst = Math.max(worst, ...want.map((w, c) => Math.abs(w - px[k + c]!)));
    checked++;
  }
  return { checked, worst };
}

/**
 * A stamp map: a black one draws what stamps 0 draws, bit for bit (the dabs add 0); a
 * white disc changes the stones. Returns the pixels that differ in each case.
 */
function stampMap(): { black: number; disc: number } {
  const black = canvasOf(16, 16, (g) => g.fillRect(0, 0, 16, 16));
  const disc = canvasOf(16, 16, (g) => ((g.fillStyle = '#000'), g.fillRect(0, 0, 16, 16), (g.fillStyle = '#fff'), g.beginPath(), g.arc(8, 8, 6, 0, 7), g.fill()));
  const none = draw({ seed: 3, shading: { stamps: 0 } }, CAMERA).px;
  const count = (a: number[], b: number[]) => a.filter((v, k) => v !== b[k]).length;
  return {
    black: count(draw({ seed: 3, shading: { stamps: 1 }, stampMap: black }, CAMERA).px, none),
    disc: count(draw({ seed: 3, shading: { stamps: 1 }, stampMap: disc }, CAMERA).px, none),
  };
}

/**
 * A tone map canvas repainted and given again to `set` (the same canvas): the new colour
 * is drawn, not the texture of the first upload. Returns the mean red and blue of the
 * stones' albedo before and after.
 */
function repaintedMap(): { before: number[]; after: number[] } {
  const image = canvasOf(2, 2, (g) => ((g.fillStyle = '#f00'), g.fillRect(0, 0, 2, 2)));
  const canvas = document.createElement('canvas');
  const r = createWallRenderer(canvas, { seed: 3, view: 'albedo', shading: { jitter: 0, gradient: 0, mortarWidth: 0, highlight: 0, scratches: 0 }, toneMap: { image, cells: 2 } });
  r.resize(W, H);
  const mean = () => {
    r.render(CAMERA);
    const px = pixelsOf(canvas);
    const m = [0, 0];
    for (let k = 0; k < px.length; k += 4) (m[0]! += px[k]!), (m[1]! += px[k + 2]!);
    return m.map((v) => v / (px.length / 4));
  };
  const before = mean();
  image.getContext('2d')!.fillStyle = '#00f';
  image.getContext('2d')!.fillRect(0, 0, 2, 2);
  r.set({ toneMap: { image, cells: 2 } });
  const after = mean();
  r.dispose();
  return { before, after };
}

/** What bad maps throw. */
function badMaps(): string[] {
  const r = createWallRenderer(document.createElement('canvas'));
  const attempts = [
    () => r.set({ toneMap: { image: 'wall.png' as never, cells: 2 } }),
    () => r.set({ toneMap: { image: canvasOf(2, 2, () => {}), cells: 0 } }),
    () => r.set({ toneMap: { image: canvasOf(2, 2, () => {}), cells: 2, scale: 1 } as never }),
    () => r.set({ stampMap: {} as never }),
    () => r.set({ stampMap: new Image() }),
  ];
  const out = attempts.map((f) => {
    try {
      f();
      return 'no error';
    } catch (e) {
      return `${(e as Error).name}: ${(e as Error).message}`;
    }
  });
  r.dispose();
  return out;
}

Object.assign((window as unknown as { shadingTest: object }).shadingTest, { toneMap, stampMap, badMaps, repaintedMap, createShading });
