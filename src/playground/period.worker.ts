// A tileable wall's period, built off the main thread (4096 x 4096 takes about a second):
// the page shows its progress, may cancel it by ending the worker, and gets the blocks
// moved, not copied.
import { createPeriod, type Period } from '../tileable/period.js';

/** A request: the period and the wall's options. */
export interface PeriodRequest {
  width: number;
  height: number;
  seed: number;
  colors: number;
  maxLine: number;
}

/** Progress in [0, 1], the period built, or why it failed. */
export type PeriodReply = { progress: number } | { period: Period } | { error: string };

self.onmessage = (e: MessageEvent<PeriodRequest>) => {
  try {
    const period = createPeriod(e.data, (progress) => self.postMessage({ progress } satisfies PeriodReply));
    self.postMessage({ period } satisfies PeriodReply, { transfer: [period.blocks.buffer] });
  } catch (err) {
    self.postMessage({ error: (err as Error).message } satisfies PeriodReply);
  }
};
