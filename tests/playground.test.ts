// The playground's pure parts: its URL, its line counts, its PNG encoder, its snippets.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createWall, presets, SHADING_FIELDS, type PresetName } from '../src/index.js';
import { chunks } from '../src/glsl.js';
import { packShading } from '../src/core/shading.js';
import { DEFAULTS, decimal, readQuery, writeQuery, type PlaygroundState } from '../src/playground/params.js';
import { countLines, MARGIN } from '../src/playground/lines.js';
import { createPng, crc32 } from '../src/playground/png.js';
import { snippet } from '../src/playground/snippets.js';
import { createUndo } from '../src/playground/undo.js';
import { zip } from '../src/playground/zip.js';
import { laidOpenings, laidWall, OPENING_KINDS, openingNames, openingsCode, readOpenings } from '../src/playground/openings.js';
import { door, windowOpening } from '../src/core/frame.js';
import { decodePng, unzip } from './files.js';
import { shaderToySnippet } from '../src/library/shadertoy.js';
import { VIEWS } from '../src/library/views.js';
import { histogram, params, runs, solveWindow } from './helpers.js';

const state = fc.record({
  seed: fc.integer({ min: 0, max: 2 ** 20 }),
  colors: fc.integer({ min: 3, max: 64 }),
  maxLine: fc.oneof(fc.integer({ min: 1, max: 16 }), fc.constant(Infinity)),
  view: fc.constantFrom(...VIEWS),
  samples: fc.integer({ min: 1, max: 32 }),
  preset: fc.constantFrom(...(Object.keys(presets) as PresetName[])),
  x: fc.double({ min: -(2 ** 23) + 1, max: 2 ** 23 - 1, noNaN: true }),
  y: fc.double({ min: -(2 ** 23) + 1, max: 2 ** 23 - 1, noNaN: true }),
  scale: fc.double({ min: 1, max: 1024, noNaN: true }),
  mortarWidth: fc.double({ min: 0, max: 0.5, noNaN: true }),
  color: fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })),
  weights: fc.array(fc.double({ min: 0.001, max: 1000, noNaN: true }), { minLength: 1, maxLength: 4 }),
  antialias: fc.boolean(),
  tileable: fc.option(fc.record({ width: fc.integer({ min: 9, max: 2048 }).map((k) => 2 * k), height: fc.integer({ min: 9, max: 2048 }).map((k) => 2 * k) }), { nil: null }),
  openings: fc.array(fc.record({
    kind: fc.constantFrom(...OPENING_KINDS),
    x: fc.double({ min: -(2 ** 22), max: 2 ** 22, noNaN: true }),
    y: fc.double({ min: -(2 ** 22), max: 2 ** 22, noNaN: true }),
    width: fc.double({ min: 0.05, max: 64, noNaN: true }),
    height: fc.double({ min: 0.05, max: 64, noNaN: true }),
  }), { maxLength: 4 }),
}).map(({ mortarWidth, color, weights, ...s }): PlaygroundState => ({
  ...s,
  // On a tileable wall the openings lie inside its period (the URL refuses others).
  openings: s.tileable ? s.openings.map((o) => ({ ...o, x: Math.abs(o.x) % 8, y: Math.abs(o.y) % 8, width: Math.min(o.width, 8), height: Math.min(o.height, 8) })) : s.openings,
  shading: { ...presets[s.preset], mortarWidth, mortarColor: color, palette: weights.map((weight, k) => ({ color: presets.castle.palette[k]!.color, weight })) },
}));

