// Typed text (playground fields, element attributes): plain decimal only, and the message quotes what was typed.
import { describe, expect, it } from 'vitest';
import { parseField } from '../src/core/parse.js';

describe('parseField', () => {
  it('reads plain decimal numbers', () => {
    expect(['4', ' 12 ', '+3', '-7', '2.5', '.5', '10.'].map((t) => parseField('seed', t))).toEqual([4, 12, 3, -7, 2.5, 0.5, 10]);
    expect(['Infinity', 'inf', 'OFF', 'none'].map((t) => parseField('maxLine', t, true))).toEqual([Infinity, Infinity, Infinity, Infinity]);
  });

  it('refuses hex, exponents, Infinity where no limit is not allowed, and empty fields, quoting the text', () => {
    for (const t of ['0x10', '1e309', '1e3', '1_000', '', ' ', 'four', '--1', '9'.repeat(400), 'Infinity', 'NaN']) {
      expect(() => parseField('colors', t)).toThrow(new RangeError(`colors: ${JSON.stringify(t)} is not a decimal number`));
    }
    expect(() => parseField('maxLine', '-inf', true)).toThrow('maxLine: "-inf" is not a decimal number, or Infinity for no limit');
  });
});
