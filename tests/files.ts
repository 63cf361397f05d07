// Readers of the files the playground writes, for the unit tests and the browser tests
// alike (no test framework here: a bad file throws): PNG (8-bit RGB or 16-bit grey,
// filters None and Sub, every chunk's CRC checked) and stored zip.
import { inflateSync } from 'node:zlib';
import { crc32 } from '../src/playground/png.js';

function check(ok: boolean, what: string): void {
  if (!ok) throw new Error(`bad file: ${what}`);
}

/** A decoded PNG: rgb for 8-bit RGB, grey for 16-bit grey (the other empty), and its tEXt. */
export function decodePng(bytes: Uint8Array): { width: number; height: number; rgb: Uint8Array; grey: Uint16Array; text: string } {
  check([...bytes.subarray(0, 8)].join() === '137,80,78,71,13,10,26,10', 'PNG signature');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  let at = 8, width = 0, height = 0, text = '', bpp = 3;
  const idat: Uint8Array[] = [];
  for (;;) {
    const length = view.getUint32(at), type = String.fromCharCode(...bytes.subarray(at + 4, at + 8));
    const data = bytes.subarray(at + 8, at + 8 + length);
    check(((crc32(bytes.subarray(at + 4, at + 8 + length)) ^ 0xffffffff) >>> 0) === view.getUint32(at + 8 + length), `CRC of ${type}`);
    if (type === 'IHDR') {
      width = view.getUint32(at + 8);
      height = view.getUint32(at + 12);
      const format = [...data.subarray(8)].join();
      check(format === '8,2,0,0,0' || format === '16,0,0,0,0', `IHDR format ${format}`);
      bpp = data[8] === 16 ? 2 : 3;
    } else if (type === 'IDAT') idat.push(data);
    else if (type === 'tEXt') text = new TextDecoder().decode(data);
    at += 12 + length;
    if (type === 'IEND') break;
  }
  check(at === bytes.length, 'bytes after IEND');
  const raw = inflateSync(Buffer.concat(idat));
  const stride = 1 + bpp * width;
  check(raw.length === stride * height, 'IDAT size');
  const bytes8 = new Uint8Array(bpp * width * height);
  for (let y = 0; y < height; y++) {
    const f = raw[y * stride]!;
    check(f === 0 || f === 1, `filter ${f}`);
    for (let k = 0; k < bpp * width; k++) {
      const v = raw[y * stride + 1 + k]!;
      bytes8[y * bpp * width + k] = f === 1 && k >= bpp ? (v + bytes8[y * bpp * width + k - bpp]!) & 255 : v;
    }
  }
  const grey = bpp === 2 ? Uint16Array.from({ length: width * height }, (_, p) => (bytes8[2 * p]! << 8) | bytes8[2 * p + 1]!) : new Uint16Array(0);
  return { width, height, rgb: bpp === 3 ? bytes8 : new Uint8Array(0), grey, text };
}

/** The files of a stored zip, read by its central directory, each local header checked against it. */
export function unzip(bytes: Uint8Array): { name: string; data: Uint8Array; crc: number }[] {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  const end = bytes.length - 22;
  check(v.getUint32(end, true) === 0x06054b50, 'end of central directory');
  const count = v.getUint16(end + 10, true), size = v.getUint32(end + 12, true), start = v.getUint32(end + 16, true);
  check(start + size === end, 'central directory size');
  const out = [];
  for (let k = 0, at = start; k < count; k++) {
    check(v.getUint32(at, true) === 0x02014b50, 'central header');
    const method = v.getUint16(at + 10, true), crc = v.getUint32(at + 16, true), length = v.getUint32(at + 20, true);
    const n = v.getUint16(at + 28, true), local = v.getUint32(at + 42, true);
    const name = new TextDecoder().decode(bytes.subarray(at + 46, at + 46 + n));
    check(method === 0, `${name} stored`);
    check(v.getUint32(local, true) === 0x04034b50 && v.getUint32(local + 14, true) === crc, `${name} local header`);
    const data = bytes.subarray(local + 30 + n, local + 30 + n + length);
    check(((crc32(data) ^ 0xffffffff) >>> 0) === crc, `${name} CRC`);
    out.push({ name, data, crc });
    at += 46 + n;
  }
  return out;
}
