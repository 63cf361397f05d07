/** Complete GLSL ES 3.00 sources for the renderer and the tests, built from shaders/. */
import { CHUNKS } from './chunks.js';
import { resolveIncludes } from './include.js';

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

/** The renderer's fragment shader (shaders/view.glsl) for a view index, a dapping kind and samples per pixel. */
export function viewFragment(view: number, dappingKind: number, samples: number): string {
  return fragmentSource(CHUNKS.view!, { WALL_VIEW: view, WALL_DAPPING_KIND: dappingKind, WALL_SAMPLES: samples });
}
