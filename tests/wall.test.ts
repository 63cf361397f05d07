// The public API: defaults, bad input, the README example, pinned line-length histograms.
import { describe, expect, it } from 'vitest';
import { writeFileSync, mkdtempSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { tmpdir } from 'node:os';
import { pathToFileURL } from 'node:url';
import { createWall } from '../src/index.js';
import { params, solveWindow, runs, histogram, readmeExample } from './helpers.js';

describe('createWall options', () => {
  it('fills in the paper production defaults', () => {
    const w = createWall();
    expect([w.seed, w.colors, w.maxLine]).toEqual([0, 4, 2]);
    expect(createWall({ maxLine: Infinity }).maxLine).toBe(Infinity);
  });

  const bad: [object, RegExp][] = [
    [{ seed: -1 }, /seed must be an integer in \[0, 1048576\]/],
    [{ seed: 1.5 }, /seed must be an integer/],
    [{ seed: 2 ** 20 + 1 }, /seed .*got 1048577/],
    [{ seed: '3' }, /seed must be an integer/],
    [{ colors: 2 }, /colors must be an integer in \[3, 64\]/],
    [{ colors: 65 }, /colors must be an integer in \[3, 64\]/],
    [{ colors: 4.5 }, /colors/],
    [{ maxLine: 0 }, /maxLine must be an integer in \[1, 1048576\] or Infinity/],
    [{ maxLine: 2.5 }, /maxLine/],
    [{ maxLine: -Infinity }, /maxLine/],
    [{ maxLine: NaN }, /maxLine/],
    [{ colours: 4 }, /unknown option "colours": createWall takes seed, colors, maxLine/],
  ];
  for (const [opts, message] of bad) {
    it(`rejects ${JSON.stringify(opts, (_, v) => (typeof v === 'number' && !Number.isFinite(v) ? String(v) : v))}`, () => {
      expect(() => createWall(opts as never)).toThrow(RangeError);
      expect(() => createWall(opts as never)).toThrow(message);
    });
  }

  it('rejects a non-object', () => {
    expect(() => createWall(3 as never)).toThrow(TypeError);
  });
});

describe('queries check their input', () => {
  const w = createWall();
  for (const name of ['h', 'v', 'tile'] as const) {
    it(`${name} takes integer cells within +-2^23`, () => {
      expect(() => w[name](0.5, 0)).toThrow(/i must be an integer in \[-8388608, 8388608\], got 0.5/);
      expect(() => w[name](0, NaN)).toThrow(RangeError);
      expect(() => w[name](0, 2 ** 23 + 1)).toThrow(/j must be an integer/);
      expect(() => w[name](-(2 ** 23), 2 ** 23)).not.toThrow();
    });
  }
  it('brickAt takes finite points with |x|, |y| < 2^23', () => {
    expect(() => w.brickAt(Infinity, 0)).toThrow(/x must be a finite number in \(-8388608, 8388608\), got Infinity/);
    expect(() => w.brickAt(0, NaN)).toThrow(/y must be a finite number/);
    expect(() => w.brickAt(0, -(2 ** 23))).toThrow(RangeError);
    expect(() => w.brickAt(2 ** 23 - 0.5, -(2 ** 23) + 0.5)).not.toThrow();
  });
});

describe('README', () => {
  it.each(['example', 'tileable', 'regions', 'openings'])('runs the %s code block and prints what it says', async (tag) => {
    const { code, expected } = readmeExample(tag);
    const dir = mkdtempSync(join(tmpdir(), 'readme-'));
    const file = join(dir, 'example.ts');
    const lines: string[] = [];
    const src = code.replace("'stochastic-wall'", JSON.stringify(resolve(__dirname, '../src/index.ts')))
      .replaceAll('console.log(', '__log(');
    writeFileSync(file, `const __log = (...a: unknown[]) => (globalThis as any).__readme.push(a.join(' '));\n${src}`);
    (globalThis as unknown as { __readme: string[] }).__readme = lines;
    await import(pathToFileURL(file).href);
    // The comments after each console.log in the README are its expected output.
    expect(lines.length).toBeGreaterThan(0);
    expect(lines).toEqual(expected);
  });
});

describe('line-length histograms (pinned regression)', () => {
  for (const n of [2, 3, 4, 10]) {
    it(`maxLine ${n}, seed 2017, 512 x 512 cells at the origin`, () => {
      const r = runs(solveWindow(params(2017, 4, n), 0, 0, 512, 512));
      expect({
        verticalInColumns: histogram(r.cols[1]!),
        horizontalInRows: histogram(r.rows[0]!),
      }).toMatchSnapshot();
    });
  }
});
