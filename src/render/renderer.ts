/**
 * WebGL2 renderer of the wall (twgl.js): one full-screen triangle running
 * shaders/view.glsl. It owns the GL state, so it is the one class of the project.
 * Every input is checked as the core checks it, and no twgl or GL error reaches a
 * caller unwrapped: a context lost at any moment (before its event arrives included)
 * defers the work until the context is restored.
 */
import * as twgl from 'twgl.js';
import { COORD_LIMIT, wallOptions, type Wall } from '../core/wall.js';
import { openingsOption, type Laid } from '../library/openings.js';
import type { OpeningsTable } from '../core/table.js';
import { checkBelow, checkBoolean, checkInteger, checkOptions, checkUnitArray, formatValue } from '../core/check.js';
import { packShading, presets, shadingOption, type PresetName, type Shading, type ShadingChanges } from '../core/shading.js';
import { bare, compileProgram, viewFragment, type ProgramKey } from './programs.js';
import { readPixelsAsync } from './readback.js';
import type { Period } from '../tileable/period.js';
import { tileableOption } from '../tileable/option.js';
import { compiledFor, wallParams } from '../library/settings.js';
import { VIEWS, type WallView } from '../library/views.js';

export { VIEWS, type WallView };

/** What to draw; every field optional (left out or undefined: its default, or in `set` its current value). */
export interface WallRendererOptions {
  seed?: number | undefined;
  colors?: number | undefined;
  maxLine?: number | undefined;
  view?: WallView | undefined;
  /** Samples per pixel, an integer in [1, 32] (the paper's Table 1); default 1. */
  samples?: number | undefined;
  /**
   * Filter the look over each pixel (each sample's share of it): mortar as coverage,
   * details faded as they pass the pixel, bricks near a pixel drawn as their mean
   * (docs/SHADING.md); default true. false point-samples it, for comparison.
   */
  antialias?: boolean | undefined;
  /**
   * The look (core/shading.ts): a preset's name, or Shading fields that replace the
   * current ones (default: presets.castle); RangeError naming a bad field.
   */
  shading?: PresetName | ShadingChanges | undefined;
  /**
   * A picture for the bricks' tones: each brick takes the colour under its centre, the
   * map repeating every `cells` cells (an integer in [1, 4096]); null: the palette.
   */
  toneMap?: { image: TexImageSource; cells: number } | null | undefined;
  /** A picture for the dabs of the rock material: its red channel over each dab's square (keep its border black); null: the procedural dab. */
  stampMap?: TexImageSource | null | undefined;
  /**
   * Draw the tileable wall (createTileableWall) of this period in cells, with the seed,
   * colors and maxLine in force, so that a picture of a whole number of periods tiles
   * seamlessly; or a wall createTileableWall already built with those options (no
   * second build); null: the procedural wall (the default).
   */
  tileable?: { width: number; height: number } | Period | null | undefined;
  /**
   * The share of each side of the drawing buffer that `render` draws, in
   * [RESOLUTION_MIN, 1] (default 1): below 1 it draws that many pixels into a buffer of its
   * own and stretches them over the canvas, nearest pixel, so a slow GPU answers a moving
   * camera or slider (the playground's preview) without resizing the canvas, which would
   * wait for the frame before. Each drawn pixel equals the one a canvas that small shows.
   * `renderTile` always draws every pixel.
   */
  resolution?: number | undefined;
  /**
   * Draw a wall laid around openings (docs/OPENINGS.md): `createWall({ seed, colors,
   * maxLine, openings })` with the options in force, every brick the core's piece
   * there, the holes in `holeColor`; null: none (the default). With `tileable`, the wall
   * createTileableWall laid around openings with that period, which repeat with it.
   */
  openings?: Wall | null | undefined;
  /** What an opening's hole shows, [r, g, b, a] in [0, 1]; default [0, 0, 0, 0]: transparent, the page behind shows through. */
  holeColor?: readonly [number, number, number, number] | undefined;
}

/**
 * Which part of the plane to show: the cell coordinates at the canvas centre, finite
 * with |x|, |y| < 2^23, and pixels per cell (canvas pixels), in [SCALE_MIN, SCALE_MAX].
 */
export interface Camera {
  x: number;
  y: number;
  scale: number;
}