describe('the playground URL', () => {
  it('reads back every state it writes, exactly, with no notice', () => {
    fc.assert(fc.property(state, (s) => {
      const back = readQuery(writeQuery(s));
      expect(back.notices).toEqual([]);
      expect(JSON.parse(JSON.stringify(back.state))).toEqual(JSON.parse(JSON.stringify(s)));
      expect(back.state.maxLine).toBe(s.maxLine);
    }), { numRuns: 300 });
  });

  it('writes numbers in plain decimal, which reads back exactly', () => {
    for (const v of [5e-324, 1e-7, -2.5e-10, 1.25e-6, 123.5, 8388607.999]) expect(Number(decimal(v))).toBe(v);
    expect(decimal(1e-7)).toBe('0.0000001');
    expect(decimal(-2.5e-10)).toBe('-0.00000000025');
  });

  it('writes every main parameter, and only the shading fields that differ from the preset', () => {
    expect(writeQuery(DEFAULTS)).toBe('seed=0&colors=4&maxLine=2&view=shaded&samples=1&preset=castle&x=0&y=0&scale=36');
    const q = writeQuery({ ...DEFAULTS, maxLine: Infinity, shading: { ...presets.castle, mortarColor: [0.5, 0.25, 1] } });
    expect(q).toContain('maxLine=off');
    expect(q).toContain('mortarColor=0.5,0.25,1');
    expect(q.split('&')).toHaveLength(10);
    // The filter is written only when it is off.
    expect(writeQuery({ ...DEFAULTS, antialias: false })).toBe('seed=0&colors=4&maxLine=2&view=shaded&samples=1&preset=castle&x=0&y=0&scale=36&antialias=off');
    expect(readQuery('?antialias=off').state.antialias).toBe(false);
    expect(readQuery('?antialias=no').notices).toEqual(['antialias="no" was ignored (antialias must be on or off, got the string "no"); it is on (the default)']);
  });

  it('replaces each bad value by its default and says which parameter and why', () => {
    const { state: s, notices } = readQuery('?seed=abc&maxLine=-3&view=%3Cimg%3E&mortarWidth=2&palette=1,0,0&bogus=1&scale=0.5&x=1e9');
    expect(s).toEqual(DEFAULTS);
    expect(notices).toHaveLength(8);
    expect(notices[0]).toBe('seed="abc" was ignored (seed: "abc" is not a decimal number); it is 0 (the default)');
    expect(notices[1]).toBe('maxLine="-3" was ignored (maxLine must be an integer in [1, 16] or off, got -3); it is 2 (the default)');
    expect(notices.join('\n')).toMatch(/view="<img>" was ignored \(view must be one of shaded, .*got the string "<img>"\)/);
    expect(notices.join('\n')).toContain('x="1e9" was ignored (x: "1e9" is not a decimal number)');
    expect(notices.join('\n')).toContain('scale="0.5" was ignored (scale must be a number of pixels per cell in [1, 1024], got 0.5)');
    expect(notices.join('\n')).toContain("mortarWidth=\"2\" was ignored (shading.mortarWidth must be a number in [0, 0.5], got 2); it is the preset's value");
    expect(notices.join('\n')).toContain('palette="1,0,0" was ignored (palette[0] must be 4 numbers separated by commas');
    expect(notices.join('\n')).toContain('unknown parameter "bogus" was ignored');
    // Thousands of unknown parameters make one notice, and a huge value a short one.
    const many = readQuery(`?${Array.from({ length: 20_000 }, (_, k) => `p${k}=1`).join('&')}&x=${'9'.repeat(300_000)}`).notices;
    expect(many).toHaveLength(2);
    expect(many.join('\n').length).toBeLessThan(2000);
    expect(many.join('\n')).toContain('and 19990 more were ignored');
    expect(many.join('\n')).toContain('(300000 characters)');
  });

  it('says so when a parameter is given twice, and uses the first', () => {
    const { state: s, notices } = readQuery('?seed=3&seed=4&view=bricks');
    expect(s.seed).toBe(3);
    expect(notices).toEqual(['seed was given 2 times: the first, "3", is used and the others were ignored']);
  });

  it('takes a tileable period, checked, and leaves it out when there is none', () => {
    expect(readQuery('?tileable=16x12').state.tileable).toEqual({ width: 16, height: 12 });
    expect(writeQuery({ ...DEFAULTS, tileable: { width: 16, height: 12 } })).toContain('&tileable=16x12');
    expect(writeQuery(DEFAULTS)).not.toContain('tileable');
    // Every maxLine takes every even size in [4, 4096] (the torus construction always succeeds).
    expect(readQuery('?maxLine=8&tileable=4x4096').state.tileable).toEqual({ width: 4, height: 4096 });
    const bad = readQuery('?maxLine=8&tileable=8x4098');
    expect(bad.state.tileable).toBe(null);
    expect(bad.notices[0]).toContain('tileable="8x4098" was ignored (height must be an even integer in [4, 4096]');
    expect(readQuery('?tileable=16').notices[0]).toContain('tileable must be a period "W x H" in cells');
  });

  it('takes a preset and fields over it', () => {
    const { state: s, notices } = readQuery('?preset=magma&mortarGlow=2&palette=1,0,0,1;0,0,1,3');
    expect(notices).toEqual([]);
    expect(s.shading).toEqual({ ...presets.magma, mortarGlow: 2, palette: [{ color: [1, 0, 0], weight: 1 }, { color: [0, 0, 1], weight: 3 }] });
  });
});

