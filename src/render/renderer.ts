/**
 * WebGL2 renderer of the wall (twgl.js): one full-screen triangle running
 * shaders/view.glsl. It owns the GL state, so it is the one class of the project.
 */
import * as twgl from 'twgl.js';
import { createWall } from '../core/wall.js';
import { compileProgram, viewFragment } from './programs.js';

/** Views of the renderer: the plain shading and the diagnostics of the paper's figures. */
export const VIEWS = ['shaded', 'orientation', 'structure', 'bricks', 'uv', 'distance'] as const;
/** One of VIEWS. */
export type WallView = (typeof VIEWS)[number];

/** What to draw; every field optional, as `createWall` plus the view and samples per pixel. */
export interface WallRendererOptions {
  seed?: number;
  colors?: number;
  maxLine?: number;
  view?: WallView;
  /** Samples per pixel, an integer in [1, 32] (the paper's Table 1); default 1. */
  samples?: number;
}

/** Which part of the plane to show: the cell coordinates at the canvas centre and pixels per cell. */
export interface Camera {
  x: number;
  y: number;
  scale: number;
}

interface Settings {
  seed: number;
  colors: number;
  maxLine: number;
  view: WallView;
  samples: number;
}

function settle(base: Settings, o: WallRendererOptions): Settings {
  const next = { ...base, ...o } as Settings;
  const wall = createWall({ seed: next.seed, colors: next.colors, maxLine: next.maxLine }); // RangeError on bad input
  if (!VIEWS.includes(next.view)) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${String(next.view)}`);
  if (!Number.isInteger(next.samples) || next.samples < 1 || next.samples > 32) {
    throw new RangeError(`samples must be an integer in [1, 32], got ${String(next.samples)}`);
  }
  return { ...next, seed: wall.seed, colors: wall.colors, maxLine: wall.maxLine };
}

/** Renders a wall on a canvas with WebGL2. */
export class WallRenderer {
  readonly canvas: HTMLCanvasElement;
  private gl: WebGL2RenderingContext;
  /** One program per (view, dapping kind, samples), compiled on first use. */
  private programs = new Map<string, twgl.ProgramInfo>();
  private program: twgl.ProgramInfo | null = null;
  private vao: WebGLVertexArrayObject | null = null;
  private settings: Settings = { seed: 0, colors: 4, maxLine: 2, view: 'shaded', samples: 1 };
  private camera: Camera = { x: 0, y: 0, scale: 32 };
  private lost = false;
  private readonly onLost = (e: Event) => {
    e.preventDefault();
    this.lost = true;
    this.programs.clear();
    this.program = null;
    this.vao = null;
  };
  private readonly onRestored = () => {
    this.lost = false;
    this.build();
    this.render(this.camera);
  };

  /** Takes the canvas's WebGL2 context; throws when WebGL2 is missing or the shader fails to compile. */
  constructor(canvas: HTMLCanvasElement, options: WallRendererOptions = {}) {
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
    if (!gl) throw new Error('WebGL2 is not available in this browser: the wall renderer needs it');
    this.canvas = canvas;
    this.gl = gl;
    this.settings = settle(this.settings, options);
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
    this.build();
  }

  /** True between a context loss and its restoration (rendering is skipped). */
  get contextLost(): boolean {
    return this.lost;
  }

  private build(): void {
    this.vao = this.gl.createVertexArray();
    this.program = this.programFor(this.settings);
  }

  /** The program of a view, dapping kind and sample count: specialised, so no other path runs. */
  private programFor(s: Settings): twgl.ProgramInfo {
    const view = VIEWS.indexOf(s.view);
    const kind = s.maxLine === Infinity ? 0 : s.maxLine <= 2 ? 1 : 2;
    const key = `${view}/${kind}/${s.samples}`;
    let program = this.programs.get(key);
    if (!program) {
      program = compileProgram(this.gl, viewFragment(view, kind, s.samples));
      this.programs.set(key, program);
    }
    return program;
  }

  /** Changes what is drawn; throws RangeError (nothing changed) on bad options. */
  set(options: WallRendererOptions): void {
    const next = settle(this.settings, options);
    if (!this.lost) this.program = this.programFor(next);
    this.settings = next;
  }

  /** Sets the drawing-buffer size in pixels. */
  resize(width: number, height: number): void {
    this.canvas.width = Math.max(1, Math.floor(width));
    this.canvas.height = Math.max(1, Math.floor(height));
  }

  /** Draws the wall for `camera`; skipped while the context is lost. */
  render(camera: Camera = this.camera): void {
    this.camera = camera;
    if (this.lost || !this.program) return;
    const gl = this.gl;
    const s = this.settings;
    const { width, height } = this.canvas;
    gl.viewport(0, 0, width, height);
    // Integer origin + small offset: exact tiling and smooth shading far from 0.
    const ox = Math.floor(camera.x), oy = Math.floor(camera.y);
    const perPixel = 1 / camera.scale;
    gl.useProgram(this.program.program);
    gl.bindVertexArray(this.vao);
    twgl.setUniforms(this.program, {
      u_origin: [ox, oy],
      u_offset: [camera.x - ox - (width / 2) * perPixel, camera.y - oy - (height / 2) * perPixel],
      u_scale: perPixel,
      u_params: [s.seed, s.colors, s.maxLine === Infinity ? 0 : s.maxLine],
    });
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  /** Frees the GL objects and stops listening to the canvas. */
  dispose(): void {
    this.canvas.removeEventListener('webglcontextlost', this.onLost);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    for (const p of this.programs.values()) this.gl.deleteProgram(p.program);
    if (this.vao) this.gl.deleteVertexArray(this.vao);
    this.programs.clear();
    this.program = null;
    this.vao = null;
  }
}

/** Creates a renderer on `canvas` (WebGL2); see WallRenderer. */
export function createWallRenderer(canvas: HTMLCanvasElement, options: WallRendererOptions = {}): WallRenderer {
  return new WallRenderer(canvas, options);
}
