// Opens a page and waits for it to be ready, collecting the page's errors (uncaught
// exceptions, and the console lines of the kinds asked for) for the test to check at
// its end. Every spec opens its pages through this.
import type { Page } from '@playwright/test';

/** How open() watches a page. */
export interface OpenOptions {
  /** The console lines collected with the uncaught exceptions; default ['error']. */
  console?: readonly ('error' | 'warning')[];
  /** Said after the errors when the page does not start (what it needs). */
  hint?: string;
  /** A script run in the page before its own (addInitScript). */
  init?: () => void;
  /** How long the page may take to be ready, in ms; default 60 s. */
  timeout?: number;
}

/** Opens `path` and waits until `ready` (an expression or a function run in the page) is truthy; the errors seen, live. */
export async function open(page: Page, path: string, ready: string | (() => unknown), options: OpenOptions = {}): Promise<string[]> {
  const errors: string[] = [];
  const kinds: readonly string[] = options.console ?? ['error'];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => kinds.includes(m.type()) && errors.push(m.text()));
  if (options.init) await page.addInitScript(options.init);
  await page.goto(path);
  await page.waitForFunction(ready, undefined, { timeout: options.timeout ?? 60_000 }).catch(() => {
    throw new Error(`${path} did not start: ${errors.join('; ')}${options.hint ? ` (${options.hint})` : ''}`);
  });
  return errors;
}