describe('the line counts of the view', () => {
  it('equal the runs of the tiling, whole lines, for maxLine 1 to 16 and off; none is longer than n', () => {
    for (const n of [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, Infinity]) {
      const wall = createWall({ seed: 5, colors: 4, maxLine: n });
      const c = countLines(wall, { i0: 10, j0: -30, width: 120, height: 90 });
      // The reference: a window with the margin, runs wholly inside it (tests/helpers.ts).
      const r = runs(solveWindow(params(5, 4, n), 10 - MARGIN, -30 - MARGIN, 120 + 2 * MARGIN, 90 + 2 * MARGIN));
      if (n !== Infinity) {
        expect(c.longest, `n = ${n}`).toBeLessThanOrEqual(n);
        if (n <= 8) expect(c.longest, `n = ${n}`).toBe(n);
        expect(c.cut).toBe(0);
      } else expect(c.longest).toBeGreaterThan(10);
      // Every line counted here is one of the reference's (those wholly in the window).
      const count = (h: Record<number, number>, k: number) => h[k] ?? 0;
      const vRef = histogram(r.cols[1]!), hRef = histogram(r.rows[0]!);
      for (let k = 1; k < c.vertical.length; k++) expect(c.vertical[k]!).toBeLessThanOrEqual(count(vRef, k));
      for (let k = 1; k < c.horizontal.length; k++) expect(c.horizontal[k]!).toBeLessThanOrEqual(count(hRef, k));
    }
  });

  it('count a line once, whichever way it meets the region, by hand on a small case', () => {
    const wall = createWall({ seed: 3, colors: 5, maxLine: Infinity });
    const region = { i0: -4, j0: 7, width: 6, height: 5 };
    const c = countLines(wall, region);
    const vertical = (i: number, j: number) => wall.tile(i, j).orientation === 'vertical';
    const expected: number[] = [0];
    for (let i = region.i0; i < region.i0 + region.width; i++) {
      for (let j = region.j0 - MARGIN; j < region.j0 + region.height; j++) {
        if (!vertical(i, j) || vertical(i, j - 1)) continue; // a line starts here
        let k = 0;
        while (vertical(i, j + k)) k++;
        if (j + k > region.j0) expected[k] = (expected[k] ?? 0) + 1;
      }
    }
    expect(c.vertical.map((v) => v)).toEqual(Array.from({ length: expected.length }, (_, k) => expected[k] ?? 0));
  });

  it('cut a huge region to its central cells, and stay in the domain at its edge', () => {
    const wall = createWall();
    const c = countLines(wall, { i0: 2 ** 23 - 10, j0: -(2 ** 23), width: 5000, height: 40 });
    expect(c.region.width).toBe(768);
    expect(c.region.i0 + c.region.width + MARGIN).toBeLessThanOrEqual(2 ** 23);
    expect(c.region.j0 - MARGIN).toBeGreaterThanOrEqual(-(2 ** 23));
    expect(c.longest).toBe(2);
  });
});

