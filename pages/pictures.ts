// How the test pages compare RGBA pictures (8-bit, rows in either order, the same for
// both): channel differences, and a picture's blocks as a mipmap level would hold them.

/** Mean absolute rgb channel difference (0-255) of a and b, and the share of pixels where a channel differs by more than `over`. */
export function channelDifference(a: Uint8Array, b: Uint8Array, over: number): { mean: number; share: number } {
  let sum = 0, n = 0;
  for (let k = 0; k < a.length; k += 4) {
    let most = 0;
    for (let c = 0; c < 3; c++) (sum += Math.abs(a[k + c]! - b[k + c]!)), (most = Math.max(most, Math.abs(a[k + c]! - b[k + c]!)));
    if (most > over) n++;
  }
  return { mean: sum / ((a.length / 4) * 3), share: n / (a.length / 4) };
}

/** The k x k blocks of a w x h picture (w, h multiples of k): each block's mean, and its one texel near the centre (what point sampling the base level would show). */
export function blocks(px: Uint8Array, w: number, h: number, k: number): { means: Uint8Array; centres: Uint8Array } {
  const bw = w / k, bh = h / k, means = new Uint8Array(bw * bh * 4), centres = new Uint8Array(bw * bh * 4);
  for (let y = 0; y < bh; y++) for (let x = 0; x < bw; x++) for (let c = 0; c < 4; c++) {
    let sum = 0;
    for (let j = 0; j < k; j++) for (let i = 0; i < k; i++) sum += px[4 * ((y * k + j) * w + x * k + i) + c]!;
    means[4 * (y * bw + x) + c] = Math.round(sum / (k * k));
    centres[4 * (y * bw + x) + c] = px[4 * ((y * k + k / 2) * w + x * k + k / 2) + c]!;
  }
  return { means, centres };
}
