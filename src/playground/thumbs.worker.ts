// The presets' thumbnails, drawn by the renderer on an OffscreenCanvas off the page's
// thread: each preset is its own shader program, and compiling seven of them would hold
// the page for seconds on a slow GPU (docs/PLAYGROUND.md, "Preset thumbnails").
import { presets, type PresetName } from '../core/shading.js';
import { createWallRenderer } from '../render/renderer.js';
import { THUMB_CAMERA } from './view.js';

/** What to draw: the thumbnail's size in pixels and the wall's options. */
export interface ThumbsRequest {
  width: number;
  height: number;
  seed: number;
  colors: number;
  maxLine: number;
}

/** One preset drawn (a PNG), or why the worker cannot draw (no WebGL2 in workers, say). */
export type ThumbsReply = { preset: PresetName; png: Blob } | { error: string };

self.onmessage = async (e: MessageEvent<ThumbsRequest>) => {
  const { width, height, ...wall } = e.data;
  try {
    const canvas = new OffscreenCanvas(width, height);
    const r = createWallRenderer(canvas, wall);
    r.resize(width, height);
    for (const preset of Object.keys(presets) as PresetName[]) {
      r.set({ shading: preset });
      r.render(THUMB_CAMERA);
      self.postMessage({ preset, png: await canvas.convertToBlob({ type: 'image/png' }) } satisfies ThumbsReply);
    }
    r.dispose();
  } catch (err) {
    self.postMessage({ error: (err as Error).message } satisfies ThumbsReply);
  }
};
