// The WGSL twins of shaders/: each GLSL function has its WGSL twin of the same name,
// the tables and constants come from the TypeScript, the hash stays float-only, and the
// package's strings are the files without comments.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { P, Q } from '../src/core/hash.js';
import { CHECKERBOARD_VERTICAL } from '../src/core/solver.js';
import { expectAlternatives } from './helpers.js';
import { constantsWgsl, withGeneratedWgsl } from '../src/library/constants.js';
import { stripComments } from '../src/library/include.js';
import { VIEWS } from '../src/library/views.js';
import { threadParameter } from '../src/library/wgsl.js';
import { DAPPING_KINDS, PAIRS_MAX_LINE } from '../src/core/dapping.js';
import { PALETTE_MAX, SHADING_FEATURES, SHADING_FIELDS, packShading, presets } from '../src/core/shading.js';
import * as wgsl from '../src/wgsl.js';
import { createTileableWall, createWall, door, openingsTable } from '../src/index.js';
import { SHADERS_DIR, shaderFiles } from '../scripts/shader-files.js';
import { edgeMapGlsl } from '../src/library/maps.js';

const dir = SHADERS_DIR;
const read = shaderFiles;
const glsl = read('.glsl');
const chunks = withGeneratedWgsl(read('.wgsl'), { comments: true });
const code = (text: string) => text.replace(/\/\/.*$/gm, '');

