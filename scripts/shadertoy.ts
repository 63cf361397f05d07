// npm run shadertoy: writes dist/stochastic-wall.shadertoy.glsl, ready to paste into ShaderToy.
import { readdirSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { buildShaderToy } from '../src/render/shadertoy.js';

const dir = join(import.meta.dirname, '..', 'shaders');
const chunks = Object.fromEntries(
  readdirSync(dir).filter((f) => f.endsWith('.glsl')).map((f) => [f.slice(0, -5), readFileSync(join(dir, f), 'utf8')]),
);
mkdirSync(join(import.meta.dirname, '..', 'dist'), { recursive: true });
const out = join(import.meta.dirname, '..', 'dist', 'stochastic-wall.shadertoy.glsl');
writeFileSync(out, buildShaderToy(chunks));
console.log(`wrote ${out}`);
