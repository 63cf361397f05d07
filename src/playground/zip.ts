/**
 * A zip archive of files stored as they are (no compression: PNGs are compressed
 * already), for the material set in one download (docs/PLAYGROUND.md, export). The
 * format: a local header and the bytes of each file, then the central directory and its
 * end record (PKWARE APPNOTE 4.3); names in UTF-8 (flag bit 11), sizes under 4 GiB.
 */
import { crc32 } from './png.js';

/** One file of an archive: its name (no folders needed) and its bytes. */
export interface ZipEntry {
  name: string;
  bytes: Uint8Array<ArrayBuffer>;
}

/** The archive of `files`, stored; `date` is written as each file's time. */
export function zip(files: readonly ZipEntry[], date: Date): Blob {
  const dosTime = (date.getHours() << 11) | (date.getMinutes() << 5) | (date.getSeconds() >> 1);
  const dosDate = ((Math.max(1980, date.getFullYear()) - 1980) << 9) | ((date.getMonth() + 1) << 5) | date.getDate();
  const parts: Uint8Array<ArrayBuffer>[] = [], central: Uint8Array<ArrayBuffer>[] = [];
  let offset = 0;
  for (const f of files) {
    if (f.bytes.length >= 2 ** 32) throw new RangeError(`zip: ${f.name} is ${f.bytes.length} bytes; a stored entry takes under 4 GiB`);
    const name = new TextEncoder().encode(f.name);
    const crc = (crc32(f.bytes) ^ 0xffffffff) >>> 0;
    // The fields a local header and a central one share: version, flags, method, time, date, CRC, sizes, name length.
    const common = (v: DataView, at: number) => {
      v.setUint16(at, 20, true);
      v.setUint16(at + 2, 0x0800, true);
      v.setUint16(at + 4, 0, true);
      v.setUint16(at + 6, dosTime, true);
      v.setUint16(at + 8, dosDate, true);
      v.setUint32(at + 10, crc, true);
      v.setUint32(at + 14, f.bytes.length, true);
      v.setUint32(at + 18, f.bytes.length, true);
      v.setUint16(at + 22, name.length, true);
    };
    const local = new Uint8Array(30 + name.length), lv = new DataView(local.buffer);
    lv.setUint32(0, 0x04034b50, true);
    common(lv, 4);
    local.set(name, 30);
    const entry = new Uint8Array(46 + name.length), cv = new DataView(entry.buffer);
    cv.setUint32(0, 0x02014b50, true);
    cv.setUint16(4, 20, true);
    common(cv, 6);
    cv.setUint32(42, offset, true);
    entry.set(name, 46);
    parts.push(local, f.bytes);
    central.push(entry);
    offset += local.length + f.bytes.length;
  }
  const size = central.reduce((n, e) => n + e.length, 0);
  const end = new Uint8Array(22), ev = new DataView(end.buffer);
  ev.setUint32(0, 0x06054b50, true);
  ev.setUint16(8, files.length, true);
  ev.setUint16(10, files.length, true);
  ev.setUint32(12, size, true);
  ev.setUint32(16, offset, true);
  return new Blob([...parts, ...central, end], { type: 'application/zip' });
}
