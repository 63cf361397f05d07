// npm run build (and prepack): the npm package in dist/, from nothing.
// - dist/<entry>.js: one ES module per subpath, by Vite's library mode (vite.lib.config.ts);
// - dist/**/*.d.ts: the types, by tsc (tsconfig.build.json);
// - dist/shaders/*.glsl, *.wgsl: the raw chunks of shaders/ with the generated <constants>;
// - dist/stochastic-wall.glsl, dist/stochastic-wall.shadertoy.glsl, dist/stochastic-wall.wgsl (scripts/shadertoy.ts).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { withGenerated, withGeneratedWgsl } from '../src/library/constants.js';
import { shaderFiles } from './shader-files.js';

const root = join(import.meta.dirname, '..');
const bin = (name: string) => join(root, 'node_modules', '.bin', name);
const run = (cmd: string, args: string[]) => execFileSync(cmd, args, { cwd: root, stdio: 'inherit' });

rmSync(join(root, 'dist'), { recursive: true, force: true });
run(bin('vite'), ['build', '--config', 'vite.lib.config.ts', '--logLevel', 'warn']);
run(bin('tsc'), ['-p', 'tsconfig.build.json']);
mkdirSync(join(root, 'dist', 'shaders'), { recursive: true });
for (const [name, text] of Object.entries(withGenerated(shaderFiles('.glsl'), { comments: true }))) writeFileSync(join(root, 'dist', 'shaders', `${name}.glsl`), text);
for (const [name, text] of Object.entries(withGeneratedWgsl(shaderFiles('.wgsl'), { comments: true }))) writeFileSync(join(root, 'dist', 'shaders', `${name}.wgsl`), text);
run(process.execPath, ['--import', 'tsx', join(root, 'scripts', 'shadertoy.ts')]);
console.log(`built dist/: ${readdirSync(join(root, 'dist')).length} entries`);
