/** Complete GLSL ES 3.00 sources for the renderer and the tests, built from shaders/. */
import * as twgl from 'twgl.js';
import { libraryChunks as CHUNKS } from '../library/glsl.js';
import { resolveIncludes } from '../library/include.js';
import { PROGRAM_MAPS, type ProgramMap } from '../library/maps.js';
import { compiledDefines, type Compiled } from '../library/settings.js';

/**
 * `fields` as an object without a prototype, for twgl.js, which reads its options and
 * uniforms with `for...in` and by name: a field set on Object.prototype (by a page's other
 * code) never reaches it.
 */
export const bare = <T extends object>(fields: T): T => Object.assign(Object.create(null) as T, fields);

/** A full-screen triangle from gl_VertexID: no vertex buffer needed. */
export const FULLSCREEN_VERTEX = `#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
`;

/** A fragment shader: `#version 300 es`, `#define`s, then `main` with its includes resolved. */
export function fragmentSource(main: string, defines: Readonly<Record<string, number>> = {}): string {
  const head = Object.entries(defines).map(([k, v]) => `#define ${k} ${v}\n`).join('');
  return `#version 300 es\n${head}${resolveIncludes(main, CHUNKS)}`;
}

/** What a renderer program is specialised for (the defines of shaders/view.glsl): what the library compiles (library/settings.ts), the view and the maps it reads. */
export interface ProgramKey extends Compiled, Partial<Record<ProgramMap, boolean>> {
  view: number;
  /** The reference loop: a brick query for every sample (tests and bench). */
  perSample?: boolean;
  /** Openings drawn (their table's longest probe; 0 or undefined: none): WALL_OPENINGS. */
  openingProbes?: number;
}

/** The renderer's fragment shader (shaders/view.glsl) for a program key. */
export function viewFragment(k: ProgramKey): string {
  const maps = Object.entries(PROGRAM_MAPS).filter(([name]) => k[name as ProgramMap]);
  return fragmentSource(CHUNKS.view!, {
    WALL_VIEW: k.view,
    ...compiledDefines(k),
    WALL_PER_SAMPLE: k.perSample ? 1 : 0,
    ...Object.fromEntries(maps.map(([, define]) => [define, 1])),
    ...(k.openingProbes ? { WALL_OPENINGS: 1, WALL_OPENING_PROBES: k.openingProbes } : {}),
  });
}

/**
 * Compiles and links the full-screen vertex shader with `fragment`; throws with twgl's
 * report (the source line-numbered, the bad line marked ^^^) when that fails.
 */
export function compileProgram(gl: WebGL2RenderingContext, fragment: string): twgl.ProgramInfo {
  let log = '';
  const program = twgl.createProgramInfo(gl, [FULLSCREEN_VERTEX, fragment], bare({ errorCallback: (m: string) => (log += m + '\n') }));
  if (program) return program;
  // Compile the fragment shader alone for its info log, and show where it points.
  const shader = gl.createShader(gl.FRAGMENT_SHADER)!;
  gl.shaderSource(shader, fragment);
  gl.compileShader(shader);
  const info = gl.getShaderParameter(shader, gl.COMPILE_STATUS) ? '' : (gl.getShaderInfoLog(shader) ?? '');
  gl.deleteShader(shader);
  throw new Error(`wall shader failed to compile or link:\n${info ? markErrors(fragment, info) : log}`);
}

/**
 * The source lines an info log names (ERROR: 0:LINE: ...), numbered, with three lines
 * of context and the message under the bad line after ^^^ (twgl's format).
 */
export function markErrors(source: string, info: string): string {
  const lines = source.split('\n');
  const errors = new Map<number, string[]>();
  for (const m of info.matchAll(/ERROR:\s*\d+:(\d+):\s*(.*)/g)) {
    const n = Number(m[1]);
    errors.set(n, [...(errors.get(n) ?? []), m[2]!.trim()]);
  }
  if (errors.size === 0) return info;
  const shown = new Set<number>();
  for (const n of errors.keys()) for (let k = n - 3; k <= n + 3; k++) if (k >= 1 && k <= lines.length) shown.add(k);
  const out: string[] = [];
  let last = 0;
  for (const n of [...shown].sort((a, b) => a - b)) {
    if (n > last + 1) out.push('...');
    out.push(`${n}: ${lines[n - 1]}`);
    for (const e of errors.get(n) ?? []) out.push(`^^^ ${e}`);
    last = n;
  }
  return `${out.join('\n')}\n${info.trim()}`;
}
