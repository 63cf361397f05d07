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

/** A fragment shader: `#version 300 es`, then `main` with its includes resolved. */
export function fragmentSource(main: string): string {
  return `#version 300 es\n${resolveIncludes(main, CHUNKS)}`;
}

/** The renderer's fragment shader (shaders/view.glsl). */
export function viewFragment(): string {
  return fragmentSource(CHUNKS.view!);
}
