// Hash and hashNext calls per brick query, for npm run bench: bundled apart from
// bench/bricks.ts with the counters on (bricks.ts is timed with them compiled away).
import { hashCalls } from '../src/core/hash.js';
import { wallWithTable } from '../src/core/wall.js';

/** Calls per brickInto over `queries` queries at the points (xs, ys), cycled, on a wall of maxLine (table made 2^tableBits wide when given). */
export function callsPerQuery(maxLine: number, tableBits: number | undefined, xs: Float64Array, ys: Float64Array, queries: number): [number, number] {
  const wall = wallWithTable({ seed: 1, maxLine }, tableBits);
  const out = wall.brickAt(0.5, 0.5);
  hashCalls.hash = hashCalls.next = 0;
  for (let k = 0; k < queries; k++) {
    const p = k % xs.length;
    wall.brickInto(xs[p]!, ys[p]!, out);
  }
  return [hashCalls.hash / queries, hashCalls.next / queries];
}