/**
 * Pixels per cell, at least: a canvas of MAX_CANVAS pixels centred anywhere in the
 * domain then spans less than 2^24 cells from 0, where float32 cell indices and the
 * hash stay exact (docs/PRECISION.md). Below one pixel per cell bricks alias anyway.
 */
export const SCALE_MIN = 1 / 256;
/** Pixels per cell, at most: a pixel stays 128 float32 ulps wide or more in `local` (|local| < 2). */
export const SCALE_MAX = 65536;
/** Largest canvas side `resize` takes, in pixels. */
export const MAX_CANVAS = 16384;

const OPTIONS = ['seed', 'colors', 'maxLine', 'view', 'samples', 'antialias', 'shading', 'toneMap', 'stampMap', 'tileable', 'resolution', 'openings', 'holeColor'] as const;
/** Smallest `resolution`: one pixel drawn per 16 x 16. */
export const RESOLUTION_MIN = 1 / 16;
const CAMERA = ['x', 'y', 'scale'] as const;
const TILE = ['width', 'height', 'x', 'y'] as const;
/** Largest picture side renderTile takes: pixel indices stay exact float32 integers. */
const TILE_MAX = 2 ** 24;

/** Which part of a bigger picture `renderTile` draws: the picture's size and the tile's top-left pixel. */
export interface PictureTile {
  width: number;
  height: number;
  x: number;
  y: number;
}

interface Settings {
  seed: number;
  colors: number;
  maxLine: number;
  view: WallView;
  samples: number;
  antialias: boolean;
  shading: Shading;
  toneMap: { image: TexImageSource; cells: number } | null;
  stampMap: TexImageSource | null;
  tileable: Period | null;
  resolution: number;
  /** The wall laid around the openings (seed, colors and maxLine those in force), and its table; null: none. */
  openings: Laid | null;
  holeColor: readonly [number, number, number, number];
}

/** A framebuffer of the renderer's own and its colour texture. */
interface Target {
  framebuffer: WebGLFramebuffer;
  texture: WebGLTexture;
  width: number;
  height: number;
}

/** What a program is specialised on: the view, dapping kind, samples, shading features and maps. */
function programOf(s: Settings): ProgramKey {
  return { view: VIEWS.indexOf(s.view), ...compiledFor(s), toneMap: s.toneMap !== null, stampMap: s.stampMap !== null, edgeMap: s.tileable !== null, openingProbes: s.openings?.table.probes ?? 0 };
}
function programKey(s: Settings): string {
  const k = programOf(s);
  return `${k.view}/${k.dappingKind}/${k.samples}/${k.antialias === false ? 0 : 1}/${k.features}/${+!!k.toneMap}${+!!k.stampMap}${+!!k.edgeMap}/${k.openingProbes}`;
}

/** What a renderer draws before its options change it. */
const DEFAULT_SETTINGS: Settings = { seed: 0, colors: 4, maxLine: 2, view: 'shaded', samples: 1, antialias: true, shading: presets.castle, toneMap: null, stampMap: null, tileable: null, resolution: 1, openings: null, holeColor: [0, 0, 0, 0] };

/**
 * The program a new renderer given `options` draws with, as plain data (viewFragment gives
 * its source), for a worker to compile first: the page's own link then comes from the GPU
 * process's program cache (docs/PLAYGROUND.md). Throws as createWallRenderer does.
 */
export const programKeyOf = (options: WallRendererOptions): ProgramKey => programOf(settle('createWallRenderer', DEFAULT_SETTINGS, options)[0]);

