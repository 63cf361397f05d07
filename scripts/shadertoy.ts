// npm run shadertoy: writes dist/stochastic-wall.shadertoy.glsl, ready to paste into
// ShaderToy, and dist/stochastic-wall.glsl, the library to paste in front of a main.
import { readdirSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { buildLibrary, buildShaderToy } from '../src/render/shadertoy.js';
import { withGenerated } from '../src/render/constants.js';

const dir = join(import.meta.dirname, '..', 'shaders');
const chunks = withGenerated(Object.fromEntries(
  readdirSync(dir).filter((f) => f.endsWith('.glsl')).map((f) => [f.slice(0, -5), readFileSync(join(dir, f), 'utf8')]),
));
mkdirSync(join(import.meta.dirname, '..', 'dist'), { recursive: true });
for (const [name, text] of [['stochastic-wall.shadertoy.glsl', buildShaderToy(chunks)], ['stochastic-wall.glsl', buildLibrary(chunks)]] as const) {
  const out = join(import.meta.dirname, '..', 'dist', name);
  writeFileSync(out, text);
  console.log(`wrote ${out}`);
}
