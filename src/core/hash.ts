/**
 * Exact float hash: a Feistel network on the pair (a mod P, b mod Q).
 *
 * Why this shape (docs/PRECISION.md): GLSL ES 3.00 guarantees correctly
 * rounded `+ - *` only, so every intermediate here is a non-negative integer below
 * 2^24 (exact in float32 whatever the compiler fuses or reorders), and every
 * reduction is `t - m*floor(t/m)` followed by a one-step correction, which is exact
 * for |t| + m < 2^24 even when the quotient estimate is one off. Each round adds a
 * quadratic of one lane, u*(u + c), to the other lane (and at most one key lane); the
 * constants c are the largest that keep that sum + m below 2^24 (tests/hash.test.ts).
 * x and y each enter both lanes (mod P and mod Q), so by the CRT the hash has period
 * P*Q = 16 744 463 along either axis. shaders/hash.glsl takes the same steps in the
 * same order; this file uses integer `%`, which gives the same exact values
 * (tests/hash.test.ts replays the float32 steps; e2e/conformance.spec.ts compares).
 */

/** First lane modulus (prime). */
export const P = 4093;
/** Second lane modulus (prime). */
export const Q = 4091;
/**
 * P * Q. Adding it keeps both residues and makes every |x| < 2^23 positive: then
 * `>>> 0` tells V8 the dividend is unsigned, and `%` by a literal becomes a multiply
 * with no sign fix-up (faster than signed `%`: docs/BENCHMARKS.md).
 */
const LIFT = 16744463;

/** Running counts of `hash` and `hashNext` calls, read by `npm run bench` (hash calls per query). */
export const hashCalls = { hash: 0, next: 0 };

declare const __WALL_COUNT_CALLS__: boolean | undefined;
/** Whether to count: the package build defines __WALL_COUNT_CALLS__ false (vite.lib.config.ts), so the counting compiles away there. */
const COUNT = typeof __WALL_COUNT_CALLS__ === 'undefined' || __WALL_COUNT_CALLS__;

/** A hash key: the seed and a domain number, reduced to the two lanes. */
export interface HashKey {
  readonly a: number;
  readonly b: number;
}

/** Largest seed accepted (inclusive). */
export const MAX_SEED = 1 << 20;

/**
 * Key for `seed` in [0, 2^20] and `domain` in [0, 4] (0: tiling, 1 to 4: brick values,
 * one per parity of the brick's cell). Distinct (seed, domain) pairs give distinct keys
 * since seed + domain*(2^20 + 1) < P*Q.
 */
export function hashKey(seed: number, domain: number): HashKey {
  const k = seed + domain * (MAX_SEED + 1);
  return { a: k % P, b: k % Q };
}

/**
 * The hash of integer point (x, y), |x|, |y| < 2^23, packed as a*Q + b in [0, P*Q).
 * Output word 1 of the block hash; `hashNext` gives words 2 and 3.
 */
export function hash(x: number, y: number, key: HashKey): number {
  if (COUNT) hashCalls.hash++;
  const xu = lift(x), yu = lift(y);
  return hashRounds(xu % 4093, yu % 4091, xu % 4091, yu % 4093, key); // literals: V8 turns % by a literal into a multiply
}

/** x + P*Q as an unsigned int32, for |x| < 2^23: what hash reduces (see LIFT). */
export function lift(x: number): number {
  return (x + LIFT) >>> 0;
}

/**
 * The four Feistel rounds of `hash`, from the residues of its point: a = x mod P,
 * b = y mod Q, xb = x mod Q, ya = y mod P. hash.glsl does both steps in one function;
 * here they are split so that a scan over a region (brick.ts) reduces each column and
 * each row once, not once per cell (the same values, so the same hash).
 */
export function hashRounds(a: number, b: number, xb: number, ya: number, key: HashKey): number {
  b = ((b + a * (a + 1) + key.b) >>> 0) % 4091;
  a = ((a + b * (b + 3) + ya) >>> 0) % 4093;
  b = ((b + a * (a + 5) + xb) >>> 0) % 4091;
  a = ((a + b * (b + 7) + key.a) >>> 0) % 4093;
  return a * 4091 + b;
}

/** The next word of the same hash stream: one more Feistel round on a packed word. */
export function hashNext(word: number): number {
  if (COUNT) hashCalls.next++;
  let a = ((word >>> 0) / 4091) | 0;
  let b = word - a * 4091;
  b = ((b + a * (a + 2)) >>> 0) % 4091;
  a = ((a + b * (b + 9)) >>> 0) % 4093;
  return a * 4091 + b;
}

const INV = Float64Array.from({ length: 4097 }, (_, m) => (m === 0 ? 0 : 1 / m));

/**
 * floor(t / m) for integers t in [0, 2^24) and m in [1, 4096], exact and branch-free:
 * in float64, t * (1/m) is within 2^-28 of t/m, and every fraction below an integer
 * is at least 1/m >= 2^-12 away from it, so adding 2^-20 before truncating lands on
 * the right side. (hash.glsl, in float32, corrects its estimate instead: same values.)
 */
export function quotient(t: number, m: number): number {
  return (t * INV[m]! + 9.5367431640625e-7) | 0;
}

/**
 * A value in [0, 1) from a packed word, exact in float32 and float64 alike:
 * (a*4096 + b) / 2^24 with b < 4091, so it lies in [0, 0.99925].
 */
export function unitFloat(word: number): number {
  const a = (word / Q) | 0;
  const b = word - a * Q;
  return (a * 4096 + b) / 16777216;
}
