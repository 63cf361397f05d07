/**
 * A streaming PNG encoder (docs/PLAYGROUND.md, export): rows go in a strip at a time and
 * are deflated as they come (CompressionStream's "deflate" is the zlib stream a PNG's
 * IDAT holds), so an 8192 x 8192 picture never exists uncompressed in one piece. 8-bit
 * RGB from RGBA bytes, or 16-bit grey from the red channel of RGBA floats in [0, 1] (a
 * height map with 65536 levels, not 256); each row with the Sub filter (each byte less
 * the one a pixel to its left).
 */

const CRC_TABLE = /* @__PURE__ */ (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

/** CRC-32 of bytes, as PNG chunks carry it. */
export function crc32(bytes: Uint8Array, crc = 0xffffffff): number {
  for (let k = 0; k < bytes.length; k++) crc = CRC_TABLE[(crc ^ bytes[k]!) & 255]! ^ (crc >>> 8);
  return crc;
}

/** One PNG chunk: length, type, data, CRC of type and data. */
function chunk(type: string, data: Uint8Array): Uint8Array<ArrayBuffer> {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let k = 0; k < 4; k++) out[4 + k] = type.charCodeAt(k);
  out.set(data, 8);
  view.setUint32(8 + data.length, (crc32(out.subarray(4, 8 + data.length)) ^ 0xffffffff) >>> 0);
  return out;
}

/** Pixels filtered between two breaths of the page's thread (docs/PLAYGROUND.md, "A first load that never stalls"). */
const BAND_PIXELS = 2 ** 17;

/** What a PNG holds: 8-bit RGB, or 16-bit grey. */
export type PngFormat = 'rgb8' | 'grey16';

/** A PNG being written: `rows` takes RGBA rows top first, `finish` gives the file. */
export interface PngWriter {
  /** Appends `count` rows of RGBA pixels, top first: bytes for rgb8 (alpha dropped), floats in [0, 1] for grey16 (red kept, clamped). */
  rows(rgba: Uint8Array | Float32Array, count: number): Promise<void>;
  finish(): Promise<Blob>;
  /** Stops: the file is dropped. */
  abort(): void;
}

/** Starts a width x height PNG of `format`; `text` (ASCII) is stored as its Comment. */
export function createPng(width: number, height: number, text: string, format: PngFormat): PngWriter {
  const header = new Uint8Array(13);
  const hv = new DataView(header.buffer);
  hv.setUint32(0, width);
  hv.setUint32(4, height);
  const grey = format === 'grey16';
  // 8 bits RGB or 16 bits grey, deflate, adaptive filters, no interlace.
  header.set(grey ? [16, 0, 0, 0, 0] : [8, 2, 0, 0, 0], 8);
  const comment = new TextEncoder().encode(`Comment\0${text.replace(/[^\x20-\x7e]/g, '?')}`);
  const parts: BlobPart[] = [new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', header), chunk('tEXt', comment)];
  const deflate = new CompressionStream('deflate');
  const writer = deflate.writable.getWriter();
  const reader = deflate.readable.getReader();
  // Compressed bytes become IDAT chunks as they arrive (a PNG may split IDAT anywhere).
  const pump = (async () => {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) return;
      parts.push(chunk('IDAT', value));
    }
  })();
  let written = 0;
  const bpp = grey ? 2 : 3, stride = 1 + bpp * width;
  return {
    async rows(rgba, count) {
      if (written + count > height) throw new RangeError(`the PNG is ${height} rows high: ${written + count} rows were given`);
      // In bands of about BAND_PIXELS, the page's thread let go between them (an 8192-wide strip would hold it for a second).
      const band = Math.max(1, Math.floor(BAND_PIXELS / width));
      for (let r0 = 0; r0 < count; r0 += band) {
        const n = Math.min(band, count - r0);
        const out = new Uint8Array(n * stride);
        for (let r = 0; r < n; r++) {
          const o = r * stride + 1, s = (r0 + r) * 4 * width;
          out[o - 1] = 1; // Sub
          // The row's bytes, then each less the one a pixel to its left (mod 256), right to left.
          for (let x = 0; x < width; x++) {
            if (grey) {
              const v = Math.round(Math.min(1, Math.max(0, rgba[s + 4 * x]!)) * 65535);
              out[o + 2 * x] = v >> 8;
              out[o + 2 * x + 1] = v & 255;
            } else for (let c = 0; c < 3; c++) out[o + 3 * x + c] = rgba[s + 4 * x + c]!;
          }
          for (let k = bpp * width - 1; k >= bpp; k--) out[o + k] = out[o + k]! - out[o + k - bpp]!;
        }
        written += n;
        await writer.write(out);
        await new Promise((r) => setTimeout(r, 0));
      }
    },
    async finish() {
      if (written !== height) throw new RangeError(`the PNG is ${height} rows high: only ${written} were given`);
      await writer.close();
      await pump;
      parts.push(chunk('IEND', new Uint8Array(0)));
      return new Blob(parts, { type: 'image/png' });
    },
    abort() {
      // Aborting the writer errors the stream, so the pump's pending read rejects (with the
      // abort's reason, undefined); nobody awaits the pump after an abort, so it is caught here.
      pump.catch(() => undefined);
      writer.abort().catch(() => undefined);
      reader.cancel().catch(() => undefined);
    },
  };
}
