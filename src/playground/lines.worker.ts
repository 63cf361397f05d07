// The line counts of the view, off the main thread: the view never waits for them.
import { createWall, type Wall } from '../index.js';
import { countLines, type CellRegion, type LineCounts } from './lines.js';

/** A request: the wall's options and the region in view. */
export interface LinesRequest {
  id: number;
  seed: number;
  colors: number;
  maxLine: number;
  region: CellRegion;
}

/** The answer to request `id`, or why it failed. */
export type LinesReply = { id: number; maxLine: number; counts: LineCounts; ms: number } | { id: number; error: string };

let wall: Wall | null = null;

self.onmessage = (e: MessageEvent<LinesRequest>) => {
  const { id, seed, colors, maxLine, region } = e.data;
  try {
    if (!wall || wall.seed !== seed || wall.colors !== colors || wall.maxLine !== maxLine) wall = createWall({ seed, colors, maxLine });
    const t = performance.now();
    const counts = countLines(wall, region);
    self.postMessage({ id, maxLine, counts, ms: performance.now() - t } satisfies LinesReply);
  } catch (err) {
    self.postMessage({ id, error: (err as Error).message } satisfies LinesReply);
  }
};
