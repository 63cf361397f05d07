// The raw chunks of shaders/ by name (file name without its extension), read from disk:
// for the Node scripts and tests that build or check the GLSL and WGSL strings.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

/** shaders/ of this repository. */
export const SHADERS_DIR = join(import.meta.dirname, '..', 'shaders');

/** Every shaders/*<ext> file (ext: '.glsl' or '.wgsl') as name to text, with its comments. */
export function shaderFiles(ext: '.glsl' | '.wgsl'): Record<string, string> {
  return Object.fromEntries(readdirSync(SHADERS_DIR).filter((f) => f.endsWith(ext)).map((f) => [f.slice(0, -ext.length), readFileSync(join(SHADERS_DIR, f), 'utf8')]));
}
