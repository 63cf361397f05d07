/**
 * Exports of the view (docs/PLAYGROUND.md): a PNG of any size up to 8192 x 8192 drawn in
 * tiles by a renderer of its own (`renderTile`: every pixel equals the one a canvas that
 * big would show), and an SVG of the bricks in view from the core (`bricksIn`). Both
 * report progress and stop when their signal aborts.
 */
import { type Shading } from '../core/shading.js';
import { type Wall } from '../core/wall.js';
import { checkInteger } from '../core/check.js';
import { createWallRenderer, programKeyOf, type Camera, type WallRendererOptions } from '../render/renderer.js';
import type { ProgramKey } from '../render/programs.js';
import { readPixelsAsync } from '../render/readback.js';
import { createPng, type PngFormat } from './png.js';
import { brickTone, hexOf, type Rect } from './view.js';

/** Largest side of an exported PNG. */
export const EXPORT_MAX = 8192;
/** Side of the tiles a PNG is drawn in (each read back without holding the page's thread). */
export const TILE = 512;
/** Most cells an SVG export covers (bricksIn's limit): a brick per cell at most. */
export const SVG_CELLS = 2 ** 20;

/** Progress in [0, 1]. */
export type Progress = (done: number) => void;

const aborted = (signal: AbortSignal) => {
  if (signal.aborted) throw new DOMException('the export was cancelled', 'AbortError');
};
/** Lets the page paint (the progress bar) and take a click (cancel) between tiles. */
const breathe = () => new Promise<void>((r) => setTimeout(r, 0));

/** How a picture is written: 8-bit RGB, or 16-bit grey (read back as floats); green inverted (a DirectX normal map). */
export interface PictureFormat {
  format: PngFormat;
  invertGreen: boolean;
}
/** 8-bit RGB as drawn: the view, the albedo, the roughness, an OpenGL normal map. */
export const RGB8: PictureFormat = { format: 'rgb8', invertGreen: false };

/** Compiles a program off the page's thread first (workers.ts, createShaderWarmer). */
export type Warm = (key: ProgramKey) => Promise<void>;

/**
 * A width x height PNG of what `options` and `camera` show (camera.scale in pixels of
 * the picture per cell), drawn in tiles and read back strip by strip; its program is
 * compiled by `warm` first.
 */
export async function exportPng(options: WallRendererOptions, camera: Camera, width: number, height: number, text: string, progress: Progress, signal: AbortSignal, picture: PictureFormat, warm: Warm): Promise<Blob> {
  checkInteger('export width', width, 1, EXPORT_MAX);
  checkInteger('export height', height, 1, EXPORT_MAX);
  const floats = picture.format === 'grey16';
  await warm(programKeyOf(options));
  aborted(signal);
  const canvas = document.createElement('canvas');
  canvas.width = Math.min(TILE, width);
  canvas.height = Math.min(TILE, height);
  const renderer = createWallRenderer(canvas, options);
  const gl = canvas.getContext('webgl2')!;
  const png = createPng(width, height, text, picture.format);
  try {
    let tile: Uint8Array | Float32Array = new Uint8Array(canvas.width * canvas.height * 4);
    const tiles = Math.ceil(width / canvas.width) * Math.ceil(height / canvas.height);
    let done = 0;
    for (let y = 0; y < height; y += canvas.height) {
      const rows = Math.min(canvas.height, height - y);
      const strip = floats ? new Float32Array(rows * width * 4) : new Uint8Array(rows * width * 4);
      for (let x = 0; x < width; x += canvas.width) {
        aborted(signal);
        if (floats) tile = await renderer.renderTileFloatAsync(camera, { width, height, x, y });
        else {
          renderer.renderTile(camera, { width, height, x, y });
          await readPixelsAsync(gl, tile as Uint8Array<ArrayBuffer>, canvas.width, canvas.height);
        }
        if (renderer.contextLost) throw new Error('the WebGL context was lost during the export: try again');
        // A DirectX normal map: +y down the picture, so its green is the OpenGL one inverted.
        if (picture.invertGreen) for (let k = 1; k < tile.length; k += 4) tile[k] = 255 - tile[k]!;
        // GL rows go bottom first; the tile's top row is the strip's first.
        const cols = Math.min(canvas.width, width - x);
        for (let r = 0; r < rows; r++) {
          const from = (canvas.height - 1 - r) * canvas.width * 4;
          strip.set(tile.subarray(from, from + cols * 4), (r * width + x) * 4);
        }
        progress(++done / tiles);
        await breathe();
      }
      await png.rows(strip, rows);
    }
    return await png.finish();
  } catch (e) {
    png.abort();
    throw e;
  } finally {
    renderer.dispose();
  }
}

