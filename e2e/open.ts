// Opens a test page and waits for its harness, collecting the page's errors (uncaught
// exceptions and console.error lines) for the test to check at its end.
import type { Page } from '@playwright/test';

export async function open(page: Page, path: string, ready: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(path);
  await page.waitForFunction(ready, undefined, { timeout: 60_000 }).catch(() => {
    throw new Error(`${path} did not start: ${errors.join('; ')}`);
  });
  return errors;
}
