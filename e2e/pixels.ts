// A PNG's pixels as the page's own image decoder reads them (a screenshot, or a picture an
// example drew into a target), handed to the test as bytes.
import type { Page } from '@playwright/test';

/** The RGBA pixels, rows from the top, of a PNG given as a data URL or as base64. */
export async function pngPixels(page: Page, png: string): Promise<{ width: number; height: number; data: Uint8Array }> {
  const src = png.startsWith('data:') ? png : `data:image/png;base64,${png}`;
  const { width, height, bytes } = await page.evaluate(async (url) => {
    const image = new Image();
    image.src = url;
    await image.decode();
    const g = new OffscreenCanvas(image.width, image.height).getContext('2d')!;
    g.drawImage(image, 0, 0);
    const d = g.getImageData(0, 0, image.width, image.height).data;
    // As base64: a string crosses to the test far faster than an array of numbers.
    let text = '';
    for (let k = 0; k < d.length; k += 0x8000) text += String.fromCharCode(...d.subarray(k, k + 0x8000));
    return { width: image.width, height: image.height, bytes: btoa(text) };
  }, src);
  return { width, height, data: new Uint8Array(Buffer.from(bytes, 'base64')) };
}

/** How many distinct RGB colours `rgba` holds. */
export function distinctColours(rgba: Uint8Array): number {
  const seen = new Set<number>();
  for (let k = 0; k < rgba.length; k += 4) seen.add((rgba[k]! << 16) | (rgba[k + 1]! << 8) | rgba[k + 2]!);
  return seen.size;
}

/** What a page's canvas shows (a screenshot, two frames after it started): its distinct colours, and the share and mean grey of the pixels `drawn` says are not background. */
export async function canvasCoverage(page: Page, drawn: (r: number, g: number, b: number) => boolean): Promise<{ distinct: number; share: number; mean: number }> {
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  await page.waitForTimeout(1000);
  const { data } = await pngPixels(page, (await page.locator('canvas').screenshot()).toString('base64'));
  let n = 0, sum = 0;
  for (let k = 0; k < data.length; k += 4) if (drawn(data[k]!, data[k + 1]!, data[k + 2]!)) (n++, (sum += (data[k]! + data[k + 1]! + data[k + 2]!) / 3));
  return { distinct: distinctColours(data), share: n / (data.length / 4), mean: sum / n };
}