/** `base` changed by the fields of `options` that are not undefined, and the fields given; throws RangeError (naming the option) on bad input. */
function settle(what: string, base: Settings, options: WallRendererOptions | undefined): [Settings, Partial<WallRendererOptions>] {
  const o = checkOptions(what, options, OPTIONS);
  const pick = <K extends keyof Settings>(k: K): Settings[K] => (o[k] === undefined ? base[k] : (o[k] as Settings[K]));
  const wall = wallOptions({ seed: pick('seed'), colors: pick('colors'), maxLine: pick('maxLine') });
  const view = pick('view');
  if (!VIEWS.includes(view)) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${formatValue(view)}`);
  const samples = checkInteger('samples', pick('samples'), 1, 32);
  const antialias = checkBoolean('antialias', pick('antialias'), undefined);
  const toneMap = o.toneMap === undefined ? base.toneMap : o.toneMap === null ? null : checkToneMap(o.toneMap);
  const stampMap = o.stampMap === undefined ? base.stampMap : o.stampMap === null ? null : checkImage('stampMap', o.stampMap);
  const resolution = pick('resolution');
  if (!(typeof resolution === 'number' && resolution >= RESOLUTION_MIN && resolution <= 1)) throw new RangeError(`resolution must be a number in [${RESOLUTION_MIN}, 1], got ${formatValue(resolution)}`);
  const tileable = tileableOption(o.tileable, base.tileable, wall, 'the renderer');
  const holeColor = o.holeColor === undefined ? base.holeColor : (Object.freeze(checkUnitArray('holeColor', o.holeColor, 4, '[r, g, b, a], four numbers in [0, 1]')) as unknown as Settings['holeColor']);
  return [{ ...wall, view, samples, antialias, shading: shadingOption(o.shading, base.shading), toneMap, stampMap, tileable, resolution, openings: openingsOption(o.openings === undefined ? (base.openings?.wall ?? null) : o.openings, base.openings, wall, tileable, 'the renderer'), holeColor }, o];
}

/** `image` when it is something WebGL can upload (an image, a canvas, a bitmap, image data or a video frame). */
function checkImage(name: string, image: unknown): TexImageSource {
  const ok = ['ImageBitmap', 'ImageData', 'HTMLImageElement', 'HTMLCanvasElement', 'HTMLVideoElement', 'OffscreenCanvas', 'VideoFrame'].some((t) => {
    const type = (globalThis as Record<string, unknown>)[t];
    try {
      return typeof type === 'function' && image instanceof (type as new () => object);
    } catch {
      return false; // a revoked Proxy
    }
  });
  if (!ok) throw new RangeError(`${name} must be an image, canvas, ImageBitmap, ImageData or video frame, or null, got ${formatValue(image)}`);
  const w = (image as { width: number }).width, h = (image as { height: number }).height;
  if (!(w > 0 && h > 0)) throw new RangeError(`${name} has no pixels (${w} x ${h}): wait for the image to load`);
  return image as TexImageSource;
}

function checkToneMap(m: unknown): { image: TexImageSource; cells: number } {
  const o = checkOptions('toneMap', m as { image: TexImageSource; cells: number }, ['image', 'cells'], 'a { image, cells } object or null');
  return { image: checkImage('toneMap.image', o.image), cells: checkInteger('toneMap.cells', o.cells, 1, 4096) };
}


/**
 * `camera` checked field by field (RangeError naming the field), for cells `aspect`
 * heights wide (the shading's aspect: the scale across a cell must be in range too);
 * the renderer and the element share it.
 */
export function checkCamera(camera: Camera, aspect = 1): Camera {
  const c = checkOptions('render', camera, CAMERA, 'a camera { x, y, scale }');
  const x = checkBelow('x', c.x, COORD_LIMIT), y = checkBelow('y', c.y, COORD_LIMIT);
  const scale = c.scale;
  if (typeof scale !== 'number' || !(scale >= SCALE_MIN && scale <= SCALE_MAX)) {
    throw new RangeError(`scale must be a number of pixels per cell in [1/256, 65536], got ${formatValue(scale)}`);
  }
  const across = scale * aspect;
  if (!(across >= SCALE_MIN && across <= SCALE_MAX)) {
    throw new RangeError(`scale x shading.aspect (pixels per cell width) must be in [1/256, 65536], got ${across} (scale ${scale}, aspect ${aspect})`);
  }
  return { x, y, scale };
}

/** Renders a wall on a canvas with WebGL2. */
export class WallRenderer {
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  private gl: WebGL2RenderingContext;
  /** One program per (view, dapping kind, samples), compiled on first use. */
  private programs = new Map<string, twgl.ProgramInfo>();
  private program: twgl.ProgramInfo | null = null;
  private vao: WebGLVertexArrayObject | null = null;
  private settings: Settings = DEFAULT_SETTINGS;
  /** Buffers of its own: 'rgba8' for a reduced `resolution`, 'float' for renderTileFloat; made on first use at the size drawn. */
  private targets = new Map<'rgba8' | 'float', Target>();
  /** The uploaded maps, by the source they were made from. */
  private maps = new Map<TexImageSource, WebGLTexture>();
  /** The edge map of the tileable wall drawn, and the wall it was made from. */
  private edges: { wall: Period; texture: WebGLTexture } | null = null;
  /** The openings' table uploaded, and the table it was made from. */
  private laid: { table: OpeningsTable; texture: WebGLTexture } | null = null;
  private camera: Camera = { x: 0, y: 0, scale: 32 };
  private lost = false;
  private disposed = false;
  private readonly onLost = (e: Event) => {
    e.preventDefault();
    this.lost = true;
    this.programs.clear();
    this.maps.clear();
    this.edges = null;
    this.laid = null;
    this.targets.clear();
    this.program = null;
    this.vao = null;
  };
  private readonly onRestored = () => {
    this.lost = false;
    this.build();
    this.render(this.camera);
  };

  /**
   * Takes the canvas's WebGL2 context (a page's canvas, or an OffscreenCanvas, in a worker
   * too); throws when WebGL2 is missing or lost, on bad options, or when the shader fails
   * to compile.
   */
  constructor(canvas: HTMLCanvasElement | OffscreenCanvas, options?: WallRendererOptions) {
    [this.settings] = settle('createWallRenderer', this.settings, options);
    const kinds = ['HTMLCanvasElement', 'OffscreenCanvas'].map((k) => (globalThis as Record<string, unknown>)[k]).filter((k): k is new () => object => typeof k === 'function');
    let isCanvas = false;
    try {
      isCanvas = kinds.some((k) => canvas instanceof k);
    } catch {
      // A revoked Proxy: no canvas.
    }
    if (!isCanvas) throw new TypeError(`createWallRenderer takes a canvas (an HTMLCanvasElement or an OffscreenCanvas), got ${formatValue(canvas)}`);
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true }) as WebGL2RenderingContext | null;
    if (!gl) throw new Error('WebGL2 is not available in this browser: the wall renderer needs it');
    if (gl.isContextLost()) {
      throw new Error("the canvas's WebGL2 context is lost (a disposed renderer releases it for good): give the renderer a new canvas");
    }
    this.canvas = canvas;
    this.gl = gl;
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
    this.build();
  }

  /** True while the context is lost (rendering is deferred until it is restored). */
  get contextLost(): boolean {
    return this.lost || this.gl.isContextLost();
  }

  private alive(what: string): void {
    if (this.disposed) throw new Error(`WallRenderer.${what}: the renderer was disposed; create a new one, on a new canvas`);
  }

  private build(): void {
    if (this.contextLost) return;
    this.vao = this.gl.createVertexArray();
    this.program = this.programFor(this.settings);
  }

  /**
   * The program of a view, dapping kind, sample count and set of shading features,
   * specialised so that no other path runs; null when the context is lost meanwhile
   * (the work waits for a restore).
   */
  private programFor(s: Settings): twgl.ProgramInfo | null {
    const key = programKey(s);
    let program = this.programs.get(key);
    if (!program) {
      try {
        program = compileProgram(this.gl, viewFragment(programOf(s)));
      } catch (e) {
        if (this.contextLost) return null;
        throw e;
      }
      this.programs.set(key, program);
    }
    return program;
  }

  /**
   * True when `set(options)` would draw with a program already compiled, false when it
   * would compile one first (a wait of up to seconds on a slow GPU, the page's thread
   * held: a caller can say so on screen before). Throws as `set` does on bad options.
   */
  compiled(options: WallRendererOptions): boolean {
    this.alive('compiled');
    const [next] = settle('compiled', this.settings, options);
    return this.contextLost || this.programs.has(programKey(next));
  }

  /**
   * Changes what is drawn; throws RangeError (nothing changed) on bad options. A map given
   * again (the same canvas, repainted) is uploaded again.
   */
  set(options: WallRendererOptions): void {
    this.alive('set');
    const [next, given] = settle('set', this.settings, options);
    // Compile first: a shader that fails leaves the renderer as it was.
    const program = this.contextLost ? null : this.programFor(next);
    this.settings = next;
    if (program) this.program = program;
    // Maps no longer used are freed (uploaded again if set again), and maps given now
    // are uploaded afresh: their pixels may have changed.
    if (this.edges && next.tileable !== this.edges.wall) {
      if (!this.contextLost) this.gl.deleteTexture(this.edges.texture);
      this.edges = null;
    }
    if (this.laid && next.openings?.table !== this.laid.table) {
      if (!this.contextLost) this.gl.deleteTexture(this.laid.texture);
      this.laid = null;
    }
    const fresh = [given.toneMap ? next.toneMap?.image : undefined, given.stampMap ? next.stampMap : undefined];
    for (const [source, texture] of this.maps) {
      if ((source !== next.toneMap?.image && source !== next.stampMap) || fresh.includes(source)) {
        if (!this.contextLost) this.gl.deleteTexture(texture);
        this.maps.delete(source);
      }
    }
  }

  /** The edge map of a tileable wall: 3 RGBA8UI texels per block (its 12 slots), uploaded on first use. */
  private edgeMap(wall: Period): WebGLTexture {
    if (this.edges?.wall !== wall) {
      const gl = this.gl;
      if (this.edges) gl.deleteTexture(this.edges.texture);
      if (this.laid) gl.deleteTexture(this.laid.texture);
      const texture = twgl.createTexture(gl, bare({
        src: Uint8Array.from(wall.blocks), width: 3 * (wall.width / 2), height: wall.height / 2,
        internalFormat: gl.RGBA8UI, format: gl.RGBA_INTEGER, type: gl.UNSIGNED_BYTE, min: gl.NEAREST, mag: gl.NEAREST, wrap: gl.CLAMP_TO_EDGE, auto: false, flipY: 0,
      }));
      this.edges = { wall, texture };
    }
    return this.edges.texture;
  }

  /** The openings' table: RGBA32F texels read by texelFetch, uploaded on first use. */
  private openingsMap(table: OpeningsTable): WebGLTexture {
    if (this.laid?.table !== table) {
      const gl = this.gl;
      if (this.laid) gl.deleteTexture(this.laid.texture);
      const texture = twgl.createTexture(gl, bare({
        src: table.data, width: table.width, height: table.height,
        internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, min: gl.NEAREST, mag: gl.NEAREST, wrap: gl.CLAMP_TO_EDGE, auto: false, flipY: 0,
      }));
      this.laid = { table, texture };
    }
    return this.laid.texture;
  }

  /** The texture of a map, uploaded on first use (again after a context loss). */
  private map(source: TexImageSource, wrap: number): WebGLTexture {
    let t = this.maps.get(source);
    if (!t) {
      const gl = this.gl;
      t = twgl.createTexture(gl, bare({ src: source as TexImageSource & HTMLImageElement, wrap, min: gl.LINEAR, mag: gl.LINEAR, auto: false, flipY: 1 }));
      this.maps.set(source, t);
    }
    return t;
  }

  /** Sets the canvas size in pixels: integers in [1, MAX_CANVAS]. */
  resize(width: number, height: number): void {
    this.alive('resize');
    const w = checkInteger('width', width, 1, MAX_CANVAS), h = checkInteger('height', height, 1, MAX_CANVAS);
    this.canvas.width = w;
    this.canvas.height = h;
  }

  /**
   * Draws the wall for `camera` (default: the last one); deferred while the context is
   * lost. Where the browser gives a drawing buffer smaller than the canvas, it draws the
   * same view at the buffer's size, so nothing shifts or stretches. The camera's centre
   * is the pixel corner floor(width / 2), floor(height / 2) from the bottom-left.
   */
  render(camera: Camera = this.camera): void {
    this.alive('render');
    const gl = this.gl;
    const width = gl.drawingBufferWidth, height = gl.drawingBufferHeight, r = this.settings.resolution;
    if (r === 1 || this.contextLost) return this.draw(camera, width, height, 0, 0, width, height);
    const w = Math.max(1, Math.round(width * r)), h = Math.max(1, Math.round(height * r));
    const low = this.target('rgba8', w, h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, low.framebuffer);
    try {
      this.draw(camera, w, h, 0, 0, w, h);
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, low.framebuffer);
    gl.blitFramebuffer(0, 0, w, h, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
  }

  /** A w x h buffer of its own (RGBA8 as the canvas, or RGBA32F), made again when the size changes. */
  private target(kind: 'rgba8' | 'float', w: number, h: number): Target {
    const gl = this.gl;
    let t = this.targets.get(kind);
    if (t?.width !== w || t.height !== h) {
      this.free(kind);
      const texture = twgl.createTexture(gl, bare({ width: w, height: h, internalFormat: kind === 'float' ? gl.RGBA32F : gl.RGBA8, min: gl.NEAREST, mag: gl.NEAREST, wrap: gl.CLAMP_TO_EDGE, auto: false }));
      const framebuffer = gl.createFramebuffer()!;
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      this.targets.set(kind, (t = { framebuffer, texture, width: w, height: h }));
    }
    return t;
  }

  private free(kind: 'rgba8' | 'float'): void {
    const t = this.targets.get(kind);
    if (t && !this.gl.isContextLost()) {
      this.gl.deleteFramebuffer(t.framebuffer);
      this.gl.deleteTexture(t.texture);
    }
    this.targets.delete(kind);
  }

  /**
   * Draws one tile of a bigger picture: the pixels [x, x + canvas width) x
   * [y, y + canvas height), counted from the top-left, of the `width` x `height` picture
   * a canvas that big would show for `camera` (`render` on it), each pixel equal to that
   * one bit for bit, so a picture of any size can be drawn and read back in tiles.
   * width, height: integers in [1, 2^24]; x, y: integers in [0, 2^24].
   */
  renderTile(camera: Camera, tile: PictureTile): void {
    this.alive('renderTile');
    if (tile === undefined) throw new TypeError('renderTile takes a tile { width, height, x, y }, got undefined');
    const t = checkOptions('renderTile', tile, TILE, 'a tile { width, height, x, y }');
    const width = checkInteger('width', t.width, 1, TILE_MAX), height = checkInteger('height', t.height, 1, TILE_MAX);
    const x = checkInteger('x', t.x, 0, TILE_MAX), y = checkInteger('y', t.y, 0, TILE_MAX);
    const gl = this.gl;
    if (!this.contextLost && (gl.drawingBufferWidth !== this.canvas.width || gl.drawingBufferHeight !== this.canvas.height)) {
      throw new Error(`renderTile: the browser gave a ${gl.drawingBufferWidth} x ${gl.drawingBufferHeight} drawing buffer for a ${this.canvas.width} x ${this.canvas.height} canvas: use a smaller canvas`);
    }
    // GL counts rows from the bottom: the tile's bottom row is picture row height - y - canvas height.
    this.draw(camera, width, height, x, height - y - this.canvas.height, this.canvas.width, this.canvas.height);
  }

  /**
   * renderTile into a float buffer of its own, read back: the canvas's width x height
   * pixels, RGBA float32, rows bottom first, unquantised (a height map for 16 bits, not 8).
   * Throws where the browser has no float render targets (EXT_color_buffer_float), and
   * returns zeros while the context is lost.
   */
  renderTileFloat(camera: Camera, tile: PictureTile): Float32Array {
    return this.tileFloat('renderTileFloat', camera, tile, (gl, out, w, h) => gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, out));
  }

  /**
   * renderTileFloat, its pixels read back without holding the page's thread (a fence
   * polled between tasks, src/render/readback.ts): the same pixels, once the GPU has them.
   */
  renderTileFloatAsync(camera: Camera, tile: PictureTile): Promise<Float32Array> {
    try {
      let read = Promise.resolve();
      const out = this.tileFloat('renderTileFloatAsync', camera, tile, (gl, px, w, h) => void (read = readPixelsAsync(gl, px, w, h)));
      return read.then(() => out);
    } catch (e) {
      return Promise.reject(e as Error);
    }
  }

  /** Draws the tile into the float target and reads it with `read` while that is bound. */
  private tileFloat(what: string, camera: Camera, tile: PictureTile, read: (gl: WebGL2RenderingContext, out: Float32Array<ArrayBuffer>, w: number, h: number) => void): Float32Array {
    this.alive(what);
    const gl = this.gl, w = this.canvas.width, h = this.canvas.height;
    const out = new Float32Array(w * h * 4);
    if (this.contextLost) return out;
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error(`${what} needs float render targets (EXT_color_buffer_float), which this browser lacks`);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.target('float', w, h).framebuffer);
    try {
      this.renderTile(camera, tile);
      read(gl, out, w, h);
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    return out;
  }

  /**
   * Draws a vw x vh viewport (of the drawing buffer, or of the reduced-resolution buffer)
   * as the part of a width x height picture whose bottom-left pixel is (left, bottom); the
   * camera's scale is in canvas pixels, so each viewport pixel spans canvas / viewport
   * canvas pixels on each axis.
   */
  private draw(camera: Camera, width: number, height: number, left: number, bottom: number, vw: number, vh: number): void {
    const s = this.settings;
    this.camera = checkCamera(camera, s.shading.aspect);
    if (this.contextLost || !this.program) return;
    const gl = this.gl;
    const { x, y, scale } = this.camera;
    // Cells per drawing-buffer pixel, on each axis: scale is canvas pixels per cell
    // height, and a cell is `aspect` heights wide.
    const sx = this.canvas.width / vw, sy = this.canvas.height / vh;
    const px = sx / (scale * s.shading.aspect), py = sy / scale;
    // Integer origin + small offset: exact tiling and smooth shading far from 0. The
    // pixel's place enters as an integer counted from the centre, so the offset does not
    // depend on the picture's size or on the tile (docs/PLAYGROUND.md, tiled export).
    const ox = Math.floor(x), oy = Math.floor(y);
    try {
      gl.viewport(0, 0, vw, vh);
      gl.useProgram(this.program.program);
      gl.bindVertexArray(this.vao);
      twgl.setUniforms(this.program, bare({
        u_origin: [ox, oy],
        u_offset: [x - ox, y - oy],
        u_pixel: [left - Math.floor(width / 2), bottom - Math.floor(height / 2)],
        u_scale: [px, py],
        u_params: wallParams(s),
        u_shading: packShading(s.shading),
        ...(s.toneMap ? { wallToneMap: this.map(s.toneMap.image, gl.REPEAT), wallToneMapCells: s.toneMap.cells } : {}),
        ...(s.stampMap ? { wallStampMap: this.map(s.stampMap, gl.CLAMP_TO_EDGE) } : {}),
        ...(s.tileable ? { wallEdgeMap: this.edgeMap(s.tileable), wallEdgeBlocks: [s.tileable.width / 2, s.tileable.height / 2] } : {}),
        ...(s.openings ? { wallOpenings: this.openingsMap(s.openings.table), wallOpeningMask: s.openings.table.slots - 1, u_holeColor: [...s.holeColor.slice(0, 3).map((c) => c * s.holeColor[3]), s.holeColor[3]] } : {}),
      }));
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    } catch (e) {
      if (this.contextLost) return;
      throw new Error(`wall renderer: drawing failed: ${(e as Error).message}`, { cause: e });
    }
  }

  /**
   * Frees the programs and the vertex array, and releases the canvas's context
   * (WEBGL_lose_context), so that renderers made and disposed in a loop never make the
   * browser evict other contexts. Afterwards every method throws.
   */
  dispose(): void {
    this.alive('dispose');
    this.disposed = true;
    this.canvas.removeEventListener('webglcontextlost', this.onLost);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    const gl = this.gl;
    if (!gl.isContextLost()) {
      for (const p of this.programs.values()) gl.deleteProgram(p.program);
      for (const t of this.maps.values()) gl.deleteTexture(t);
      if (this.edges) gl.deleteTexture(this.edges.texture);
      this.free('rgba8');
      this.free('float');
      if (this.vao) gl.deleteVertexArray(this.vao);
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
    this.programs.clear();
    this.maps.clear();
    this.edges = null;
    this.laid = null;
    this.program = null;
    this.vao = null;
  }
}

/** Creates a renderer on `canvas` (WebGL2); see WallRenderer. */
export function createWallRenderer(canvas: HTMLCanvasElement | OffscreenCanvas, options?: WallRendererOptions): WallRenderer {
  return new WallRenderer(canvas, options);
}
