// The WGSL the package ships has min, max and clamp as selects (src/library/selects.ts):
// the same values as WGSL's built-ins, checked on random nested expressions evaluated with
// WGSL's definitions; every call of the library rewritten, comments untouched.
import { describe, expect, it } from 'vitest';
import { minMaxAsSelects } from '../src/library/selects.js';
import { chunks, library } from '../src/wgsl.js';
import { shaderFiles } from '../scripts/shader-files.js';

// WGSL's definitions (min(a, b) is b when b < a; max(a, b) is b when a < b; clamp is
// min(max(e, lo), hi)), and select(f, t, c): t when c.
const wgsl = {
  min: (a: number, b: number) => (b < a ? b : a),
  max: (a: number, b: number) => (a < b ? b : a),
  clamp: (e: number, lo: number, hi: number) => wgsl.min(wgsl.max(e, lo), hi),
  select: (f: number, t: number, c: boolean) => (c ? t : f),
};
const evaluate = (expr: string, x: number[]) => new Function('min', 'max', 'clamp', 'select', 'x', `return ${expr};`)(wgsl.min, wgsl.max, wgsl.clamp, wgsl.select, x) as number;

/** A random expression of depth up to `depth` over x[0..3], literals and + - *, with min, max and clamp nested. */
function expression(random: () => number, depth: number): string {
  const leaf = () => (random() < 0.5 ? `x[${Math.floor(random() * 4)}]` : ['0.0', '1.0', '1e-5', '0.5'][Math.floor(random() * 4)]!);
  if (depth === 0) return leaf();
  const sub = () => expression(random, depth - 1);
  const r = random();
  if (r < 0.3) return `min(${sub()}, ${sub()})`;
  if (r < 0.6) return `max(${sub()}, ${sub()})`;
  if (r < 0.8) return `clamp(${sub()}, ${sub()}, ${sub()})`;
  return `(${sub()} ${['+', '-', '*'][Math.floor(random() * 3)]} ${sub()})`;
}

function lcg(seed: number): () => number {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

describe('min, max and clamp as selects (the shipped WGSL)', () => {
  it('gives the built-ins’ values on 2,000 random nested expressions, ties and equal operands included', () => {
    const random = lcg(7);
    for (let n = 0; n < 2000; n++) {
      const e = expression(random, 1 + (n % 4));
      const rewritten = minMaxAsSelects(e);
      expect(rewritten).not.toMatch(/\b(min|max|clamp)\(/);
      // Values on a coarse grid, so that ties between operands are common.
      const x = Array.from({ length: 4 }, () => Math.round(random() * 8 - 4) / 4);
      expect(evaluate(rewritten, x), `${e} at ${x.join(', ')}`).toBe(evaluate(e, x));
    }
  });

  it('writes a call as one select per min or max, keeps names and numbers bare and comments as they are', () => {
    expect(minMaxAsSelects('let k = max(h, 1e-5);')).toBe('let k = select(h, 1e-5, h < 1e-5);');
    expect(minMaxAsSelects('min(a + b, v.x)')).toBe('select((a + b), v.x, v.x < (a + b))');
    expect(minMaxAsSelects('clamp(t, 0.0, 1.0)')).toBe('select((select(t, 0.0, t < 0.0)), 1.0, 1.0 < (select(t, 0.0, t < 0.0)))');
    expect(minMaxAsSelects('let a = 1.0; // min(r / 2, 1) stays\nlet b = f(min(x, y));')).toBe('let a = 1.0; // min(r / 2, 1) stays\nlet b = f(select(x, y, y < x));');
    expect(minMaxAsSelects('wallMin(a) + fpmax(b)')).toBe('wallMin(a) + fpmax(b)');
  });

  it('refuses a call it cannot read, naming it', () => {
    expect(() => minMaxAsSelects('min(a, b, c)')).toThrow(/min\( with 3 arguments/);
    expect(() => minMaxAsSelects('max(a, (b)')).toThrow(/no \) closes/);
  });

  it('leaves no min, max or clamp call in the library or its chunks; the commented twins keep them', () => {
    const calls = (text: string) => text.replace(/\/\/.*$/gm, '').match(/\b(min|max|clamp)\(/g)?.length ?? 0;
    expect(calls(library)).toBe(0);
    for (const [name, text] of Object.entries(chunks)) expect(calls(text), name).toBe(0);
    expect(Object.values(shaderFiles('.wgsl')).reduce((n, text) => n + calls(text), 0)).toBeGreaterThan(60);
  });
});
