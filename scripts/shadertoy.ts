// npm run shadertoy: writes dist/stochastic-wall.shadertoy.glsl, ready to paste into
// ShaderToy, dist/stochastic-wall.glsl, the library to paste in front of a main, and
// dist/stochastic-wall.wgsl, its WGSL twin.
import { writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { buildLibrary, buildShaderToy } from '../src/library/shadertoy.js';
import { withGenerated, withGeneratedWgsl } from '../src/library/constants.js';
import { buildWgslLibrary } from '../src/library/include.js';
import { shippedWgsl } from '../src/library/selects.js';
import { shaderFiles } from './shader-files.js';

const chunks = withGenerated(shaderFiles('.glsl'), { comments: true });
// The WGSL as stochastic-wall/wgsl ships it (min, max and clamp as selects), with its comments.
const wgsl = shippedWgsl(withGeneratedWgsl(shaderFiles('.wgsl'), { comments: true }));
mkdirSync(join(import.meta.dirname, '..', 'dist'), { recursive: true });
for (const [name, text] of [['stochastic-wall.shadertoy.glsl', buildShaderToy(chunks)], ['stochastic-wall.glsl', buildLibrary(chunks)], ['stochastic-wall.wgsl', buildWgslLibrary(wgsl)]] as const) {
  const out = join(import.meta.dirname, '..', 'dist', name);
  writeFileSync(out, text);
  console.log(`wrote ${out}`);
}
