// npm run size: what each subpath of the package costs a user, minified and gzipped
// (each dist/<entry>.js bundled with its shared chunks, dependencies left out), and
// the GLSL library gzipped; exits non-zero when one is over its budget.
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';
import { existsSync } from 'node:fs';
import { join } from 'node:path';

const root = join(import.meta.dirname, '..');
/**
 * Budgets in bytes, min+gz (the glsl row: the library string alone, gz). The surface
 * of §3.2 (issue 9) raised them: the core carries the presets and their check (about
 * 1.6 KB), and the GLSL library the surface and the presets' constructors (about 4 KB).
 */
/* The tileable wall and the playground (issues 10, 11) raised them again: the core carries
 * createTileableWall and the baselines it is built on (+1.9 KB), the renderer and the
 * element one period's data (Appendix A and the dappled tiling, without the brick code),
 * renderTile and the edge-map GLSL (+2.5 KB each). */
const BUDGETS: Record<string, number> = { index: 8192, render: 18432, glsl: 10240, three: 16384, element: 19456, internals: 8192 };

if (!existsSync(join(root, 'dist', 'index.js'))) throw new Error('no dist/: run npm run build first');
const rows: [string, number, number][] = [];
for (const entry of ['index', 'internals', 'render', 'three', 'element']) {
  const out = await build({ entryPoints: [join(root, 'dist', `${entry}.js`)], bundle: true, minify: true, format: 'esm', write: false, external: ['twgl.js', 'three'], logLevel: 'silent' });
  rows.push([entry, gzipSync(out.outputFiles[0]!.contents, { level: 9 }).length, BUDGETS[entry]!]);
}
const { library } = await import(join(root, 'dist', 'glsl.js'));
rows.push(['glsl', gzipSync(Buffer.from(library as string), { level: 9 }).length, BUDGETS.glsl!]);

console.log('| subpath | min+gz bytes | budget | |');
console.log('| --- | --- | --- | --- |');
let over = 0;
for (const [name, bytes, budget] of rows) {
  const ok = bytes <= budget;
  over += ok ? 0 : 1;
  const label = name === 'index' ? 'stochastic-wall' : name === 'glsl' ? 'stochastic-wall/glsl (library, gz)' : `stochastic-wall/${name}`;
  console.log(`| ${label} | ${bytes} | ${budget} | ${ok ? 'ok' : 'OVER BUDGET'} |`);
}
if (over) {
  console.error(`${over} subpath(s) over budget`);
  process.exit(1);
}