/** A PNG decoded by hand: chunks and their CRCs checked, IDAT inflated, filters undone (0 and 1 only: what the encoder writes). */
describe('the streaming PNG encoder', () => {
  it('writes the rows it is given, strip by strip, as a valid PNG', async () => {
    const width = 37, height = 23;
    const rgba = new Uint8Array(width * height * 4).map((_, k) => (k * 7919 + (k >> 5) * 31) & 255);
    const png = createPng(width, height, 'seed=7&x=<1>', 'rgb8');
    for (let y = 0; y < height; y += 5) {
      const rows = Math.min(5, height - y);
      await png.rows(rgba.subarray(y * width * 4, (y + rows) * width * 4), rows);
    }
    const d = decodePng(new Uint8Array(await (await png.finish()).arrayBuffer()));
    expect([d.width, d.height]).toEqual([width, height]);
    expect(d.text).toBe('Comment\0seed=7&x=<1>');
    for (let p = 0; p < width * height; p++) for (let c = 0; c < 3; c++) expect(d.rgb[3 * p + c]).toBe(rgba[4 * p + c]);
  });

  it('writes 16-bit grey from floats: 65536 levels, rounded and clamped', async () => {
    const width = 300, height = 7;
    const rgba = new Float32Array(width * height * 4).map((_, k) => (k % 4 === 0 ? ((k >> 2) % 301) / 300 + (k % 13 === 0 ? 0.5 : 0) - 0.02 : 9));
    const png = createPng(width, height, 'height', 'grey16');
    await png.rows(rgba.subarray(0, 3 * width * 4), 3);
    await png.rows(rgba.subarray(3 * width * 4), 4);
    const d = decodePng(new Uint8Array(await (await png.finish()).arrayBuffer()));
    expect([d.width, d.height, d.grey.length]).toEqual([width, height, width * height]);
    for (let p = 0; p < width * height; p++) expect(d.grey[p]).toBe(Math.round(Math.min(1, Math.max(0, rgba[4 * p]!)) * 65535));
    expect(new Set(d.grey).size).toBeGreaterThan(256);
  });

  it('refuses too many or too few rows', async () => {
    const png = createPng(2, 2, '', 'rgb8');
    await expect(png.rows(new Uint8Array(48), 3)).rejects.toThrow('the PNG is 2 rows high: 3 rows were given');
    await png.rows(new Uint8Array(16), 1);
    await expect(png.finish()).rejects.toThrow('only 1 were given');
  });
});

