// The gallery's page: renders one picture with the renderer and returns it as a PNG
// data URL (scripts/gallery.ts drives it from headless Chromium).
import { createWallRenderer, type WallRendererOptions, type Camera } from '../src/render.js';
import { createWall, type OpeningOptions } from '../src/index.js';

/** One picture of the gallery: renderer options (openings as createWall takes them: the page lays the wall), a camera and a size in pixels. */
export interface Shot {
  options: Omit<WallRendererOptions, 'openings'> & { openings?: readonly OpeningOptions[] };
  camera: Camera;
  size: number;
}

function shoot(shot: Shot): string {
  const canvas = document.createElement('canvas');
  const { openings, ...options } = shot.options;
  const laid = openings ? createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine, openings }) : null;
  const r = createWallRenderer(canvas, { ...options, openings: laid });
  r.resize(shot.size, shot.size);
  r.render(shot.camera);
  const url = canvas.toDataURL('image/png');
  r.dispose();
  return url;
}

Object.assign(window, { gallery: { shoot, ready: true } });
