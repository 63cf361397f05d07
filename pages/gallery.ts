// The gallery's page: renders one picture with the renderer and returns it as a PNG
// data URL (scripts/gallery.ts drives it from headless Chromium).
import { createWallRenderer, type WallRendererOptions, type Camera } from '../src/render.js';

/** One picture of the gallery: renderer options, a camera and a size in pixels. */
export interface Shot {
  options: WallRendererOptions;
  camera: Camera;
  size: number;
}

function shoot(shot: Shot): string {
  const canvas = document.createElement('canvas');
  const r = createWallRenderer(canvas, shot.options);
  r.resize(shot.size, shot.size);
  r.render(shot.camera);
  const url = canvas.toDataURL('image/png');
  r.dispose();
  return url;
}

Object.assign(window, { gallery: { shoot, ready: true } });
