// The GLSL sources: tables equal to the core's, a float-only hash, includes that resolve.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ALTERNATIVES, CHECKERBOARD_VERTICAL } from '../src/core/solver.js';
import { resolveIncludes } from '../src/render/include.js';
import { buildShaderToy } from '../src/render/shadertoy.js';
import { withGenerated } from '../src/render/constants.js';

const dir = join(__dirname, '..', 'shaders');
const chunks = withGenerated(Object.fromEntries(readdirSync(dir).filter((f) => f.endsWith('.glsl')).map((f) => [f.slice(0, -5), readFileSync(join(dir, f), 'utf8')])));
const ints = (name: string) => {
  const m = new RegExp(`${name}\\[\\d+\\] = int\\[\\d+\\]\\(([^;]*)\\);`).exec(chunks.solver!);
  return m![1]!.split(',').map((v) => Number(v.trim()));
};

describe('shaders/', () => {
  it('solver.glsl holds the alternatives of solver.ts', () => {
    expect(ints('WALL_ALT_COUNT')).toEqual(ALTERNATIVES.map((a) => a.length));
    const table = ints('WALL_ALT');
    ALTERNATIVES.forEach((alts, k) => expect(table.slice(3 * k, 3 * k + alts.length)).toEqual([...alts]));
    expect(chunks.solver).toContain(`WALL_CHECKERBOARD_VERTICAL = ${CHECKERBOARD_VERTICAL};`);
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
