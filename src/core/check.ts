/**
 * Input checks shared by the wall and the renderer: each names the parameter, its
 * allowed range and the value it got, and never coerces (a string, a boolean or a
 * Date is refused, not read as a number). Messages format any value without throwing,
 * whatever its prototype.
 */

/** A short description of any value for an error message: never throws. */
export function formatValue(value: unknown): string {
  switch (typeof value) {
    case 'number':
    case 'boolean':
    case 'undefined':
      return String(value);
    case 'string':
      return `the string ${JSON.stringify(value)}`;
    case 'bigint':
      return `the bigint ${value}n`;
    case 'symbol':
      return 'a symbol';
    case 'function':
      return 'a function';
  }
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  try {
    if (value instanceof Date) return 'a Date';
  } catch {
    // A Proxy may throw from its traps: it is still an object.
  }
  return 'an object';
}

/** `value` when it is an integer in [lo, hi]; else a RangeError naming it. */
export function checkInteger(name: string, value: unknown, lo: number, hi: number, extra = ''): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < lo || value > hi) {
    throw new RangeError(`${name} must be an integer in [${lo}, ${hi}]${extra}, got ${formatValue(value)}`);
  }
  return value;
}

/** `value` when it is a number with |value| < limit (so finite); else a RangeError naming it. */
export function checkBelow(name: string, value: unknown, limit: number): number {
  if (typeof value !== 'number' || !(Math.abs(value) < limit)) {
    throw new RangeError(`${name} must be a finite number in (-${limit}, ${limit}), got ${formatValue(value)}`);
  }
  return value;
}

/**
 * Checks that `options` is undefined or a plain object whose keys are all in `known`;
 * returns it (or {}). `what` names the function for the message, `noun` what it takes.
 */
export function checkOptions<T extends object>(what: string, options: T | undefined, known: readonly string[], noun = 'an options object'): Partial<T> {
  if (options === undefined) return {};
  if (typeof options !== 'object' || options === null || Array.isArray(options)) {
    throw new TypeError(`${what} takes ${noun}, got ${formatValue(options)}`);
  }
  for (const k of Object.keys(options)) {
    if (!known.includes(k)) throw new RangeError(`unknown option ${JSON.stringify(k)}: ${what} takes ${known.join(', ')}`);
  }
  return options;
}