/** A file of a material set. */
export interface NamedBlob {
  name: string;
  blob: Blob;
}

/** The maps of a material set, in the order they are made: what each is, and how it is written. */
const MAPS = [
  { view: 'albedo', what: 'albedo (no lighting)', picture: RGB8 },
  { view: 'normal', what: 'normal map', picture: RGB8 },
  { view: 'roughness', what: 'roughness', picture: RGB8 },
  { view: 'height', what: 'height, 16-bit', picture: { format: 'grey16', invertGreen: false } },
] as const satisfies readonly { view: string; what: string; picture: PictureFormat }[];

/**
 * The four maps a PBR material takes, of the same picture: albedo, normal (OpenGL: +y up,
 * or DirectX: +y down, named in the file's name and comment), roughness, and height as
 * 16-bit grey. `stem` starts each file's name; `text` goes in each file's comment, with
 * what the map is.
 */
export async function exportMaterialSet(options: WallRendererOptions, camera: Camera, width: number, height: number, stem: string, text: string, normal: 'opengl' | 'directx', progress: Progress, signal: AbortSignal, warm: Warm): Promise<NamedBlob[]> {
  const files: NamedBlob[] = [];
  for (const [k, m] of MAPS.entries()) {
    const isNormal = m.view === 'normal';
    const picture = isNormal ? { ...m.picture, invertGreen: normal === 'directx' } : m.picture;
    const label = isNormal ? `${m.what}, ${normal === 'directx' ? 'DirectX (+y down)' : 'OpenGL (+y up)'}` : m.what;
    const blob = await exportPng({ ...options, view: m.view }, camera, width, height, `${label}; ${text}`, (d) => progress((k + d) / MAPS.length), signal, picture, warm);
    const name = `${stem}-${m.view === 'height' ? 'height16' : isNormal ? `normal-${normal}` : m.view}-${width}x${height}.png`;
    files.push({ name, blob });
  }
  return files;
}

/** Shortest text of a coordinate in an SVG (1e-9 cell: far below any print). */
const num = (v: number) => String(Math.round(v * 1e9) / 1e9);

/** Largest cell height an SVG export is drawn at, in millimetres. */
export const CELL_MM_MAX = 10000;

/**
 * An SVG of the bricks meeting `rect` (cells), each clipped to it, at its real size:
 * `cellMm` millimetres per cell height (width and height in mm; 1 unit = 1 cell height,
 * x scaled by the cell aspect, y up the page). The view is filled with the look's mortar
 * colour, and each stone is drawn in its tone inset by half the look's joint width on its
 * own sides (not where the view cuts it), so the joints show at the look's width and
 * colour; `data-brick` holds the brick's clipped rectangle, which tile the view exactly.
 * A wall laid around openings: each hole is cut out of the mortar (even-odd), so the
 * page shows through, and listed in `data-hole`; a fill is mortar, drawn as such.
 */
