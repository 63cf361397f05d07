// The line counts of the view, off the main thread: the view never waits for them.
import { createTileableWall } from '../tileable/wall.js';
import { createWall, type Wall } from '../core/wall.js';
import { countLines, type CellRegion, type LineCounts } from './lines.js';

/** A request: the wall's options and the region in view. */
export interface LinesRequest {
  id: number;
  seed: number;
  colors: number;
  maxLine: number;
  /** A tileable wall's period, or null. */
  tileable: { width: number; height: number } | null;
  region: CellRegion;
}

/** The answer to request `id`, or why it failed. */
export type LinesReply = { id: number; maxLine: number; counts: LineCounts; ms: number } | { id: number; error: string };

let wall: Wall | null = null, made = '';

self.onmessage = (e: MessageEvent<LinesRequest>) => {
  const { id, seed, colors, maxLine, tileable, region } = e.data;
  try {
    const key = JSON.stringify([seed, colors, maxLine, tileable]);
    if (!wall || key !== made) {
      wall = tileable ? createTileableWall({ ...tileable, seed, colors, maxLine }) : createWall({ seed, colors, maxLine });
      made = key;
    }
    const t = performance.now();
    const counts = countLines(wall, region);
    self.postMessage({ id, maxLine, counts, ms: performance.now() - t } satisfies LinesReply);
  } catch (err) {
    self.postMessage({ id, error: (err as Error).message } satisfies LinesReply);
  }
};
