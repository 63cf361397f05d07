// The README's other commands run: `npm run bench` (shrunk by its environment knobs),
// `npm run size`, `npm run shadertoy` and `npm run gallery` (small, into a temporary folder).
import { describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const root = join(__dirname, '..');
const run = (script: string, env: Record<string, string> = {}, timeout = 240_000) =>
  execFileSync('npm', ['run', '--silent', script], { cwd: root, env: { ...process.env, ...env }, encoding: 'utf8', timeout });

describe('README commands', () => {
  it('npm run bench prints the brick table and the frame table', () => {
    const out = run('bench', { BENCH_QUERIES: '20000', BENCH_RUNS: '1', BENCH_WALLS: '300', BENCH_FRAMES: '1', BENCH_SIZES: '64x48', BENCH_SAMPLES: '1,2', BENCH_PART_RUNS: '1', BENCH_ROW_RUNS: '1', BENCH_FILTER_RUNS: '1', BENCH_LAID_RUNS: '1', BENCH_FILTER_SCALES: '1.5,16', BENCH_EXPORT: '300', BENCH_REGIONS: '30,64', BENCH_GROUND_PRESETS: 'castle', BENCH_GROUND_SIZE: '96x54', BENCH_GROUND_FRAME: '96x54', BENCH_GROUND_RUNS: '1', BENCH_TSL_SIZE: '64x48', BENCH_TSL_FRAMES: '1', BENCH_TSL_PRESETS: 'castle', BENCH_TSL_BAKE: '128', BENCH_WGSL_SIZE: '64x48', BENCH_WGSL_FRAMES: '1', BENCH_OPENINGS_QUERIES: '20000', BENCH_OPENINGS_RUNS: '1', BENCH_OPENINGS_FACADES: '3', BENCH_PATH_RUNS: '1', BENCH_PARALLAX_SIZES: '64x48', BENCH_PARALLAX_FRAMES: '1' });
    expect(out).toMatch(/\| PD \(maxLine 2\), brickAt \| 100² \| \d+ \| 373 \|/);
    expect(out).toMatch(/\| PD \(maxLine 2\), brickInto, full table \| 128² \| \d+ \| 373 \|/);
    expect(out).toMatch(/\| queried 2000 times in 10 x 10 cells \| \d+ \| \d+ \|/);
    // Timed with the counters compiled away, counted with them on: a cold query hashes.
    expect(out).toMatch(/\| PD cold, brickInto \| 2\^22² \| \d+ \| 373 \| [\d.]+ \| [1-9][\d.]* \+ [1-9][\d.]* \|/);
    for (const form of ['bricksIn (an object per brick)', 'forEachBrickIn (one reused record)', 'brickArraysIn (typed arrays)']) {
      expect(out).toMatch(new RegExp(`^\\| ${form.replace(/[()]/g, '\\$&')}( \\| [\\d.]+){4} \\|$`, 'm'));
    }
    expect(out).toMatch(/^\| baseline: loop of brick\(i, j\), new wall \| [\d.]+ \| {2}\| [\d.]+ \| {2}\|$/m);
    expect(out).toMatch(/\| 64x48 \| 2 \| [\d.]+ \| [\d.]+ \| [\d.]+ \| [\d.]+ \| [\d.]+ \| [\d.]+ \|/);
    for (const part of ['structure: brick query, rectangle (uv view)', 'surface with every feature off, lit', 'feature stamps', 'full look (castle)']) {
      expect(out).toMatch(new RegExp(`^\\| ${part.replace(/[()]/g, '\\$&')} \\| -?[\\d.]+ \\| -?[\\d.]+ \\|$`, 'm'));
    }
    // Filtering: its cost beside point sampling, and each preset's error from the truth at each scale.
    for (const preset of ['castle', 'cobblestone', 'magma']) {
      expect(out).toMatch(new RegExp(`^\\| ${preset} \\| [\\d.]+ \\| [\\d.]+ \\| [\\d.]+ \\|$`, 'm'));
      for (const scale of ['1.5', '16']) expect(out).toMatch(new RegExp(`^\\| ${preset} \\| ${scale.replace('.', '\\.')}( \\| [\\d.]+){5} \\|$`, 'm'));
    }
    // The ground at eye height: each filter's error in both bands, its far band's change, its frame time.
    for (const filter of ['antialias, 1 sample', 'antialias, anisotropy 1', 'point, 1 sample', 'point, 8 samples', 'antialias, 4 samples']) {
      expect(out).toMatch(new RegExp(`^\\| castle \\| ${filter} \\|( -?[\\d.]+ \\|){7}$`, 'm'));
    }
    // three.js on WebGL against WebGPU: the same scene, each renderer's frame time and its ratio to WebGLRenderer's.
    for (const r of ['three.js WebGLRenderer, wallMaterial (GLSL)', 'WebGPURenderer, WebGPU backend, wallNodeMaterial (WGSL)', 'WebGPURenderer, WebGL2 backend, wallNodeMaterial (GLSL)']) {
      expect(out).toMatch(new RegExp(`^\\| castle \\| ${r.replace(/[()]/g, '\\$&')} \\| [\\d.]+ \\| [\\d.]+ \\|$`, 'm'));
    }
    expect(out).toMatch(/WebGPU adapter: google swiftshader/);
    // The wall's own cost by mapping on each renderer (its frame less a textured plane's), and its first frame.
    for (const r of ['WebGLRenderer', 'WebGPURenderer, WebGPU backend', 'WebGPURenderer, WebGL2 backend']) {
      expect(out).toMatch(new RegExp(`^\\| ${r} \\| texture \\(baseline\\) \\| [\\d.]+ \\|  \\|  \\|  \\| \\d+ \\| [\\d.]+ \\|$`, 'm'));
      for (const m of ['uv', 'world', 'triplanar']) expect(out).toMatch(new RegExp(`^\\| ${r} \\| wall, ${m} \\| [\\d.]+( \\| \\S+){3} \\| \\d+ \\| [\\d.]+ \\|$`, 'm'));
    }
    // What the WGSL costs against the GLSL, kernel by kernel: as shipped and with WGSL's built-ins.
    for (const k of ['arithmetic (64 steps)', 'min and max (64 steps)', 'clamp (64 steps)', 'smoothstep (64 steps)', 'abs, mix, sqrt (64 steps)', 'the shading, its uniform array loaded whole', 'the shading, from its slots one by one', 'wallBrickAt', 'wallSurfaceOver, 4 probes (castle)']) {
      expect(out).toMatch(new RegExp(`^\\| ${k.replace(/[()]/g, '\\$&')}( \\| [\\d.]+){5} \\|$`, 'm'));
    }
    // What each three.js mapping costs, against uv.
    for (const mapping of ['uv', 'world', 'triplanar']) expect(out).toMatch(new RegExp(`^\\| ${mapping} \\| [\\d.]+ \\| [\\d.]+ \\|$`, 'm'));
    // A bake's first time against the next ones of the same kind (its programs kept).
    expect(out).toMatch(/^\| first \(compiles\) \| [\d.]+ \| 1\.00 \|$/m);
    expect(out).toMatch(/^\| the others, median \| [\d.]+ \| [\d.]+ \|$/m);
    // A game's frames while a bake draws at once and in slices.
    for (const bake of ['bakeWallTextures', 'bakeWallTexturesAsync']) expect(out).toMatch(new RegExp(`^\\| ${bake} \\| [\\d.]+ \\| [\\d.]+ \\| \\d+ \\| \\d+ \\| [\\d.]+ \\|$`, 'm'));
    // Openings: brickInto near and far from them against no openings; the facade sweep's pieces, fills and crosses.
    for (const row of ['10,000 openings, no opening near', '10,000 openings, in the facades \\(y -0.5 to 4.5\\)']) expect(out).toMatch(new RegExp(`^\\| ${row} \\| [\\d.]+ \\| [\\d.]+ \\|$`, 'm'));
    expect(out).toMatch(/^\| \d+ \| \d+ \| \d+ \([\d.]+%\) \| \d+ \| \d+ \| \d+ \|$/m);
    // Walls along a path: each laid with its table against the plain wall, its table, triangles and colliders.
    for (const row of ['courtyard 16 x 12 m, a gate \\| 224 x 30', 'tower, radius 5 m \\| 126 x 54', 'open wall 100 m, a door every 10 m \\| unbounded']) expect(out).toMatch(new RegExp(`^\\| ${row}( \\| [\\d.]+){7} \\|$`, 'm'));
    // The renderer's frame with about 100 openings in view against none, at 1 and 4 samples.
    for (const samples of [1, 4]) expect(out).toMatch(new RegExp(`^\\| ${samples} \\| 102 \\| [\\d.]+ \\| [\\d.]+ \\| [\\d.]+ \\|$`, 'm'));
    // The playground's PNG export, timed through its button.
    expect(out).toMatch(/^\| 300 x 300 \| [\d.]+ \| [\d.]+ \| [\d.]+ \|$/m);
    // Parallax: the frame without it and at 4, 8 and 16 steps, each against the frame without.
    for (const row of ['no parallax', '4 steps', '8 steps', '16 steps']) expect(out).toMatch(new RegExp(`^\\| 64x48 \\| ${row} \\| [\\d.]+ \\| [\\d.]+ \\|$`, 'm'));
    // The browser tests run on SwiftShader: the bench reports the device it timed.
    expect(out).toMatch(/^device: .*SwiftShader/m);
  }, 300_000);

  it('npm run bench:paper writes every table and figure of docs/PAPER.md', () => {
    const dir = mkdtempSync(join(tmpdir(), 'wall-paper-'));
    const out = run('bench:paper', { PAPER_QUERIES: '20000', PAPER_RUNS: '1', PAPER_AREA: '64', PAPER_SEEDS: '2', PAPER_FRAMES: '0', PAPER_OUT: dir });
    const md = readFileSync(join(dir, 'PAPER.md'), 'utf8');
    expect(out).toContain('## Table 2');
    for (const row of ['NP', 'NPD \\(n = 2\\)', 'P', 'PD \\(n = 2\\)', 'PD \\(n = 2\\) cold \\(2\\^22 x 2\\^22 cells\\)']) {
      expect(md).toMatch(new RegExp(`^\\| ${row} \\| [\\d.]+ \\| \\d+ \\| [\\d.]+ \\|`, 'm'));
    }
    for (const n of [3, 4, 5, 10]) {
      expect(md).toContain(`](fig22-n${n}.svg)`);
      expect(readFileSync(join(dir, `fig22-n${n}.svg`), 'utf8')).toMatch(/^<svg [^>]*>[\s\S]*<\/svg>$/);
    }
    for (const colors of [3, 5, 10]) expect(md).toMatch(new RegExp(`^\\| ${colors} \\| \\d+ \\| \\d+ \\| \\d+ \\| \\d+ \\|$`, 'm'));
    expect(md).toMatch(/^\| 100 x 100 \| 2 \| \d+ % \| \d+ % \|$/m);
    expect(md).toContain('npm run bench:paper');
  });

  it('npm run size builds the package and reports every subpath within its budget', () => {
    const out = run('size');
    for (const s of ['stochastic-wall', 'stochastic-wall/render', 'stochastic-wall/three', 'stochastic-wall/element', 'stochastic-wall/r3f', 'stochastic-wall/babylon', 'stochastic-wall/glsl (library, gz)']) {
      expect(out).toMatch(new RegExp(`^\\| ${s.replace(/[()/]/g, '\\$&')} \\| \\d+ \\| \\d+ \\| ok \\|$`, 'm'));
    }
    expect(out).not.toContain('OVER BUDGET');
  });

  it('npm run gallery renders every picture and writes its page', () => {
    const dir = join(mkdtempSync(join(tmpdir(), 'wall-gallery-')), 'gallery');
    run('gallery', { GALLERY_SIZE: '48', GALLERY_OUT: dir }, 420_000);
    const pictures = readdirSync(dir).sort();
    for (const p of ['preset-castle.png', 'preset-stainedGlass.png', 'fig14-n2.png', 'fig17-n5.png', 'map-normal.png', 'playground.png', 'tileable-16x16.png', 'tileable-14x14-mosaic.png', 'elements.png', 'playground-period.png', 'playground-phone.png', 'playground-phone-panel.png', 'playground-export.png', 'close-castle.png', 'far-magma.png', 'far-castle-point.png', 'filter-castle-4.png', 'ground-castle.png', 'ground-cobblestone.png', 'webgpu-three.png', 'webgpu-views.png', 'three-scene.png', 'openings-castle.png', 'playground-openings.png', 'courtyard.png', 'courtyard-webgpu.png', 'playground-preview.png', 'r3f.png', 'babylon.png', 'wgsl-selects.png', 'box-mapping.png', 'cylinder-mapping.png', 'parallax.png', 'detail-flake.png', 'detail-groove.png']) expect(pictures).toContain(p);
    expect(pictures.length).toBe(60);
    const md = readFileSync(join(dir, '..', 'gallery.md'), 'utf8');
    for (const p of pictures) expect(md).toContain(`(gallery/${p})`);
    expect(readFileSync(join(dir, 'preset-castle.png')).subarray(1, 4).toString()).toBe('PNG');
    // About 220 s alone on the 2-core machine (60 pictures, each compiling its programs): room for a loaded one.
  }, 480_000);

  it('npm run picture:openings draws the core\'s pieces around a door, two windows and a plaque', () => {
    const dir = mkdtempSync(join(tmpdir(), 'wall-openings-'));
    const out = run('picture:openings', { OPENINGS_OUT: dir });
    expect(out).toMatch(/wrote .*openings\.svg and openings\.png: \d+ bricks in 17 x 9 cells, 31 openings, \d+ pieces cut after a first, \d+ fills/);
    expect(readFileSync(join(dir, 'openings.svg'), 'utf8')).toMatch(/^<svg [^>]*>[\s\S]*fill="#1d2226"[\s\S]*<\/svg>\n$/);
    expect(readFileSync(join(dir, 'openings.png')).subarray(1, 4).toString()).toBe('PNG');
  }, 120_000);

  it('npm run shadertoy writes the snippet', () => {
    const out = run('shadertoy');
    expect(out).toContain('stochastic-wall.shadertoy.glsl');
    const toy = readFileSync(join(root, 'dist', 'stochastic-wall.shadertoy.glsl'), 'utf8');
    expect(toy).toContain('void mainImage(out vec4 fragColor, in vec2 fragCoord)');
    expect(out).toContain('stochastic-wall.glsl');
    const lib = readFileSync(join(root, 'dist', 'stochastic-wall.glsl'), 'utf8');
    for (const f of ['struct WallParams', 'vec4 wallTile(', 'WallBrick wallBrick(', 'WallBrick wallBrickAt(']) expect(lib).toContain(f);
    expect(lib).not.toMatch(/#include|void main\(|mainImage/);
  });
});
