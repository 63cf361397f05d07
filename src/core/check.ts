/**
 * Input checks shared by the wall and the renderer: each names the parameter, its
 * allowed range and the value it got, and never coerces (a string, a boolean or a
 * Date is refused, not read as a number). Messages format any value without throwing,
 * whatever its prototype.
 */

/** Longest text a message quotes whole; a longer one is cut, its length said. */
const QUOTED_MAX = 60;

/** `text` quoted for a message (JSON), cut to its first QUOTED_MAX characters when longer, with its length. */
export function quoted(text: string): string {
  return text.length > QUOTED_MAX ? `${JSON.stringify(text.slice(0, QUOTED_MAX))}… (${text.length} characters)` : JSON.stringify(text);
}

/** A short description of any value for an error message: never throws. */
export function formatValue(value: unknown): string {
  switch (typeof value) {
    case 'number':
    case 'boolean':
    case 'undefined':
      return String(value);
    case 'string':
      return `the string ${quoted(value)}`;
    case 'bigint':
      return `the bigint ${value}n`;
    case 'symbol':
      return 'a symbol';
    case 'function':
      return 'a function';
  }
  if (value === null) return 'null';
  try {
    if (Array.isArray(value)) return 'an array';
    if (value instanceof Date) return 'a Date';
  } catch {
    // A Proxy may throw from its traps: it is still an object.
  }
  return 'an object';
}

/** Array.isArray that never throws: false for a revoked Proxy (whose every use throws, so the caller refuses it next). */
export function isArray(value: unknown): boolean {
  try {
    return Array.isArray(value);
  } catch {
    return false;
  }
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

/** The message of anything thrown, for wrapping it: never throws. */
function messageOf(e: unknown): string {
  try {
    return e instanceof Error ? e.message : formatValue(e);
  } catch {
    return 'an unreadable error';
  }
}

/** `value` (`fallback` when undefined) when it is a number `ok` accepts; else a RangeError naming `name` and the `range` allowed. */
export function checkNumber(name: string, value: unknown, fallback: number | undefined, ok: (v: number) => boolean, range: string): number {
  const v = value === undefined ? fallback : value;
  if (typeof v !== 'number' || !ok(v)) throw new RangeError(`${name} must be a number in ${range}, got ${formatValue(v)}`);
  return v;
}

/** `value` (`fallback` when undefined) when it is true or false; else a RangeError naming `name`. */
export function checkBoolean(name: string, value: unknown, fallback: boolean | undefined): boolean {
  const v = value === undefined ? fallback : value;
  if (typeof v !== 'boolean') throw new RangeError(`${name} must be true or false, got ${formatValue(v)}`);
  return v;
}

/**
 * Checks that `options` is undefined or a plain object whose own enumerable keys are all
 * in `known`, and returns a snapshot of them (null prototype, each read once): a field
 * set on Object.prototype is never read, a getter cannot answer twice, and a getter or a
 * Proxy trap that throws is a TypeError naming `what` and the field. `what` names the
 * function for the message, `noun` what it takes.
 */
export function checkOptions<T extends object>(what: string, options: T | undefined, known: readonly string[], noun = 'an options object'): Partial<T> {
  if (options === undefined) return Object.create(null) as Partial<T>;
  let keys: string[];
  try {
    if (typeof options !== 'object' || options === null || Array.isArray(options)) throw new TypeError(`${what} takes ${noun}, got ${formatValue(options)}`);
    keys = Object.keys(options);
  } catch (e) {
    throw e instanceof TypeError && e.message.startsWith(what) ? e : new TypeError(`${what} takes ${noun}; its keys could not be read: ${messageOf(e)}`);
  }
  const out: Record<string, unknown> = Object.create(null);
  for (const k of keys) {
    if (!known.includes(k)) throw new RangeError(`unknown option ${JSON.stringify(k)}: ${what} takes ${known.join(', ')}`);
    out[k] = readField(`${what}: ${k}`, options, k);
  }
  return out as Partial<T>;
}

/** `object[key]` when it is an own property, else undefined; a throwing getter or Proxy trap is a TypeError naming `name`. */
export function readField(name: string, object: object, key: string | number): unknown {
  try {
    return Object.hasOwn(object, key) ? (object as Record<string | number, unknown>)[key] : undefined;
  } catch (e) {
    throw new TypeError(`${name} could not be read: ${messageOf(e)}`);
  }
}

/**
 * The finite numbers `keys` of `value`, an object (`what` takes it as `name`; `hint`
 * after its shape in the TypeError, e.g. ' (a three.js vector)'); RangeError naming
 * `name.key` for a field that is not a finite number.
 */
export function finiteFields(what: string, name: string, value: unknown, keys: readonly string[], hint: string): number[] {
  if (typeof value !== 'object' || value === null) throw new TypeError(`${what} takes ${name}, an { ${keys.join(', ')} } object${hint}, got ${formatValue(value)}`);
  return keys.map((k) => {
    const v = readField(`${name}.${k}`, value, k);
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`${name}.${k} must be a finite number, got ${formatValue(v)}`);
    return v;
  });
}

/**
 * The elements of an array argument `name` as a plain array (own elements only, each
 * read once: a hole or a Proxy trap cannot slip a prototype's value in), or null when
 * `value` is not an array; a trap that throws is a TypeError naming it.
 */
export function ownElements(name: string, value: unknown): unknown[] | null {
  try {
    if (!Array.isArray(value)) return null;
    const n = value.length;
    if (!(n <= 2 ** 16)) return null;
    return Array.from({ length: n }, (_, k) => (Object.hasOwn(value, k) ? value[k] : undefined));
  } catch (e) {
    throw new TypeError(`${name} could not be read: ${messageOf(e)}`);
  }
}

/**
 * `value` when it is an array of `n` numbers in [0, 1] (a colour), as a new array;
 * RangeError naming `name` (`shape` says what it must be) or the element `name[k]`.
 */
export function checkUnitArray(name: string, value: unknown, n: number, shape: string): number[] {
  const v = ownElements(name, value);
  if (!v || v.length !== n) throw new RangeError(`${name} must be ${shape}, got ${formatValue(value)}`);
  return v.map((c, k) => checkNumber(`${name}[${k}]`, c, undefined, (x) => x >= 0 && x <= 1, '[0, 1]'));
}

/** `value` frozen, and everything it holds (every exported table and preset is). */
export function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null) {
    for (const v of Object.values(value)) deepFreeze(v);
    Object.freeze(value);
  }
  return value;
}
