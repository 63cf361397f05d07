// The npm package as a user gets it: `npm pack`, then a fresh project installs the
// tarball (its one dependency, twgl.js, from the npm cache when it is there, else the registry) and uses every
// subpath: ESM imports in Node, `require` from CommonJS, the types under NodeNext and
// Bundler resolution, a Vite build of a page, and the README example.
import { describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { readmeBlock, readmeExample } from './helpers.js';
import { withGenerated, withGeneratedWgsl } from '../src/library/constants.js';
import { buildLibrary } from '../src/library/shadertoy.js';
import { buildWgslLibrary, stripComments } from '../src/library/include.js';
import { shippedWgsl } from '../src/library/selects.js';
import { WALL_ALONE } from '../scripts/budgets.js';
import { build } from 'esbuild';
import { gzipSync } from 'node:zlib';

const root = resolve(__dirname, '..');
/** Runs a command; on failure, throws with what it printed. */
function sh(cmd: string, args: string[], cwd: string): string {
  try {
    return execFileSync(cmd, args, { cwd, encoding: 'utf8', timeout: 180_000 });
  } catch (e) {
    const { stdout, stderr } = e as { stdout?: string; stderr?: string };
    throw new Error(`${cmd} ${args.join(' ')} failed in ${cwd}:\n${stdout ?? ''}${stderr ?? ''}`);
  }
}
const SUBPATHS = ['stochastic-wall', 'stochastic-wall/internals', 'stochastic-wall/glsl', 'stochastic-wall/wgsl', 'stochastic-wall/render', 'stochastic-wall/three', 'stochastic-wall/tsl', 'stochastic-wall/element', 'stochastic-wall/r3f'];

describe('npm package', () => {
  it('packs, installs into a fresh project, and every subpath works as documented', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'pack-'));
    try {
      // Packed from a copy of the sources: prepack rebuilds dist/, which other tests read.
      const copy = join(dir, 'src-copy');
      for (const f of ['package.json', 'README.md', 'LICENSE', 'tsconfig.json', 'tsconfig.build.json', 'vite.lib.config.ts', 'src', 'shaders', 'scripts']) cpSync(join(root, f), join(copy, f), { recursive: true });
      symlinkSync(join(root, 'node_modules'), join(copy, 'node_modules'));
      sh('npm', ['pack', '--silent', '--pack-destination', dir], copy);
      const tarball = readdirSync(dir).find((f) => f.endsWith('.tgz'))!;
      const files = sh('tar', ['-tzf', join(dir, tarball)], dir).split('\n').filter(Boolean);
      for (const f of ['index', 'internals', 'glsl', 'wgsl', 'render', 'three', 'tsl', 'element', 'r3f', 'babylon']) for (const ext of ['js', 'd.ts']) expect(files).toContain(`package/dist/${f}.${ext}`);
      for (const f of ['dist/shaders/tiling.glsl', 'dist/shaders/constants.glsl', 'dist/stochastic-wall.glsl', 'dist/shaders/tiling.wgsl', 'dist/shaders/constants.wgsl', 'dist/stochastic-wall.wgsl', 'dist/three.js.map', 'README.md', 'LICENSE']) expect(files).toContain(`package/${f}`);
      expect(files.filter((f) => /^package\/(src|tests|e2e|bench|node_modules|shaders)\//.test(f))).toEqual([]);

      const app = join(dir, 'app');
      mkdirSync(app);
      writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', private: true, type: 'module' }));
      sh('npm', ['install', '--silent', '--prefer-offline', '--no-audit', '--no-fund', join(dir, tarball)], app);
      // three is an optional peer: only users of stochastic-wall/three install it.
      expect(readdirSync(join(app, 'node_modules'))).not.toContain('three');
      // @types/three 0.188 names WebGPU's GPUCanvasContext, which TypeScript 5's DOM library
      // lacks: a TypeScript user of three's WebGPU types adds @webgpu/types (README).
      const webgpuTypes = (JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { devDependencies: Record<string, string> }).devDependencies['@webgpu/types'];
      sh('npm', ['install', '--silent', '--prefer-offline', '--no-audit', '--no-fund', 'three@0.188.0', '@types/three@0.188.0', `@webgpu/types@${webgpuTypes}`], app);

      // ESM, every subpath; the GLSL strings equal shaders/ and the generated chunk.
      writeFileSync(join(app, 'subpaths.mjs'), `
import { readFileSync } from 'node:fs';
const out = {};
for (const s of ${JSON.stringify(SUBPATHS)}) out[s] = Object.keys(await import(s)).sort();
const glsl = await import('stochastic-wall/glsl');
out.chunks = Object.keys(glsl.chunks).sort();
out.library = glsl.library;
out.hash = glsl.hash;
out.constants = glsl.constants === glsl.chunks.constants;
out.raw = readFileSync(new URL(import.meta.resolve('stochastic-wall/shaders/tiling.glsl')), 'utf8');
const wgsl = await import('stochastic-wall/wgsl');
out.wgslChunks = Object.keys(wgsl.chunks).sort();
out.wgslLibrary = wgsl.library;
out.wgslRaw = readFileSync(new URL(import.meta.resolve('stochastic-wall/shaders/tiling.wgsl')), 'utf8');
// /r3f imports /three by the package's name: one WallMaterial class for both.
out.r3fShares = (await import('stochastic-wall/r3f')).WallMaterial.prototype instanceof (await import('stochastic-wall/three')).WallMaterial;
console.log(JSON.stringify(out));`);
      const got = JSON.parse(sh('node', ['subpaths.mjs'], app));
      expect(got['stochastic-wall']).toEqual(['CELL_LIMIT', 'COORD_LIMIT', 'MAX_LINE_LIMIT', 'MAX_OPENINGS', 'MIN_PIECE', 'PALETTE_MAX', 'PERIOD_MAX', 'SHADING_FEATURES', 'SHADING_FIELDS', 'colourOffset', 'createShading', 'createTileableWall', 'createWall', 'createWallPath', 'door', 'openingsTable', 'presets', 'windowOpening']);
      expect(got['stochastic-wall/internals']).toEqual(expect.arrayContaining(['hash', 'hashNext', 'P', 'Q', 'ALTERNATIVES', 'solveBlock']));
      expect(got['stochastic-wall/render']).toEqual(expect.arrayContaining(['createWallRenderer', 'WallRenderer', 'VIEWS']));
      expect(got['stochastic-wall/three']).toEqual(['WALL_PATH_FACES', 'WallMaterial', 'bakeWallTextures', 'bakeWallTexturesAsync', 'packShading', 'wallColliders', 'wallMaterial', 'wallMaterialClass', 'wallMeshPoint', 'wallPathColliders', 'wallPathGeometry', 'wallPathMesh', 'wallPoint', 'wallShaderMaterial', 'wallShadowMaterials', 'wallWorldColliders', 'wallWorldPoint']);
      expect(got['stochastic-wall/wgsl']).toEqual(expect.arrayContaining(['library', 'chunks', 'constants', 'withConstants', 'withOpenings', 'withTileable', 'hash', 'brick', 'surface', 'shading']));
      expect(got['stochastic-wall/tsl']).toEqual(['WALL_PATH_FACES', 'WallNodeMaterial', 'bakeWallTextures', 'bakeWallTexturesAsync', 'packShading', 'wallBrick', 'wallColliders', 'wallMeshPoint', 'wallNodeMaterial', 'wallNodeMaterialClass', 'wallNodeViewMaterial', 'wallPathColliders', 'wallPathGeometry', 'wallPathMesh', 'wallPoint', 'wallSurface', 'wallTiltNormal', 'wallView', 'wallWorldColliders', 'wallWorldPoint']);
      // The element module imports on a server (no DOM) without throwing.
      expect(got['stochastic-wall/element']).toEqual(['StochasticWallElement']);
      // React and react-three-fiber are imported by nothing but types there: it loads without them.
      expect(got['stochastic-wall/r3f']).toEqual(['WallMaterial', 'wallElementClass']);
      expect(got.r3fShares).toBe(true);
      const shaders = readdirSync(join(root, 'shaders')).filter((f) => f.endsWith('.glsl')).map((f) => f.slice(0, -5));
      expect(got.chunks).toEqual([...shaders, 'constants'].sort());
      // The strings are the files without comments; the raw chunks keep them.
      expect(got.hash).toBe(stripComments(readFileSync(join(root, 'shaders/hash.glsl'), 'utf8')));
      expect(got.raw).toBe(readFileSync(join(root, 'shaders/tiling.glsl'), 'utf8'));
      const fromDisk = withGenerated(Object.fromEntries(shaders.filter((n) => n !== 'shadertoy').map((n) => [n, stripComments(readFileSync(join(root, 'shaders', `${n}.glsl`), 'utf8'))])), { comments: false });
      expect(got.library).toBe(buildLibrary(fromDisk));
      expect(got.constants).toBe(true);
      // The WGSL likewise: its chunks are the .wgsl files, its library every chunk once.
      const wgslShaders = readdirSync(join(root, 'shaders')).filter((f) => f.endsWith('.wgsl')).map((f) => f.slice(0, -5));
      expect(got.wgslChunks).toEqual([...wgslShaders, 'constants'].sort());
      expect(got.wgslRaw).toBe(readFileSync(join(root, 'shaders/tiling.wgsl'), 'utf8'));
      // The files' text, min, max and clamp written as selects (library/selects.ts).
      expect(got.wgslLibrary).toBe(buildWgslLibrary(shippedWgsl(withGeneratedWgsl(Object.fromEntries(wgslShaders.map((n) => [n, stripComments(readFileSync(join(root, 'shaders', `${n}.wgsl`), 'utf8'))])), { comments: false }))));

      // CommonJS: require() of the ES module (Node >= 20.19).
      writeFileSync(join(app, 'require.cjs'), "const { createWall } = require('stochastic-wall');\nconsole.log(createWall({ seed: 7 }).brickAt(1.2, 0.5).x1);\n");
      expect(sh('node', ['require.cjs'], app).trim()).toBe('2.8');

      // Types of every subpath, under NodeNext and Bundler resolution.
      writeFileSync(join(app, 'consumer.ts'), `
import { createWall, type Brick } from 'stochastic-wall';
import { hash, hashKey } from 'stochastic-wall/internals';
import { library, chunks, tiling } from 'stochastic-wall/glsl';
import { library as wgslLibrary } from 'stochastic-wall/wgsl';
import { createWallRenderer, type Camera, type WallView } from 'stochastic-wall/render';
import { bakeWallTextures, wallColliders, WallMaterial, wallMaterial, wallPoint, type BakedWallTextures } from 'stochastic-wall/three';
import { wallNodeMaterial, type WallNodeUniforms } from 'stochastic-wall/tsl';
import { MeshLambertMaterial, type WebGLRenderer } from 'three';
import { StochasticWallElement } from 'stochastic-wall/element';
export const material = wallMaterial({ seed: 2, scale: 4, material: { roughness: 0.7 } });
export const point: [number, number] = wallPoint({ x: 0.5, y: 0.5 }, { scale: 4 });
export const lambert: MeshLambertMaterial = wallMaterial({ baseMaterial: MeshLambertMaterial, mapping: 'world', scale: [4, 2] }).setWall({ seed: 3 });
export const cloned: WallMaterial = new WallMaterial({ seed: 1 }).clone();
export const baked = (r: WebGLRenderer): BakedWallTextures => bakeWallTextures(r, { tileable: { width: 8, height: 8 }, size: 256 });
export const boxes: number = wallColliders(createWall(), { x0: 0, y0: 0, x1: 1, y1: 1 }, { mergeRows: true })[0]!.halfExtents[0];
export const nodeMaterial = wallNodeMaterial({ seed: 2, scale: 4, material: { roughness: 0.7 } });
export const seedOf = (u: WallNodeUniforms): number => u.params.value.x;
export const element: StochasticWallElement = document.createElement('stochastic-wall');
const b: Brick = createWall({ seed: 1 }).brickAt(0.5, 0.5);
const n: number = hash(1, 2, hashKey(3, 0)) + b.x0;
const s: string = library + chunks.brick + tiling + wgslLibrary;
const view: WallView = 'uv';
const camera: Camera = { x: 0, y: 0, scale: 8 };
export const use = (canvas: HTMLCanvasElement) => createWallRenderer(canvas, { view }).render(camera);
export { n, s };
`);
      for (const [mod, res] of [['nodenext', 'nodenext'], ['esnext', 'bundler']]) {
        sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', mod!, '--moduleResolution', res!, '--target', 'es2022', '--lib', 'es2022,dom', '--types', '@webgpu/types', 'consumer.ts'], app);
      }

      // A Vite build of a page that imports the GLSL strings and the renderer.
      writeFileSync(join(app, 'index.html'), '<!doctype html><canvas id="c"></canvas><script type="module" src="./page.js"></script>');
      writeFileSync(join(app, 'page.js'), "import { library } from 'stochastic-wall/glsl';\nimport { createWallRenderer } from 'stochastic-wall/render';\nconst r = createWallRenderer(document.getElementById('c'));\nr.render({ x: 0, y: 0, scale: 16 });\nconsole.log(library.length);\n");
      sh(process.execPath, [join(root, 'node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'error'], app);
      const assets = readdirSync(join(app, 'dist', 'assets'));
      const bundle = assets.filter((f) => f.endsWith('.js')).map((f) => readFileSync(join(app, 'dist', 'assets', f), 'utf8')).join('\n');
      expect(bundle).toContain('WallBrick wallBrickAt(vec2 origin, vec2 local, WallParams w)');
      expect(bundle).toContain('createVertexArray');

      // createWall alone, tree-shaken by a bundler that is not Vite: the wall without the
      // shading presets, within its budget (npm run size prints the same from dist/).
      const alone = await build({ stdin: { contents: "import { createWall } from 'stochastic-wall';\nconsole.log(createWall().brickAt(0.5, 0.5).x1);", resolveDir: app }, bundle: true, minify: true, format: 'esm', write: false, logLevel: 'silent' });
      const shaken = alone.outputFiles[0]!.text;
      expect(shaken).not.toContain('castle');
      expect(gzipSync(shaken, { level: 9 }).length).toBeLessThanOrEqual(WALL_ALONE);

      // README's GLSL example, type-checked against the package (the browser test runs it).
      writeFileSync(join(app, 'glsl-example.ts'), `${readmeBlock('glsl')}\nexport { fragment };\n`);
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', 'glsl-example.ts'], app);

      // README's WebGPU example, type-checked against the package and three's types (the browser test runs it).
      writeFileSync(join(app, 'webgpu-example.ts'), `${readmeBlock('webgpu')}\nexport {};\n`);
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022,dom', '--types', '@webgpu/types', 'webgpu-example.ts'], app);

      // README's three.js and renderer examples, type-checked as pasted against the package and three's types (the browser tests run them).
      writeFileSync(join(app, 'three-example.ts'), `${readmeBlock('three')}\nexport { wall, floor };\n`);
      writeFileSync(join(app, 'renderer-example.ts'), `${readmeBlock('renderer')}\nexport {};\n`);
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022,dom', '--types', '@webgpu/types', 'three-example.ts', 'renderer-example.ts'], app);

      // README's path example, type-checked against the package and three's types, and run in Node (no renderer needed).
      const path = readmeExample('path');
      writeFileSync(join(app, 'path-example.ts'), `${path.code}\nexport {};\n`);
      writeFileSync(join(app, 'path-example.mjs'), path.code);
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022,dom', '--types', '@webgpu/types', 'path-example.ts'], app);
      expect(sh('node', ['path-example.mjs'], app).trim().split('\n')).toEqual(path.expected);

      // README's react-three-fiber example, type-checked as pasted (React's JSX, the elements'
      // augmentation) with react, react-dom and react-three-fiber installed beside (the browser test runs it).
      const dev = (JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { devDependencies: Record<string, string> }).devDependencies;
      sh('npm', ['install', '--silent', '--prefer-offline', '--no-audit', '--no-fund', ...['react', 'react-dom', '@react-three/fiber', '@types/react', '@types/react-dom'].map((p) => `${p}@${dev[p]}`)], app);
      writeFileSync(join(app, 'r3f-example.tsx'), `${readmeBlock('r3f')}\nexport {};\n`);
      // And what the types refuse: a prop out of its type, an option that is no prop.
      writeFileSync(join(app, 'r3f-refused.tsx'), "import { WallMaterial } from 'stochastic-wall/r3f';\nimport { extend } from '@react-three/fiber';\nextend({ WallMaterial });\nexport const a = <wallMaterial seed=\"7\" />;\nexport const b = <wallMaterial colours={4} />;\n");
      const tsx = ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022,dom', '--types', '@webgpu/types', '--jsx', 'react-jsx'];
      sh(join(root, 'node_modules/.bin/tsc'), [...tsx, 'r3f-example.tsx'], app);
      const refused = (() => {
        try {
          sh(join(root, 'node_modules/.bin/tsc'), [...tsx, 'r3f-refused.tsx'], app);
          return '';
        } catch (e) {
          return (e as Error).message;
        }
      })();
      expect(refused).toMatch(/r3f-refused\.tsx\(4,\d+\): error TS2322: Type 'string' is not assignable to type '[^'\n]*number/);
      expect(refused).toMatch(/r3f-refused\.tsx\(5,\d+\): error TS2322: Type '\{ colours: number; \}' is not assignable/);

      // Babylon.js: only /babylon imports it; with @babylonjs/core installed it loads in Node,
      // and README's example type-checks as pasted (the browser test runs it).
      const unpacked = join(app, 'node_modules', 'stochastic-wall', 'dist');
      const importers = readdirSync(unpacked, { recursive: true }).map(String).filter((f) => f.endsWith('.js') && readFileSync(join(unpacked, f), 'utf8').includes('@babylonjs/'));
      expect(importers).toEqual(['babylon.js']);
      sh('npm', ['install', '--silent', '--prefer-offline', '--no-audit', '--no-fund', `@babylonjs/core@${dev['@babylonjs/core']}`], app);
      writeFileSync(join(app, 'babylon.mjs'), "console.log(JSON.stringify(Object.keys(await import('stochastic-wall/babylon')).sort()));");
      expect(JSON.parse(sh('node', ['babylon.mjs'], app))).toEqual(['WALL_PLUGIN_NAME', 'WallMaterialPlugin', 'bakeWallTextures', 'wallColliders', 'wallMaterialPlugin', 'wallPhysicsShape', 'wallPickPoint', 'wallWorldColliders']);
      writeFileSync(join(app, 'babylon-example.ts'), `${readmeBlock('babylon')}\nexport {};\n`);
      // (skipLibCheck, as Vite's app templates set it: Babylon's declarations are its own to check.)
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022,dom', '--types', '@webgpu/types', '--skipLibCheck', 'babylon-example.ts'], app);

      // The README example, type-checked against the package and run.
      const { code, expected } = readmeExample();
      writeFileSync(join(app, 'example.ts'), code);
      writeFileSync(join(app, 'example.mjs'), code);
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', 'example.ts'], app);
      const printed = sh('node', ['example.mjs'], app).trim().split('\n');
      expect(printed.length).toBeGreaterThan(0);
      expect(printed).toEqual(expected);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
    // A pack, four installs, seven type checks, a Vite build: about a minute alone, up to three on a busy machine.
  }, 300_000);
});
