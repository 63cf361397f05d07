// Compile-matrix harness (e2e/matrix.spec.ts): one renderer on a 4 x 4 canvas draws each
// row of the matrix once (e2e/matrix.ts) and says whether it compiled and drew.
import { presets, SHADING_FEATURES, SHADING_FIELDS, type PresetName, type ShadingChanges } from '../src/index.js';
import { createWallRenderer, type WallRendererOptions, type WallView } from '../src/render/renderer.js';
import type { ProgramMap } from '../src/library/maps.js';
import type { Row } from '../e2e/matrix.js';

const canvas = document.createElement('canvas');
const renderer = createWallRenderer(canvas);
renderer.resize(4, 4);
const gl = canvas.getContext('webgl2')!;

/** A small picture with some contrast, for the tone and stamp maps. */
function picture(): HTMLCanvasElement {
  const c = Object.assign(document.createElement('canvas'), { width: 8, height: 8 });
  const g = c.getContext('2d')!;
  g.fillStyle = '#000';
  g.fillRect(0, 0, 8, 8);
  g.fillStyle = '#c84';
  g.fillRect(2, 2, 4, 4);
  return c;
}
const image = picture();

/** The renderer option each program map comes from, and its value when a row binds it (null when not). */
const MAP_OPTIONS: Record<ProgramMap, [keyof WallRendererOptions, unknown]> = {
  toneMap: ['toneMap', { image, cells: 8 }],
  stampMap: ['stampMap', image],
  edgeMap: ['tileable', { width: 8, height: 8 }],
};

/** The options of a row: a preset named by `preset`, or each shading feature at castle's value (or half its range) or 0. */
function optionsOf(row: Row): WallRendererOptions {
  const shading: Record<string, number> = {};
  for (const name of SHADING_FEATURES) {
    const spec = SHADING_FIELDS.find((f) => f.name === name)!;
    shading[name] = row[name] ? ((presets.castle[name] as number) || Math.min(1, spec.max) / 2) : 0;
  }
  const maps = Object.fromEntries(Object.entries(MAP_OPTIONS).map(([m, [option, value]]) => [option, row[m] ? value : null]));
  const look = typeof row.preset === 'string' ? (row.preset as PresetName) : { ...presets.castle, ...(shading as ShadingChanges) };
  return { seed: 3, colors: 5, view: row.view as WallView, maxLine: row.maxLine as number, samples: row.samples as number, shading: look, ...maps };
}

/** Draws `row` once: '' when it compiled and drew opaque pixels without a GL error, else what went wrong. */
function draw(row: Row): string {
  try {
    renderer.set(optionsOf(row));
    renderer.render({ x: 3.3, y: -2.7, scale: 1.5 });
    const px = new Uint8Array(4 * 4 * 4);
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const error = gl.getError();
    if (error !== gl.NO_ERROR) return `GL error ${error}`;
    for (let k = 3; k < px.length; k += 4) if (px[k] !== 255) return `pixel ${(k - 3) / 4} has alpha ${px[k]}`;
    return '';
  } catch (e) {
    return String((e as Error).message).slice(0, 2000);
  }
}

/** The option each program map is set by (the spec checks that every program map has one). */
const mapOptions = () => Object.fromEntries(Object.entries(MAP_OPTIONS).map(([m, [option]]) => [m, option]));

Object.assign(window, { matrixTest: { draw, mapOptions, ready: true } });