describe('the snippets', () => {
  const s: PlaygroundState = { ...DEFAULTS, seed: 7, colors: 5, maxLine: Infinity, view: 'bricks', samples: 4, x: -3.25, y: 8388000.5, scale: 20, preset: 'magma', shading: presets.magma };

  it('carry the current parameters', () => {
    const npm = snippet('npm', s);
    expect(npm).toContain("{ seed: 7, colors: 5, maxLine: Infinity, view: 'bricks', samples: 4, shading: 'magma' }");
    expect(npm).toContain('wall.render({ x: -3.25, y: 8388000.5, scale: 20 * devicePixelRatio })');
    expect(npm).not.toContain('presets');
    const el = snippet('element', s);
    expect(el).toContain('seed="7" colors="5" max-line="Infinity" view="bricks" samples="4" shading="magma" x="-3.25" y="8388000.5" scale="20"');
    // Tiny and huge camera values in plain decimal, which the element's strict reading takes.
    expect(snippet('element', { ...s, x: 1e-7, y: -2.5e-8 })).toContain('x="0.0000001" y="-0.000000025"');
    const toy = snippet('shadertoy', s);
    for (const line of ['#define WALL_VIEW WALL_VIEW_BRICKS', '#define WALL_PRESET wallPresetMagma', '#define WALL_SEED 7.0', '#define WALL_COLORS 5.0', '#define WALL_MAX_LINE WALL_NO_LIMIT', '#define WALL_PIXELS_PER_CELL 20.0', '#define WALL_CELL vec2(-4.0, 8388000.0)', '#define WALL_IN_CELL vec2(0.75, 0.5)', '#define WALL_SAMPLES 4']) {
      expect(toy).toContain(line);
    }
    expect(toy).toContain('#define WALL_ANTIALIAS 1');
  });

  it('carry the filter switched off', () => {
    const off = { ...s, antialias: false };
    expect(snippet('npm', off)).toContain("samples: 4, antialias: false, shading: 'magma' }");
    expect(snippet('element', off)).toContain('samples="4" antialias="false" shading="magma"');
    expect(snippet('shadertoy', off)).toContain('#define WALL_ANTIALIAS 0');
  });

  it('write a changed look as fields over the preset, and in ShaderToy as a constructor of the exact uploaded floats', () => {
    const shading = { ...presets.magma, mortarWidth: 0.1, mortarColor: [0.1, 0.2, 0.3] as const };
    const c = { ...s, shading };
    expect(snippet('npm', c)).toContain("shading: { ...presets.magma, mortarColor: [0.1,0.2,0.3], mortarWidth: 0.1 } }");
    expect(snippet('npm', c)).toContain("import { presets } from 'stochastic-wall';");
    expect(snippet('element', c)).toContain('the changed fields (mortarColor, mortarWidth)');
    const toy = shaderToySnippet(chunks, { ...c, preset: undefined, openings: null });
    expect(toy).toContain('#define WALL_PRESET wallShadingCustom');
    const body = /WallShading wallShadingCustom\(\) \{([\s\S]*?)\}/.exec(toy)![1]!;
    const floats = [...body.matchAll(/(?<![\w.])-?\d+(\.\d+)?(e-?\d+)?/g)].map((m) => Math.fround(Number(m[0])));
    expect(floats).toEqual([...packShading(shading)]);
    expect(toy.indexOf('wallShadingCustom()')).toBeLessThan(toy.indexOf('void mainImage'));
  });

  it('fail loudly if the ShaderToy text loses a #define it sets', () => {
    expect(() => shaderToySnippet({ ...chunks, shadertoy: chunks.shadertoy!.replace('#define WALL_SEED', '#define WALL_SEEDS') }, { ...s, openings: null })).toThrow('the ShaderToy snippet has no #define WALL_SEED');
  });
});

it('SHADING_FIELDS all have a URL form', () => {
  for (const f of SHADING_FIELDS) {
    const q = `?preset=castle&${f.name}=${f.floats === 16 ? '0.5,0.5,0.5,1' : f.floats === 3 ? '0.5,0.5,0.5' : String(f.max)}`;
    expect(readQuery(q).notices, f.name).toEqual([]);
  }
});

