// The GLSL sources: tables equal to the core's, a float-only hash, includes that resolve.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { CHECKERBOARD_VERTICAL } from '../src/core/solver.js';
import { expectAlternatives } from './helpers.js';
import { P, Q } from '../src/core/hash.js';
import { resolveIncludes } from '../src/library/include.js';
import { buildShaderToy } from '../src/library/shadertoy.js';
import { constantsChunk, withGenerated } from '../src/library/constants.js';
import { VIEWS } from '../src/library/views.js';
import { shaderFiles } from '../scripts/shader-files.js';
import { DAPPING_KINDS, PAIRS_MAX_LINE, dappingFor, dappingKind } from '../src/core/dapping.js';

const dir = join(__dirname, '..', 'shaders');
const chunks = withGenerated(shaderFiles('.glsl'), { comments: true });
const uints = (name: string) => {
  const m = new RegExp(`const u(?:int|vec4) ${name} = (?:uvec4\\()?([^;]*?)\\)?;`).exec(chunks.constants!);
  return m![1]!.split(',').map((v) => Number(v.trim().replace(/u$/, '')));
};

describe('shaders/', () => {
  it('the generated <constants> hold the alternatives of solver.ts and the hash moduli, which solver.glsl and hash.glsl read', () => {
    expectAlternatives(uints('WALL_ALT_COUNTS')[0]!, [...uints('WALL_ALT_LOW'), ...uints('WALL_ALT_HIGH')]);
    expect(chunks.constants).toContain(`const int WALL_CHECKERBOARD_VERTICAL = ${CHECKERBOARD_VERTICAL};`);
    expect(chunks.constants).toContain(`const float WALL_P = ${P}.0;\nconst float WALL_Q = ${Q}.0;`);
    expect(chunks.solver).toMatch(/WALL_ALT_COUNTS/);
    expect(chunks.solver!.replace(/\/\/.*$/gm, '')).not.toMatch(/\[\d*\]\s*=|int\[/);
    expect(chunks.hash).toMatch(/#include <constants>/);
  });

  it('hashes with floats only: no int, uint, bit operations, sin or mod() in hash.glsl', () => {
    const code = chunks.hash!.replace(/\/\/.*$/gm, '');
    expect(code).not.toMatch(/\b(u?int|uvec\d|ivec\d)\b|<<|>>|[&|^](?![&|])|\bsin\b|\bfract\b|\bmod\s*\(/);
  });

  it('resolves includes once each and fails loudly on a missing chunk', () => {
    const src = resolveIncludes(chunks.brick!, chunks);
    expect(src).not.toMatch(/#include/);
    expect(src.match(/^float wallQuotient\(/gm)).toHaveLength(1);
    expect(() => resolveIncludes('#include <nope>\n', chunks)).toThrow(/#include <nope> in source: no such chunk \(have: brick, colour, /);
  });

  it('builds a self-contained ShaderToy snippet with mainImage, iResolution, iTime and iMouse', () => {
    const toy = buildShaderToy(chunks);
    expect(toy).not.toMatch(/#include|#version|^\s*(uniform|out|precision)\b/m);
    expect(toy).toMatch(/void mainImage\(out vec4 fragColor, in vec2 fragCoord\)/);
    for (const u of ['iResolution', 'iTime', 'iMouse']) expect(toy).toContain(u);
  });
});

describe('derivatives outside branches (WGSL makes it a compile error)', () => {
  const derivative = /\b(dFdx|dFdy|fwidth|dpdx|dpdy)\s*\(/;
  it('no chunk of the library takes a derivative: the caller passes the footprint', () => {
    for (const [name, text] of Object.entries(chunks)) expect(text.replace(/\/\/.*$/gm, ''), name).not.toMatch(derivative);
  });
  it("three.js's and Babylon's shaders take them only in straight-line code, before any loop or branch: wallProjections and wallPerturb", () => {
    const source = ['three/chunks.ts', 'three/material.ts', 'three/bake.ts', 'materials/fragment.ts', 'babylon/plugin.ts', 'babylon/bake.ts'].map((f) => readFileSync(join(__dirname, '..', 'src', f), 'utf8')).join('\n');
    const functions = [...source.matchAll(/^(?:vec[234]|float|void|WallFragment|WallProjections) (\w+)\([^)]*\) \{\n([\s\S]*?)^\}/gm)];
    const taking = functions.filter((m) => derivative.test(m[2]!)).map((m) => m[1]);
    expect(taking).toEqual(['wallProjections', 'wallPerturb']);
    for (const m of functions.filter((f) => taking.includes(f[1]))) {
      // The preprocessor's #if picks code at compile time: not control flow.
      const code = m[2]!.replace(/^\s*#.*$/gm, '');
      const lastDerivative = Math.max(...[...code.matchAll(new RegExp(derivative, 'g'))].map((d) => d.index!));
      const firstFlow = code.search(/\b(if|for|while)\b|\?/);
      expect(firstFlow < 0 || lastDerivative < firstFlow, `${m[1]}: a derivative after control flow`).toBe(true);
    }
    // The surface and the views are filtered over wallProjections' derivatives, taken before their loops
    // (wallFragment's, wallShaderMaterial's, and the Babylon plugin's at the top of main).
    expect(source.match(/wallProjections\(\);/g)).toHaveLength(3);
    expect(source).toMatch(/'#include <normal_fragment_maps>', 'normal = wallPerturb\(/);
  });
});

describe('include guards', () => {
  it('every chunk but the two mains (view, shadertoy) is wrapped in #ifndef WALL_<NAME>_GLSL ... #endif', () => {
    for (const [name, text] of Object.entries(chunks)) {
      if (name === 'view' || name === 'shadertoy') continue;
      const code = text.replace(/^\/\/.*\n/gm, '');
      const guard = `WALL_${name.toUpperCase()}_GLSL`;
      expect(code.startsWith(`#ifndef ${guard}\n#define ${guard}\n`), name).toBe(true);
      expect(code.trimEnd().endsWith('#endif'), name).toBe(true);
    }
  });
});

describe('what both languages share has one definition', () => {
  it('no file of shaders/ defines a view id, a dapping kind, the no-limit value, a hash modulus or a solver table by hand', () => {
    for (const f of readdirSync(dir).filter((n) => n.endsWith('.glsl'))) {
      const code = readFileSync(join(dir, f), 'utf8').replace(/\/\/.*$/gm, '');
      expect(code, f).not.toMatch(/(const\s+(int|float)\s+|#define\s+)WALL_(VIEW_|KIND_|NO_LIMIT|PAIRS_MAX_LINE|P\b|Q\b|ALT|CHECKERBOARD)/);
    }
  });

  it('the generated <constants> chunk gives each view and dapping kind its index in the TypeScript lists', () => {
    const text = constantsChunk();
    VIEWS.forEach((v, id) => expect(text).toContain(`const int WALL_VIEW_${v.toUpperCase()} = ${id};`));
    DAPPING_KINDS.forEach((k, id) => expect(text).toContain(`#define WALL_KIND_${k.toUpperCase()} ${id}`));
    for (const n of [1, 2, 3, 10, Infinity]) expect(DAPPING_KINDS[dappingKind(n)]).toBe(dappingFor(n).kind);
    expect(text).toContain(`#define WALL_PAIRS_MAX_LINE ${PAIRS_MAX_LINE}.0`);
    expect(() => withGenerated({ constants: '' }, { comments: true })).toThrow(/shadow the generated chunk <constants>/);
  });
});

describe('comments cite this repository', () => {
  const files = (d: string): string[] => readdirSync(d, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? files(join(d, e.name)) : [join(d, e.name)]));
  const root = join(__dirname, '..');
  const sources = ['src', 'shaders', 'scripts', 'bench'].flatMap((d) => files(join(root, d))).filter((f) => /\.(ts|glsl|wgsl|mjs)$/.test(f));

  it('no source cites ../shared/, and every docs/ file cited exists', () => {
    for (const f of sources) {
      const text = readFileSync(f, 'utf8');
      expect(text, f).not.toContain('../shared');
      for (const m of text.matchAll(/docs\/([\w-]+\.md)/g)) expect(readdirSync(join(root, 'docs')), `${f} cites docs/${m[1]}`).toContain(m[1]);
    }
    expect(readdirSync(join(root, 'docs'))).toEqual(expect.arrayContaining(['ALGORITHM.md', 'PRECISION.md']));
  });

  it('no comment of src/ or shaders/ holds a machine-specific timing (those live in docs/BENCHMARKS.md)', () => {
    for (const f of sources.filter((p) => !p.includes(`${join(root, 'bench')}`))) {
      const comments = [...readFileSync(f, 'utf8').matchAll(/\/\/.*$|\/\*[\s\S]*?\*\//gm)].map((m) => m[0]).join('\n');
      expect(comments, f).not.toMatch(/\d\s*(ns|ms)\b|this machine|\d+% faster/);
    }
  });
});

describe("docs/GLSL.md's API block", () => {
  it('declares what the library defines, signature by signature', () => {
    const doc = readFileSync(join(__dirname, '..', 'docs', 'GLSL.md'), 'utf8');
    const block = /```glsl\n([\s\S]*?)```/.exec(doc)![1]!;
    const library = resolveIncludes('#include <shading>', chunks).replace(/\s+/g, ' ');
    const declarations = block.split('\n').map((l) => l.replace(/\/\/.*$/, '').trim()).filter(Boolean);
    expect(declarations.length).toBe(10);
    for (const d of declarations) expect(library).toContain(d.replace(/;$/, '').replace(/\s+/g, ' '));
    for (const field of ['vec4 rect;', 'vec2 cell;', 'vec2 corner;', 'float random;', 'vec2 uv;', 'float distance;']) expect(chunks.brick).toContain(field);
    for (const field of ['vec3 albedo;', 'float height;', 'vec3 normal;', 'float roughness;', 'vec3 emission;', 'float stone;']) expect(chunks.surface).toContain(field);
  });
});
