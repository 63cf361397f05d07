// Bad input: methods take numbers only, options take their own type or undefined, and
// every message names the argument and formats the value it got without throwing.
import { describe, expect, it } from 'vitest';
import { createWall, type Brick } from '../src/index.js';
import { formatValue } from '../src/core/check.js';

/** Values that are not numbers, each with how its message must show it. */
const NOT_NUMBERS: [unknown, string][] = [
  [null, 'null'],
  [undefined, 'undefined'],
  ['', 'the string ""'],
  ['0x10', 'the string "0x10"'],
  ['5', 'the string "5"'],
  [true, 'true'],
  [[5], 'an array'],
  [new Date(0), 'a Date'],
  [Symbol('s'), 'a symbol'],
  [5n, 'the bigint 5n'],
  [{}, 'an object'],
  [Object.create(null), 'an object'],
  [() => 1, 'a function'],
  [new Proxy({}, { get() { throw new Error('trap'); } }), 'an object'],
];

/** The error `f` throws, or a failure naming what it returned. */
function thrown(f: () => unknown): Error {
  let r: unknown;
  try {
    r = f();
  } catch (e) {
    return e as Error;
  }
  throw new Error(`no error; returned ${JSON.stringify(r)}`);
}

describe('formatValue', () => {
  it('formats every kind of value without throwing', () => {
    for (const [v, text] of NOT_NUMBERS) expect(formatValue(v)).toBe(text);
    expect([1.5, -0, NaN, Infinity, -Infinity].map(formatValue)).toEqual(['1.5', '0', 'NaN', 'Infinity', '-Infinity']);
  });
});

describe('wall methods take numbers only', () => {
  const wall = createWall();
  const out = wall.brickAt(0.5, 0.5);
  const methods: [string, (a: unknown, b: unknown) => unknown, [string, string]][] = [
    ['h', (a, b) => wall.h(a as number, b as number), ['i', 'j']],
    ['v', (a, b) => wall.v(a as number, b as number), ['i', 'j']],
    ['tile', (a, b) => wall.tile(a as number, b as number), ['i', 'j']],
    ['brick', (a, b) => wall.brick(a as number, b as number), ['i', 'j']],
    ['brickAt', (a, b) => wall.brickAt(a as number, b as number), ['x', 'y']],
    ['brickInto', (a, b) => wall.brickInto(a as number, b as number, out), ['x', 'y']],
  ];
  for (const [name, call, [first, second]] of methods) {
    it(`${name} refuses every non-number, naming the argument and showing the value`, () => {
      for (const [v, text] of NOT_NUMBERS) {
        for (const [args, arg] of [[[v, 0.5], first], [[0.5, v], second]] as const) {
          // Integer methods get integers where the value is good.
          const a = name === 'brickAt' || name === 'brickInto' ? args : args.map((q) => (q === 0.5 ? 0 : q));
          const e = thrown(() => call(a[0], a[1]));
          expect(e).toBeInstanceOf(RangeError);
          expect(e.message.startsWith(`${arg} must be `)).toBe(true);
          expect(e.message.endsWith(`got ${text}`)).toBe(true);
        }
      }
    });
  }

  it('brickInto checks its out record', () => {
    for (const bad of [null, undefined, 3, 'brick', Symbol('out')]) {
      const e = thrown(() => wall.brickInto(0.5, 0.5, bad as unknown as Brick));
      expect(e).toBeInstanceOf(TypeError);
      expect(e.message).toMatch(/^out must be a writable Brick object to fill \(not frozen\), got /);
    }
    expect(wall.brickInto(0.5, 0.5, {} as Brick).id).toBe(out.id);
    // A frozen record is refused before anything is written; a sealed one is filled.
    const frozen = Object.freeze(wall.brickAt(3.5, 3.5));
    expect(() => wall.brickInto(0.5, 0.5, frozen)).toThrow('out must be a writable Brick object to fill (not frozen), got a frozen or revoked object');
    expect(frozen).toEqual(wall.brickAt(3.5, 3.5));
    expect(wall.brickInto(0.5, 0.5, Object.seal(wall.brickAt(3.5, 3.5))).id).toBe(out.id);
    // A field that cannot be written is a TypeError naming out.
    const stubborn = Object.defineProperty(wall.brickAt(3.5, 3.5), 'random', { value: 7, writable: false });
    expect(() => wall.brickInto(0.5, 0.5, stubborn)).toThrow(/^out could not be written: /);
  });
});

describe('createWall options', () => {
  it('reads undefined as the default', () => {
    const w = createWall({ seed: undefined, colors: undefined, maxLine: undefined } as never);
    expect([w.seed, w.colors, w.maxLine]).toEqual([0, 4, 2]);
    expect(createWall(undefined).colors).toBe(4);
  });

  it('refuses null, strings, objects and every other non-number, naming the option', () => {
    for (const name of ['seed', 'colors', 'maxLine']) {
      for (const [v, text] of NOT_NUMBERS) {
        if (v === undefined) continue;
        const e = thrown(() => createWall({ [name]: v } as never));
        expect(e).toBeInstanceOf(RangeError);
        expect(e.message.startsWith(`${name} must be an integer in [`)).toBe(true);
        expect(e.message.endsWith(`got ${text}`)).toBe(true);
      }
    }
  });

  it('refuses an options value that is not a plain object, formatting it safely', () => {
    for (const [v, text] of [[null, 'null'], [3, '3'], ['seed', 'the string "seed"'], [[1], 'an array'], [Symbol('x'), 'a symbol']] as const) {
      const e = thrown(() => createWall(v as never));
      expect(e).toBeInstanceOf(TypeError);
      expect(e.message).toBe(`createWall takes an options object, got ${text}`);
    }
    expect(() => createWall(Object.create(null))).not.toThrow();
  });
});
