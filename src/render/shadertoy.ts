/**
 * The ShaderToy snippet: shaders/shadertoy.glsl with its includes resolved into one
 * self-contained text, with a `mainImage` using iResolution, iTime and iMouse.
 */
import { resolveIncludes } from './include.js';

/** The snippet built from `chunks` (name to GLSL text, as in shaders/). */
export function buildShaderToy(chunks: Readonly<Record<string, string>>): string {
  const main = chunks.shadertoy;
  if (main === undefined) throw new Error('no shadertoy chunk in shaders/');
  return resolveIncludes(main, chunks, new Set(), 'shadertoy');
}

/**
 * The GLSL library alone, includes resolved, to paste in front of your own `main`:
 * WallParams, wallTile, wallBrick, wallBrickAt, the shading and the views.
 */
export function buildLibrary(chunks: Readonly<Record<string, string>>): string {
  return `// stochastic-wall: GLSL ES 3.00 library of procedural Wang-tile walls (Derouet-Jourdan, Salvati, Jonchier 2017)\n${resolveIncludes('#include <shading>', chunks, new Set(), 'library')}`;
}
