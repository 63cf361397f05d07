/**
 * The baselines' random source (docs/BASELINES.md): mulberry32, a 32-bit generator in
 * integer arithmetic, so that a baseline's output is a pure function of its seed on
 * every JavaScript engine. The baselines are sequential algorithms (each choice reads
 * the ones before it), where the core's position hash would buy nothing.
 */

/** A generator: each call gives the next integer in [0, 2^32). */
export type Random = () => number;

/** The generator for `seed` (any integer). */
export function createRandom(seed: number): Random {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (t ^ (t >>> 14)) >>> 0;
  };
}

/** An integer in [0, n), n < 2^32. */
export function below(random: Random, n: number): number {
  return Math.floor((random() / 2 ** 32) * n);
}

/** A colour in [0, colors) other than a and b (which may be equal), each allowed colour equally likely. */
export function otherColour(random: Random, colors: number, a: number, b = a): number {
  const lo = Math.min(a, b), hi = Math.max(a, b);
  let c = below(random, colors - (lo === hi ? 1 : 2));
  if (c >= lo) c++;
  if (hi !== lo && c >= hi) c++;
  return c;
}
