/**
 * Branch-free integer steps for the query path. A brick query meets a dozen data-
 * dependent conditions (equal colours, which side of a line a point lies on) that are
 * true or false at random: as branches, each costs a misprediction about half the time,
 * more than the hashing does (docs/BENCHMARKS.md has the measurement).
 * V8 compiles these bit operations on int32 without a branch. Domain: integers with
 * |a|, |b| < 2^30, so no difference overflows; `same` wants them non-negative (colours).
 */

/** 1 when a === b, else 0; a, b in [0, 2^30). */
export function same(a: number, b: number): number {
  return ((a ^ b) - 1) >>> 31;
}

/** 1 when a < b, else 0. */
export function below(a: number, b: number): number {
  return (a - b) >>> 31;
}

/** `a` when bit is 1, `b` when it is 0 (bit in {0, 1}). */
export function pick(bit: number, a: number, b: number): number {
  return b ^ ((a ^ b) & -bit);
}
