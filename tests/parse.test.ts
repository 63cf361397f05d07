// Typed text (playground fields, element attributes): plain decimal only, and the message quotes what was typed.
import { describe, expect, it } from 'vitest';
import { parseField } from '../src/core/parse.js';

describe('parseField', () => {
  it('reads plain decimal numbers', () => {
    expect(['4', ' 12 ', '+3', '-7', '2.5', '.5', '10.'].map((t) => parseField('seed', t))).toEqual([4, 12, 3, -7, 2.5, 0.5, 10]);
    expect(['Infinity', 'inf', 'OFF', 'none'].map((t) => parseField('maxLine', t, true))).toEqual([Infinity, Infinity, Infinity, Infinity]);
  });

  it('refuses hex, exponents, Infinity where no limit is not allowed, and empty fields, quoting the text', () => {
    for (const t of ['0x10', '1e309', '1e3', '1_000', '', ' ', 'four', '--1', 'Infinity', 'NaN']) {
      expect(() => parseField('colors', t)).toThrow(new RangeError(`colors: ${JSON.stringify(t)} is not a decimal number`));
    }
    // A long text is quoted cut short, its length said (a 300,000-digit field makes a short message).
    expect(() => parseField('colors', '9'.repeat(400))).toThrow(new RangeError(`colors: "${'9'.repeat(60)}"… (400 characters) is not a decimal number`));
    expect(() => parseField('x', '9'.repeat(300_000))).toThrow(/^x: "9{60}"… \(300000 characters\) is not a decimal number$/);
    expect(() => parseField('maxLine', '-inf', true)).toThrow('maxLine: "-inf" is not a decimal number, or Infinity for no limit');
  });
});
