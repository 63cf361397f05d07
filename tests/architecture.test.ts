// The house (docs/CONTRIBUTING.md, "Folders"): each folder of src/ means one thing, and
// imports run one way, down the layers below. An entry module (src/*.ts, one per
// subpath) is imported by nothing inside src/, so no folder imports a module above it.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, posix, relative } from 'node:path';

const src = join(__dirname, '..', 'src');

/** Each folder of src/ and the layer it sits on: a folder imports only from layers below its own (and from itself). */
const LAYERS: Readonly<Record<string, number>> = {
  core: 0, // the wall: tiling, dapping, bricks, the look's options, the input checks
  tileable: 1, // the tileable wall: its period, the torus construction, the option that reads it
  baselines: 2, // the paper's comparison algorithms, nothing the package ships
  library: 2, // the shader library as strings: chunks, generated constants, includes, ShaderToy
  materials: 3, // engine-free material options, bake plan, colliders, points
  path: 3, // a wall built along a path: its layout, mesh arrays and colliders, engine-free
  render: 4, // the twgl.js renderer
  three: 4, // three.js WebGLRenderer materials and bake
  tsl: 5, // three.js WebGPURenderer: node materials and bake
  babylon: 4, // Babylon.js: the material plugin (GLSL, WebGL2 Engine)
  r3f: 6, // react-three-fiber: the material classes as elements (React imported by types only)
  playground: 6, // the Vite app
};

/** Every .ts file under `dir`, relative to src/ with forward slashes. */
function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sources(path);
    return name.endsWith('.ts') ? [relative(src, path).split('\\').join('/')] : [];
  });
}

/** The relative imports of a source file (static, dynamic and `export ... from`), as paths relative to src/. */
function importsOf(file: string, text: string): string[] {
  const specs = [...text.matchAll(/(?:\bfrom\s*|\bimport\s*\(\s*|^\s*import\s+)['"](\.{1,2}\/[^'"?]+)/gm)].map((m) => m[1]!);
  return specs.map((s) => posix.normalize(posix.join(posix.dirname(file), s)).replace(/\.js$/, '.ts'));
}

/** The folder of a path relative to src/: its first segment, or 'entry' for src/*.ts, or 'outside' above src/. */
function folderOf(path: string): string {
  if (path.startsWith('../')) return 'outside';
  return path.includes('/') ? path.split('/')[0]! : 'entry';
}

/** The import rule broken by `file` importing `target` (both relative to src/), or null. */
function brokenRule(file: string, target: string): string | null {
  const from = folderOf(file), to = folderOf(target);
  if (to === 'outside') return /^\.\.\/shaders\/[\w-]+\.(glsl|wgsl)$/.test(target) && from === 'library' ? null : `${file} imports ${target}, outside src/ (only library/ reads shaders/)`;
  if (from === to) return null;
  if (from === 'entry') return to === 'playground' ? `${file} (an entry module) imports the playground` : null;
  if (to === 'entry') return `${file} imports the entry module ${target}: a folder imports the folders it builds on, never a module above it`;
  const a = LAYERS[from], b = LAYERS[to];
  if (a === undefined || b === undefined) return `${file} imports ${target}: folder ${a === undefined ? from : to} is not in LAYERS (tests/architecture.test.ts, docs/CONTRIBUTING.md)`;
  return b < a ? null : `${file} (${from}, layer ${a}) imports ${target} (${to}, layer ${b}): imports run down the layers only`;
}

/** A cycle in a directed graph given as adjacency sets, or null. */
function findCycle(graph: ReadonlyMap<string, ReadonlySet<string>>): string[] | null {
  const state = new Map<string, 1 | 2>();
  const path: string[] = [];
  const visit = (n: string): string[] | null => {
    if (state.get(n) === 2) return null;
    if (state.get(n) === 1) return [...path.slice(path.indexOf(n)), n];
    state.set(n, 1);
    path.push(n);
    for (const m of graph.get(n) ?? []) {
      const c = visit(m);
      if (c) return c;
    }
    path.pop();
    state.set(n, 2);
    return null;
  };
  for (const n of graph.keys()) {
    const c = visit(n);
    if (c) return c;
  }
  return null;
}

describe('the import graph of src/', () => {
  const files = sources(src);
  const edges = files.flatMap((file) => importsOf(file, readFileSync(join(src, file), 'utf8')).map((target) => [file, target] as const));

  it('finds the imports it checks (a parser that found none would pass anything)', () => {
    expect(files.length).toBeGreaterThan(60);
    expect(edges.length).toBeGreaterThan(200);
    expect(edges).toContainEqual(['render/programs.ts', 'library/glsl.ts']);
    expect(edges).toContainEqual(['library/glsl.ts', '../shaders/hash.glsl']);
    expect(new Set(files.map(folderOf))).toEqual(new Set([...Object.keys(LAYERS), 'entry']));
  });

  it('every import resolves to a file of src/ or shaders/', () => {
    const known = new Set(files);
    for (const [file, target] of edges) if (!target.startsWith('../shaders/')) expect(known, `${file} imports ${target}`).toContain(target);
  });

  it('imports run down the layers: no folder imports an entry module or a folder on its layer or above', () => {
    expect(edges.map(([f, t]) => brokenRule(f, t)).filter(Boolean)).toEqual([]);
  });

  it('no cycle between folders, and none between files', () => {
    const byFolder = new Map<string, Set<string>>(), byFile = new Map<string, Set<string>>();
    for (const [f, t] of edges) {
      const a = folderOf(f), b = folderOf(t);
      if (a !== b) byFolder.set(a, (byFolder.get(a) ?? new Set()).add(b));
      byFile.set(f, (byFile.get(f) ?? new Set()).add(t));
    }
    expect(findCycle(byFolder)).toBeNull();
    expect(findCycle(byFile)).toBeNull();
  });

  it('the rules refuse what they should (checked on made-up imports)', () => {
    expect(brokenRule('render/programs.ts', 'glsl.ts')).toMatch(/entry module/);
    expect(brokenRule('core/wall.ts', 'materials/options.ts')).toMatch(/down the layers/);
    expect(brokenRule('render/renderer.ts', 'three/material.ts')).toMatch(/down the layers/);
    expect(brokenRule('three/material.ts', '../shaders/hash.glsl')).toMatch(/only library/);
    expect(brokenRule('index.ts', 'playground/main.ts')).toMatch(/playground/);
    expect(brokenRule('tsl/material.ts', 'three/bake.ts')).toBeNull();
    expect(findCycle(new Map([['a', new Set(['b'])], ['b', new Set(['c'])], ['c', new Set(['a'])]]))).toEqual(['a', 'b', 'c', 'a']);
    expect(findCycle(new Map([['a', new Set(['b'])], ['b', new Set<string>()]]))).toBeNull();
  });
});
