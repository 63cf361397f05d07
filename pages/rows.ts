// GL reads pictures bottom row first; WebGPU textures, 2D canvases and PNGs top row
// first: the test pages turn one into the other here.

/** The w x h RGBA picture px with its rows in the other order (a new array). */
export function flipRows(px: Uint8Array | Uint8ClampedArray, w: number, h: number): Uint8Array {
  const out = new Uint8Array(px.length), row = 4 * w;
  for (let y = 0; y < h; y++) out.set(px.subarray(y * row, (y + 1) * row), (h - 1 - y) * row);
  return out;
}