describe('undo and redo', () => {
  const at = (seed: number, x = 0): PlaygroundState => ({ ...DEFAULTS, seed, x });

  it('walks back and forth over any sequence of changes, keeping the camera it is given', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: 0, max: 5 }), { maxLength: 30 }), fc.array(fc.boolean(), { maxLength: 40 }), (seeds, moves) => {
      const u = createUndo({ limit: 100, burstMs: 0 });
      // The states a user made, one change each (repeats of a value are no change).
      const made: number[] = [0];
      let s = at(0), t = 0;
      for (const seed of seeds) {
        const next = at(seed, s.x + 1);
        u.record(s, next, (t += 10));
        if (seed !== made.at(-1)) made.push(seed);
        s = next;
      }
      let k = made.length - 1;
      for (const back of moves) {
        const to = back ? u.undo(s) : u.redo(s);
        if (back ? k === 0 : k === made.length - 1) expect(to).toBeNull();
        else {
          k += back ? -1 : 1;
          expect(to!.seed).toBe(made[k]);
          expect(to!.x).toBe(s.x);
          s = to!;
        }
        expect(u.canUndo).toBe(k > 0);
        expect(u.canRedo).toBe(k < made.length - 1);
      }
    }));
  });

  it('takes a burst as one step, not the camera, and drops the redo on a new change', () => {
    const u = createUndo({ limit: 100, burstMs: 500 });
    u.record(at(0), at(0, 5), 0);
    expect(u.canUndo).toBe(false);
    u.record(at(0), at(1), 1000);
    u.record(at(1), at(2), 1200);
    u.record(at(2), at(3), 1600);
    expect(u.undo(at(3))!.seed).toBe(0);
    expect(u.canUndo).toBe(false);
    expect(u.redo(at(0))!.seed).toBe(3);
    u.undo(at(3));
    u.record(at(0), at(9), 5000);
    expect(u.canRedo).toBe(false);
    // Other fields at once: a step of their own (the preset, then reset all, within 100 ms).
    u.record(at(9), { ...at(9), colors: 7 }, 5100);
    u.record({ ...at(9), colors: 7 }, { ...at(9), colors: 7, shading: { ...DEFAULTS.shading, jitter: 0.9 } }, 5150);
    u.record({ ...at(9), colors: 7, shading: { ...DEFAULTS.shading, jitter: 0.9 } }, { ...at(9), colors: 7, shading: { ...DEFAULTS.shading, jitter: 0.8 } }, 5200);
    expect(u.undo(at(0))!.shading.jitter).toBe(DEFAULTS.shading.jitter);
    expect(u.undo(at(0))!.colors).toBe(DEFAULTS.colors);
    expect(u.undo(at(0))!.seed).toBe(0);
  });

  it('keeps at most limit steps, and checks its options', () => {
    const u = createUndo({ limit: 3, burstMs: 0 });
    for (let k = 0; k < 10; k++) u.record(at(k), at(k + 1), k * 10);
    let s = at(10), steps = 0;
    for (let to = u.undo(s); to; to = u.undo(s)) (s = to), steps++;
    expect([steps, s.seed]).toEqual([3, 7]);
    expect(() => createUndo({ limit: 0, burstMs: 0 })).toThrow(new RangeError('limit must be an integer in [1, 10000], got 0'));
    expect(() => createUndo({ limit: 5, burstMs: NaN })).toThrow(new RangeError('burstMs must be a finite number of milliseconds >= 0, got NaN'));
  });
});

describe('the zip of a material set', () => {
  it('stores each file whole, named in UTF-8, with its CRC-32', async () => {
    const files = [
      { name: 'stochastic-wall-7-albedo-64x32.png', bytes: Uint8Array.from({ length: 1000 }, (_, k) => (k * 31) & 255) },
      { name: 'höhe-16.png', bytes: new Uint8Array(0) },
      { name: 'c.bin', bytes: Uint8Array.from({ length: 70000 }, (_, k) => (k * k) & 255) },
    ];
    const read = unzip(new Uint8Array(await zip(files, new Date(2026, 11, 21, 20, 30, 10)).arrayBuffer()));
    expect(read.map((f) => f.name)).toEqual(files.map((f) => f.name));
    read.forEach((f, k) => {
      expect([...f.data]).toEqual([...files[k]!.bytes]);
      expect(f.crc).toBe((crc32(files[k]!.bytes) ^ 0xffffffff) >>> 0);
    });
    // The CRC of a known string, as every zip tool computes it.
    expect((crc32(new TextEncoder().encode('123456789')) ^ 0xffffffff) >>> 0).toBe(0xcbf43926);
  });
});

