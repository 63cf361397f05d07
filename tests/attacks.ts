// The attack values every exported function is held to (tests/attack.test.ts in Node,
// pages/renderer.ts in the browser), and a probe that says, without a test
// framework, where a function took a value it should refuse or refused one it should
// take, or threw anything but a TypeError or RangeError naming the argument.

export const throwing = { get seed() { throw new Error('boom'); } };
const trap = () => { throw new Error('trap'); };
/** A Proxy whose every trap that reads throws. */
export const trapProxy = new Proxy({}, { get: trap, ownKeys: trap, getOwnPropertyDescriptor: trap });
export const arrayProxy = new Proxy([1, 2, 3], { get: trap });
export const revoked = (() => {
  const p = Proxy.revocable({}, {});
  p.revoke();
  return p.proxy;
})();
export const protoKey = JSON.parse('{"__proto__": {"maxLine": 1}}');
/** Values that no number argument takes, and some that some do (-0, 0.5, -1, Infinity). */
export const ATTACKS: unknown[] = [
  NaN, Infinity, -Infinity, -0, 0.5, -1, 2 ** 53, 1e300, -1e-300,
  '3', '', '0x10', ' 7 ', true, false, null, undefined, 10n, Symbol('s'),
  {}, [], [5], [1, 2], new Date(0), () => 3, { valueOf: () => 3 }, { toString: () => '3' }, Object.create(null),
  trapProxy, arrayProxy, revoked, throwing, protoKey,
];
/** The attacks that are not objects (or are arrays): no options object is any of them. */
export const NOT_OBJECTS = ATTACKS.filter((v) => typeof v !== 'object' || v === null || (v !== revoked && Array.isArray(v)));

function describeValue(v: unknown): string {
  try {
    return typeof v === 'symbol' || typeof v === 'bigint' ? String(v) : (JSON.stringify(v) ?? String(v));
  } catch {
    return 'a value';
  }
}

/**
 * One argument over attack values: `valid(v)` says whether v is in the argument's
 * domain; out of it, `call(v)` must throw a TypeError or RangeError whose message names
 * `name`; in it, answer. Returns what went wrong, one line each ([] when nothing did).
 */
export function probe(name: string, call: (v: unknown) => unknown, valid: (v: unknown) => boolean, values: unknown[] = ATTACKS): string[] {
  const wrong: string[] = [];
  for (const v of values) {
    let error: unknown = null;
    try {
      call(v);
    } catch (e) {
      error = e;
    }
    const what = `${name} = ${describeValue(v)}`;
    if (valid(v)) {
      if (error) wrong.push(`${what} is valid, but threw ${String((error as Error)?.message ?? error)}`);
    } else if (!error) wrong.push(`${what} must be refused`);
    else if (!(error instanceof TypeError || error instanceof RangeError)) wrong.push(`${what} threw ${(error as Error)?.name ?? typeof error}: ${String((error as Error)?.message ?? error)}`);
    else if (!error.message.includes(name)) wrong.push(`${what}: the message does not name it: ${error.message}`);
  }
  return wrong;
}

export const isInt = (lo: number, hi: number) => (v: unknown) => typeof v === 'number' && Number.isInteger(v) && v >= lo && v <= hi;
export const isBelow = (limit: number) => (v: unknown) => typeof v === 'number' && Math.abs(v) < limit;
export const or = (...ps: ((v: unknown) => boolean)[]) => (v: unknown) => ps.some((p) => p(v));
export const is = (...values: unknown[]) => (v: unknown) => values.some((w) => Object.is(w, v) || (w === 0 && v === 0));