describe('shaders/*.wgsl, the twins of shaders/*.glsl', () => {
  it('every GLSL chunk of the library has a WGSL twin, and every GLSL function its WGSL function of the same name', () => {
    // view.glsl and shadertoy.glsl are mains of their own, not library chunks.
    const library = Object.keys(glsl).filter((n) => n !== 'view' && n !== 'shadertoy').sort();
    expect(Object.keys(chunks).filter((n) => n !== 'constants').sort()).toEqual(library);
    for (const name of library) {
      const functions = (text: string, re: RegExp) => [...new Set([...code(text).matchAll(re)].map((m) => m[1]))].sort();
      const g = functions(glsl[name]!, /^(?:\w+) (wall\w+)\(/gm);
      // WGSL-only: wallHas, and wallOpeningLookup (the table a parameter, WGSL having no #ifdef: brick.glsl's wallLaid holds its steps).
      expect(functions(chunks[name]!, /^fn (wall\w+)\(/gm).filter((f) => f !== 'wallHas' && f !== 'wallOpeningLookup'), name).toEqual(g);
    }
  });

  it('every function has the same parameters in both languages: names, order and types', () => {
    const params = (list: string) => {
      const out: string[] = [];
      let depth = 0, part = '';
      for (const ch of list) {
        if (ch === '<') depth++;
        if (ch === '>') depth--;
        if (ch === ',' && depth === 0) (out.push(part), (part = ''));
        else part += ch;
      }
      return [...out, part].map((p) => p.trim()).filter(Boolean);
    };
    // A GLSL type as its WGSL twin spells it; an out or inout parameter is a pointer there, or the value the WGSL returns.
    const twin = (t: string) => ({ float: 'f32', int: 'i32', uint: 'u32', bool: 'bool', vec2: 'vec2f', vec3: 'vec3f', vec4: 'vec4f', ivec2: 'vec2i', mat4: 'mat4x4f' })[t] ?? t;
    const signatures = (text: string, re: RegExp, parse: (p: string) => [string, string]) =>
      new Map([...code(text).matchAll(re)].map((m) => [m[1]!, params(m[2]!).map(parse)] as const));
    let compared = 0;
    for (const name of Object.keys(chunks).filter((n) => n !== 'constants')) {
      const g = signatures(glsl[name]!, /^\w+ (wall\w+)\(([^)]*)\)\s*\{/gm, (p) => {
        const words = p.split(/\s+/).filter((w) => !['in', 'out', 'inout', 'const', 'highp', 'mediump'].includes(w));
        const arr = /\[(\w+)\]$/.exec(words[1]!);
        return [words[1]!.replace(/\[\w+\]$/, ''), arr ? `array<${twin(words[0]!)}, ${arr[1]}>` : twin(words[0]!)];
      });
      const w = signatures(chunks[name]!, /^fn (wall\w+)\(([^)]*)\)/gm, (p) => {
        const [n, t] = p.split(/:\s*/) as [string, string];
        return [n, t.replace(/^ptr<function, (.*)>$/, '$1')];
      });
      for (const [fn, gp] of g) {
        expect(w.get(fn), `${name}: ${fn}`).toEqual(gp);
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(60);
  });

  it('the generated <constants> hold the alternatives of solver.ts and the hash moduli, which solver.wgsl and hash.wgsl read', () => {
    const uints = (name: string) => new RegExp(`const ${name} = (?:vec4u\\()?([^;]*?)\\)?;`).exec(chunks.constants!)![1]!.split(',').map((v) => Number(v.trim().replace(/u$/, '')));
    expectAlternatives(uints('WALL_ALT_COUNTS')[0]!, [...uints('WALL_ALT_LOW'), ...uints('WALL_ALT_HIGH')]);
    expect(chunks.constants).toContain(`const WALL_CHECKERBOARD_VERTICAL = ${CHECKERBOARD_VERTICAL};`);
    expect(chunks.constants).toContain(`const WALL_P = ${P}.0;\nconst WALL_Q = ${Q}.0;`);
    expect(code(chunks.solver!)).toMatch(/WALL_ALT_COUNTS/);
    expect(code(chunks.solver!)).not.toMatch(/array</);
  });

  it('hashes with floats only: no integer type, bit operation, sin, fract or % in hash.wgsl', () => {
    expect(code(chunks.hash!)).not.toMatch(/\b(i32|u32|vec\du|vec\di)\b|<<|>>|[&|^%](?![&|])|\bsin\b|\bfract\b/);
  });

  it('no chunk takes a derivative (WGSL allows them only in uniform control flow): the caller passes the footprint', () => {
    for (const [name, text] of Object.entries(chunks)) expect(code(text), name).not.toMatch(/\b(dpdx|dpdy|fwidth)\w*\s*\(/);
  });

  it('no file defines a view id, a dapping kind, a feature bit or the no-limit value by hand: they come from <constants>', () => {
    for (const [name, text] of Object.entries(read('.wgsl'))) expect(code(text), name).not.toMatch(/const\s+WALL_(VIEW_|KIND_|FEATURE_|NO_LIMIT|PAIRS_MAX_LINE|SHADING_SLOTS|P\b|Q\b|ALT|CHECKERBOARD)/);
    expect(() => withGeneratedWgsl({ constants: '' }, { comments: true })).toThrow(/shaders\/constants.wgsl would shadow the generated chunk <constants>/);
  });
});

describe('the generated WGSL <constants>', () => {
  const text = constantsWgsl();
  it('gives each view, dapping kind and feature its index in the TypeScript lists', () => {
    VIEWS.forEach((v, id) => expect(text).toContain(`const WALL_VIEW_${v.toUpperCase()}: i32 = ${id};`));
    DAPPING_KINDS.forEach((k, id) => expect(text).toContain(`const WALL_KIND_${k.toUpperCase()}: f32 = ${id}.0;`));
    expect(text).toContain(`const WALL_PAIRS_MAX_LINE: f32 = ${PAIRS_MAX_LINE}.0;`);
    SHADING_FEATURES.forEach((f, bit) => expect(text).toMatch(new RegExp(`const WALL_FEATURE_[A-Z_]+: u32 = ${1 << bit}u;\\n`)));
  });

  it('declares one WallShading member per field and constructs every preset from its packed floats, exactly', () => {
    expect(text).toContain(`const WALL_SHADING_SLOTS: u32 = ${packShading(presets.castle).length / 4}u;`);
    for (const f of SHADING_FIELDS) expect(text).toContain(f.floats === 16 ? `${f.name}: array<vec4f, ${PALETTE_MAX}>,` : `${f.name}: ${f.floats === 3 ? 'vec3f' : 'f32'},`);
    for (const [name, p] of Object.entries(presets)) {
      const fn = new RegExp(`fn wallPreset${name[0]!.toUpperCase()}${name.slice(1)}\\(\\) -> WallShading \\{\\n  return wallShadingFromSlots\\(array<vec4f, WALL_SHADING_SLOTS>\\(([\\s\\S]*?)\\)\\);`).exec(text);
      expect(fn, name).not.toBeNull();
      const literals = fn![1]!.replace(/vec4f\(|\)/g, '').split(',').map((v) => Math.fround(Number(v.trim().replace(/f$/, ''))));
      expect(literals, name).toEqual([...packShading(p)]);
    }
  });
});

describe('stochastic-wall/wgsl', () => {
  it('ships each chunk without its comments, and a library with every chunk once, no include and no entry point', () => {
    for (const name of Object.keys(read('.wgsl'))) expect(stripComments((wgsl as unknown as Record<string, string>)[name]!), name).toBe(stripComments(readFileSync(join(dir, `${name}.wgsl`), 'utf8')));
    expect(wgsl.constants).toBe(stripComments(constantsWgsl()));
    expect(wgsl.library).not.toMatch(/#include|@(compute|vertex|fragment)|@group|@binding/);
    expect(wgsl.library.match(/^fn wallQuotientInv\(/gm)).toHaveLength(1);
    expect(wgsl.library.match(/^struct WallShading \{/gm)).toHaveLength(1);
  });
});

describe("docs/WGSL.md's API block", () => {
  it('declares what the WGSL library defines, signature by signature', () => {
    const doc = readFileSync(join(__dirname, '..', 'docs', 'WGSL.md'), 'utf8');
    const block = /```wgsl\n([\s\S]*?)```/.exec(doc)![1]!;
    const library = wgsl.library.replace(/\s+/g, ' ');
    const declarations = block.split('\n').map((l) => l.replace(/\/\/.*$/, '').trim()).filter(Boolean);
    expect(declarations.length).toBe(6);
    for (const d of declarations) expect(library).toContain(d.replace(/;$/, '').replace(/\s+/g, ' '));
    for (const field of ['rect: vec4f,', 'cell: vec2f,', 'corner: vec2f,', 'random: f32,', 'uv: vec2f,', 'distance: f32,']) expect(chunks.brick).toContain(field);
  });
});

describe('withOpenings: the WGSL library reading a wall laid around openings', () => {
  const laid = createWall({ seed: 4, openings: [...door({ x: 1, y: 0, width: 1.2, height: 2.4, jambs: true }), { x0: 4, y0: 1, x1: 5, y1: 1.5, kind: 'stone' }] });
  const table = openingsTable(laid)!;
  it('binds the table as a texture at the group and binding asked for, its mask and probes overrides; or writes it in as a constant array of the exact floats', () => {
    const bound = wgsl.withOpenings(wgsl.library, { group: 2, binding: 7 });
    expect(bound).toContain('@group(2) @binding(7) var wallOpenings: texture_2d<f32>;');
    expect(bound).toMatch(/override WALL_OPENING_MASK: i32 = 1;\noverride WALL_OPENING_PROBES: i32 = 1;/);
    expect(bound).toContain('return wallOpeningLookup(k, origin, local, WALL_OPENING_MASK, WALL_OPENING_PROBES);');
    expect(wgsl.withConstants(bound, { WALL_OPENING_MASK: table.slots - 1, WALL_OPENING_PROBES: table.probes })).toContain(`const WALL_OPENING_MASK: i32 = ${table.slots - 1};`);
    const constant = wgsl.withOpenings(wgsl.library, { table });
    expect(constant).not.toContain('@binding');
    const data = /const wallOpeningsData = array<vec4f, (\d+)>\(([^;]*)\);/.exec(constant)!;
    expect(Number(data[1])).toBe(table.texels);
    const floats = [...data[2]!.replace(/vec4f/g, "").matchAll(/-?\d+(\.\d+)?(e[+-]?\d+)?/g)].map((m) => Math.fround(Number(m[0])));
    expect(floats).toEqual([...table.data.subarray(0, 4 * table.texels)]);
    expect(constant).toContain(`return wallOpeningLookup(k, origin, local, ${table.slots - 1}, ${table.probes});`);
    // The library without it reads no table: wallLaid keeps the brick.
    expect(wgsl.library).not.toContain('wallOpenings');
  });

  it('refuses a bad binding, a text that is not the library (or has it twice), and a table too long to write into a shader', () => {
    expect(() => wgsl.withOpenings(wgsl.library, { group: -1, binding: 0 })).toThrow('withOpenings group must be an integer in [0, 1023], got -1');
    expect(() => wgsl.withOpenings(wgsl.library, { group: 0, binding: 1.5 })).toThrow('withOpenings binding must be an integer in [0, 1023], got 1.5');
    expect(() => wgsl.withOpenings('fn main() {}', { group: 0, binding: 0 })).toThrow('withOpenings takes the WGSL library');
    expect(() => wgsl.withOpenings(wgsl.withOpenings(wgsl.library, { table }), { table })).toThrow('withOpenings takes the WGSL library');
    // A tileable wall's table is keyed by the cell modulo its period: the text must name cells so, for that period (withTileable), and an unbounded wall's must not.
    const tiled = createTileableWall({ width: 8, height: 8, seed: 4, openings: [{ x0: 1, y0: 1, x1: 2, y1: 3, kind: 'hole' }] });
    expect(openingsTable(tiled)!.period).toEqual([8, 8]);
    expect(table.period).toBe(null);
    expect(() => wgsl.withOpenings(wgsl.library, { table: openingsTable(tiled)! })).toThrow(new RangeError("withOpenings: this table is a tileable wall's (8 x 8 cells), but the text draws the unbounded wall: make it withTileable of the wall the openings were laid on, first"));
    const other = createTileableWall({ width: 8, height: 12, seed: 4 });
    expect(() => wgsl.withOpenings(wgsl.withTileable(wgsl.library, { wall: other }), { table: openingsTable(tiled)! })).toThrow("this table is a tileable wall's (8 x 8 cells), but the text draws a tileable wall of 8 x 12 cells");
    expect(() => wgsl.withOpenings(wgsl.withTileable(wgsl.library, { wall: other }), { table })).toThrow("this table is the unbounded wall's, but the text draws a tileable wall of 8 x 12 cells");
    expect(wgsl.withOpenings(wgsl.withTileable(wgsl.library, { wall: tiled }), { table: openingsTable(tiled)! })).toContain('const wallOpeningsData');
    const street = createWall({ openings: Array.from({ length: 400 }, (_, k) => ({ x0: 3 * k + 0.3, y0: 0.2, x1: 3 * k + 1.4, y1: 2.1 })) });
    expect(() => wgsl.withOpenings(wgsl.library, { table: openingsTable(street)! })).toThrow(/^openings: the table of this wall is \d+ texels, and withOpenings writes it into the shader, which takes at most 4096/);
  });
});

describe('withTileable: the WGSL library drawing a tileable wall from its edge map', () => {
  const wall = createTileableWall({ width: 12, height: 8, seed: 3, colors: 5, maxLine: 3 });
  it('reads the map from a bound texture or a constant array of its texels, names cells modulo the period, and leaves the solver unused', () => {
    const bound = wgsl.withTileable(wgsl.library, { wall, group: 1, binding: 4 });
    expect(bound).toContain('@group(1) @binding(4) var wallEdgeMap: texture_2d<u32>;');
    expect(bound).toContain('return textureLoad(wallEdgeMap, at, 0);');
    for (const text of [bound, wgsl.withTileable(wgsl.library, { wall })]) {
      expect(text).toContain('const wallEdgeBlocks = vec2f(6.0, 4.0);');
      expect(text).toContain('fn wallSolveBlock(b: vec2f, t: WallTiling) -> WallBlock {\n  return wallEdgeBlock(b, t);\n}');
      expect(text).toContain('return vec2f(wallMod(cell.x, 2.0 * wallEdgeBlocks.x), wallMod(cell.y, 2.0 * wallEdgeBlocks.y));');
    }
    const constant = wgsl.withTileable(wgsl.library, { wall });
    expect(constant).not.toContain('@binding');
    const data = /const wallEdgeData = array<u32, (\d+)>\(([^;]*)\);/.exec(constant)!;
    expect(Number(data[1])).toBe(3 * 6 * 4);
    // Texel k holds slots 4k .. 4k + 3 of the blocks, its bytes r, g, b, a from the lowest: the texture's texels in order.
    const words = data[2]!.split(',').map((v) => Number(v.trim().replace(/u$/, '')));
    const bytes = words.flatMap((w) => [w & 255, (w >>> 8) & 255, (w >>> 16) & 255, w >>> 24]);
    expect(bytes).toEqual([...wall.blocks]);
    expect(constant).toContain('return (vec4u(wallEdgeData[at.y * 18 + at.x]) >> vec4u(0u, 8u, 16u, 24u)) & vec4u(255u);');
    // The GLSL twin for a host that binds nothing: the same words.
    const glsl = edgeMapGlsl(wall, 'test');
    expect(glsl).toContain('#define wallEdgeBlocks vec2(6.0, 4.0)');
    expect(glsl).toContain(`const uint wallEdgeData[72] = uint[72](${words.map((w) => `${w}u`).join(', ')});`);
  });

  it('refuses what is not a tileable wall, a bad binding, a text that is not the library (or has it twice), and a period too large to write in', () => {
    expect(() => wgsl.withTileable(wgsl.library, { wall: createWall({ seed: 3 }) as never })).toThrow('withTileable wall.width must be an even integer');
    expect(() => wgsl.withTileable(wgsl.library, { wall: null as never })).toThrow('withTileable wall must be a tileable wall (createTileableWall\'s), got null');
    expect(() => wgsl.withTileable(wgsl.library, { wall, group: 0 })).toThrow('withTileable binding must be an integer in [0, 1023], got undefined');
    expect(() => wgsl.withTileable(wgsl.library, { wall, seed: 1 } as never)).toThrow('unknown option "seed": withTileable takes wall, group, binding');
    expect(() => wgsl.withTileable('fn main() {}', { wall })).toThrow('withTileable takes the WGSL library');
    expect(() => wgsl.withTileable(wgsl.withTileable(wgsl.library, { wall }), { wall })).toThrow('withTileable takes the WGSL library');
    const large = createTileableWall({ width: 130, height: 128, seed: 1 });
    expect(() => wgsl.withTileable(wgsl.library, { wall: large })).toThrow('withTileable: a 130 x 128 period has 4160 blocks, over the 4096 (a 128 x 128-cell period) an edge map written into the shader holds; bind it as a texture, or take a smaller period');
    expect(wgsl.withTileable(wgsl.library, { wall: large, group: 0, binding: 3 })).toContain('const wallEdgeBlocks = vec2f(65.0, 64.0);');
  });
});

describe('threadParameter (how /tsl passes its openings table down the WGSL library)', () => {
  const text = `@group(0) @binding(3) var tex: texture_2d<f32>;
fn leaf(k: i32) -> vec4f {
  return textureLoad(tex, vec2i(k, 0), 0);
}
fn middle(a: f32, b: vec2f) -> f32 {
  return leaf(i32(a)).x + leaf(i32(b.x + f32(leaf(1).y))).y;
}
fn apart(a: f32) -> f32 {
  return a * 2.0;
}
fn top() -> f32 {
  return middle(apart(1.0), vec2f(0.0)) + apart(2.0);
}`;
  it('drops the binding and passes the texture to every function that reads it, through every caller, and to none else', () => {
    const { text: out, takers } = threadParameter(text, 'tex', 'texture_2d<f32>');
    expect([...takers].sort()).toEqual(['leaf', 'middle', 'top']);
    expect(out).not.toContain('@group');
    expect(out).toContain('fn leaf(k: i32, tex: texture_2d<f32>) -> vec4f');
    expect(out).toContain('fn middle(a: f32, b: vec2f, tex: texture_2d<f32>) -> f32');
    expect(out).toContain('fn top(tex: texture_2d<f32>) -> f32');
    expect(out).toContain('fn apart(a: f32) -> f32');
    // Nested calls too: each call of a taker gains the argument, inside another's arguments included.
    expect(out).toContain('return leaf(i32(a), tex).x + leaf(i32(b.x + f32(leaf(1, tex).y)), tex).y;');
    expect(out).toContain('return middle(apart(1.0), vec2f(0.0), tex) + apart(2.0);');
  });
  it('threads the callers written apart, given the library\'s takers', () => {
    const lib = threadParameter(text, 'tex', 'texture_2d<f32>');
    const caller = threadParameter('fn wrapper(x: f32) -> f32 {\n  return top() + x;\n}', 'tex', 'texture_2d<f32>', lib.takers);
    expect(caller.text).toBe('fn wrapper(x: f32, tex: texture_2d<f32>) -> f32 {\n  return top(tex) + x;\n}');
  });
});