describe('the playground openings', () => {
  it('read strictly from the URL, each entry named in its error, and laid as the frame helpers dress them', () => {
    const list = readOpenings('door:1,0,1.25,2.5;window:4,1,1,1.25;stone:-2,3,2,0.5;hole:6,0,0.5,0.5');
    expect(list.map((o) => o.kind)).toEqual(['door', 'window', 'stone', 'hole']);
    expect(laidOpenings(list)).toEqual([
      ...door({ x: 1, y: 0, width: 1.25, height: 2.5, jambs: true }),
      ...windowOpening({ x: 4, y: 1, width: 1, height: 1.25 }),
      { x0: -2, y0: 3, x1: 0, y1: 3.5, kind: 'stone' },
      { x0: 6, y0: 0, x1: 6.5, y1: 0.5, kind: 'hole' },
    ]);
    expect(readOpenings('')).toEqual([]);
    expect(() => readOpenings('arch:0,0,1,1')).toThrow('openings[0] must be kind:x,y,width,height with kind one of door, window, stone, hole, got the string "arch:0,0,1,1"');
    expect(() => readOpenings('hole:0,0,1,1;hole:0,0,1e3,1')).toThrow('openings[1].width');
    expect(() => readOpenings('hole:0,0,65,1')).toThrow('openings[0].width must be a number of cells in [0.05, 64], got 65');
    expect(() => readOpenings('hole:0,0,1,0.01')).toThrow('openings[0].height must be a number of cells in [0.05, 64], got 0.01');
    expect(() => readOpenings('hole:8388000,0,1,1')).toThrow('openings[0] must lie on the wall');
    expect(() => readOpenings(Array(257).fill('hole:0,0,1,1').join(';'))).toThrow('openings takes at most 256 entries, got 257');
    // The parts named as the inspector says them, by their index in the wall's openings.
    const names = openingNames(list);
    expect(names.length).toBe(laidOpenings(list).length);
    expect(names[0]).toBe("door 1's hole");
    expect(names.filter((n) => n.startsWith('door 1'))).toEqual(expect.arrayContaining(["door 1's lintel", "door 1's quoin"]));
    expect(names.filter((n) => n.startsWith('window 2'))).toEqual(["window 2's hole", "window 2's lintel", "window 2's sill"]);
    expect(names.slice(-2)).toEqual(['stone 3', 'hole 4']);
  });

  it('lay one wall per list, and the snippets lay the same wall: the npm code run gives the same openings', () => {
    const s = { ...DEFAULTS, seed: 5, openings: readOpenings('door:1,0,1.25,2.5;stone:-2,3,2,0.5') };
    const wall = laidWall(s)!;
    expect(laidWall(s)).toBe(wall);
    expect(laidWall({ ...s, seed: 6 })).not.toBe(wall);
    expect(laidWall({ ...s, openings: [] })).toBeNull();
    const { code, imports } = openingsCode(s);
    expect(imports).toEqual(['createWall', 'door']);
    const run = new Function('createWall', 'door', `return ${code};`) as (c: typeof createWall, d: typeof door) => ReturnType<typeof createWall>;
    expect(run(createWall, door).openings).toEqual(wall.openings);
    const npm = snippet('npm', s);
    expect(npm).toContain("import { createWall, door } from 'stochastic-wall';");
    expect(npm).toContain(`const openings = ${code};`);
    expect(npm).toMatch(/createWallRenderer\(canvas, \{ seed: 5, [^\n]*shading: 'castle', openings \}\);/);
    expect(snippet('element', s)).toContain(`document.querySelector('stochastic-wall').openings = ${code};`);
    expect(snippet('shadertoy', s)).toContain('#define WALL_OPENINGS 1');
    // A tileable wall draws none: no openings in its snippets.
    expect(snippet('npm', { ...s, tileable: { width: 8, height: 8 } })).not.toContain('openings');
  });
});