export async function exportSvg(wall: Wall, shading: Shading, rect: Rect, text: string, cellMm: number, progress: Progress, signal: AbortSignal): Promise<Blob> {
  const cells = Math.ceil(rect.x1 - rect.x0) * Math.ceil(rect.y1 - rect.y0);
  if (cells > SVG_CELLS) throw new RangeError(`the view spans ${cells} cells; an SVG export takes at most ${SVG_CELLS}: zoom in`);
  if (!(typeof cellMm === 'number' && cellMm > 0 && cellMm <= CELL_MM_MAX)) throw new RangeError(`cell size must be a number of millimetres in (0, ${CELL_MM_MAX}], got ${cellMm}`);
  const a = shading.aspect, half = shading.mortarWidth / 2;
  const [vx, vy, vw, vh] = [rect.x0 * a, -rect.y1, (rect.x1 - rect.x0) * a, rect.y1 - rect.y0];
  const parts: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${num(vw * cellMm)}mm" height="${num(vh * cellMm)}mm" viewBox="${num(vx)} ${num(vy)} ${num(vw)} ${num(vh)}">\n`,
    `<desc>${text.replace(/[<>&]/g, (c) => `&#${c.charCodeAt(0)};`)}; ${num(cellMm)} mm per cell</desc>\n`,
  ];
  const stones: string[] = [], holes: string[] = [];
  // Bands of rows, so that progress shows and cancel works on big views.
  const band = Math.max(1, Math.floor(SVG_CELLS / 16 / Math.max(1, Math.ceil(rect.x1 - rect.x0))));
  // A brick is its id, a piece of a cut stone its piece too, an opening's part its opening.
  const seen = new Set<string>();
  for (let y = rect.y0; y < rect.y1; y += band) {
    aborted(signal);
    const y1 = Math.min(rect.y1, y + band);
    for (const b of wall.bricksIn(rect.x0, y, rect.x1, y1)) {
      const key = `${b.id}/${b.piece}/${b.opening}`;
      if (seen.has(key)) continue;
      seen.add(key);
      const x0 = Math.max(b.x0, rect.x0), x1 = Math.min(b.x1, rect.x1), y0 = Math.max(b.y0, rect.y0), top = Math.min(b.y1, rect.y1);
      const clipped = `${num(x0 * a)} ${num(-top)} ${num((x1 - x0) * a)} ${num(top - y0)}`;
      if (b.kind === 'hole') {
        holes.push(`M${num(x0 * a)} ${num(-top)}h${num((x1 - x0) * a)}v${num(top - y0)}h${num(-(x1 - x0) * a)}z`);
        continue;
      }
      if (b.kind === 'fill') {
        stones.push(`<rect x="${num(x0 * a)}" y="${num(-top)}" width="${num((x1 - x0) * a)}" height="${num(top - y0)}" fill="${hexOf(shading.mortarColor)}" data-fill="${b.opening}" data-brick="${clipped}"/>\n`);
        continue;
      }
      // Half the joint off each side that is the brick's own (a cut side has no joint).
      const l = x0 * a + (b.x0 >= rect.x0 ? half : 0), r = x1 * a - (b.x1 <= rect.x1 ? half : 0);
      const t = -top + (b.y1 <= rect.y1 ? half : 0), u = -y0 - (b.y0 >= rect.y0 ? half : 0);
      if (r <= l || u <= t) continue;
      stones.push(`<rect x="${num(l)}" y="${num(t)}" width="${num(r - l)}" height="${num(u - t)}" fill="${hexOf(brickTone(b.random, shading))}" data-i="${b.i}" data-j="${b.j}"${b.opening >= 0 ? ` data-opening="${b.opening}"` : ''} data-brick="${clipped}"/>\n`);
    }
    progress((y1 - rect.y0) / (rect.y1 - rect.y0));
    await breathe();
  }
  const view = `M${num(vx)} ${num(vy)}h${num(vw)}v${num(vh)}h${num(-vw)}z`;
  parts.push(`<path id="mortar" fill-rule="evenodd" d="${view}${holes.join('')}" fill="${hexOf(shading.mortarColor)}"${holes.length ? ` data-holes="${holes.length}"` : ''}/>\n<g id="stones">\n`, ...stones, '</g>\n</svg>\n');
  return new Blob(parts, { type: 'image/svg+xml' });
}
