// npm run size: what each subpath of the package costs a user, minified and gzipped
// (each dist/<entry>.js bundled with its shared chunks, dependencies left out), and
// the GLSL and WGSL libraries gzipped; exits non-zero when one is over its budget.
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';
import { existsSync } from 'node:fs';
import { join } from 'node:path';

const root = join(import.meta.dirname, '..');
import { BUDGETS, WALL_ALONE } from './budgets.js';

if (!existsSync(join(root, 'dist', 'index.js'))) throw new Error('no dist/: run npm run build first');
const rows: [string, number, number][] = [];
for (const entry of ['index', 'internals', 'render', 'three', 'tsl', 'element', 'r3f', 'babylon']) {
  const out = await build({ entryPoints: [join(root, 'dist', `${entry}.js`)], bundle: true, minify: true, format: 'esm', write: false, external: ['twgl.js', 'three', 'react', '@react-three/fiber', '@babylonjs/*', 'stochastic-wall/*'], logLevel: 'silent' });
  rows.push([entry, gzipSync(out.outputFiles[0]!.contents, { level: 9 }).length, BUDGETS[entry]!]);
}
// createWall alone, as a bundler tree-shakes it (tests/package.test.ts measures the same from the packed tarball).
const alone = await build({ stdin: { contents: "import { createWall } from './dist/index.js';\nconsole.log(createWall().brickAt(0.5, 0.5));", resolveDir: root }, bundle: true, minify: true, format: 'esm', write: false, logLevel: 'silent' });
rows.push(['createWall', gzipSync(alone.outputFiles[0]!.contents, { level: 9 }).length, WALL_ALONE]);
const { library } = await import(join(root, 'dist', 'glsl.js'));
rows.push(['glsl', gzipSync(Buffer.from(library as string), { level: 9 }).length, BUDGETS.glsl!]);
const wgsl = await import(join(root, 'dist', 'wgsl.js'));
rows.push(['wgsl', gzipSync(Buffer.from(wgsl.library as string), { level: 9 }).length, BUDGETS.wgsl!]);

console.log('| subpath | min+gz bytes | budget | |');
console.log('| --- | --- | --- | --- |');
let over = 0;
for (const [name, bytes, budget] of rows) {
  const ok = bytes <= budget;
  over += ok ? 0 : 1;
  const label = name === 'index' ? 'stochastic-wall' : name === 'glsl' || name === 'wgsl' ? `stochastic-wall/${name} (library, gz)` : name === 'createWall' ? 'createWall alone (tree-shaken)' : `stochastic-wall/${name}`;
  console.log(`| ${label} | ${bytes} | ${budget} | ${ok ? 'ok' : 'OVER BUDGET'} |`);
}
if (over) {
  console.error(`${over} subpath(s) over budget`);
  process.exit(1);
}
