/**
 * Procedural dapping (paper §4.3), read at block level as docs/ALGORITHM.md
 * explains: the printed cell condition i % n == j % n only forces a block's left column
 * and bottom row, which lets runs of 15+ tiles through.
 *
 * A block (bx, by) = (floor(i/2), floor(j/2)) is a checkerboard block when
 * (bx - by) mod P == 0; in it every pair of opposite outer edges differs (case 0000,
 * whose two alternatives are the two checkerboards of Fig. 15). Between two diagonals
 * lie 2P - 2 free cells, so a row or column meets at most 2P - 2 free cells plus one
 * tile of each checkerboard: P = n/2 for even n. For odd n, P = (n + 1)/2 and every
 * checkerboard is the same one, so one of those two end tiles always breaks the run.
 * P = 1 (n = 1, 2) makes every block a checkerboard; adjacent blocks then both force
 * the edge row between them, so the edges of odd block rows (j % 4 == 2) and odd block
 * columns avoid both even neighbours (h_d2 / v_d2), whose edges stay free.
 */

/**
 * The dapping kinds: 'none', the §4.2 general solution (maxLine Infinity); 'pairs', for
 * maxLine up to PAIRS_MAX_LINE; 'diagonal' beyond. A kind's index is its id in GLSL
 * (WALL_KIND_* and WALL_DAPPING_KIND, generated from this list by src/library/constants.ts).
 */
export const DAPPING_KINDS = /* @__PURE__ */ Object.freeze(['none', 'pairs', 'diagonal'] as const);
/** The largest maxLine dapped by pairs (P = 1: every block a checkerboard). */
export const PAIRS_MAX_LINE = 2;

/** How a wall limits its line length. */
export interface Dapping {
  readonly kind: (typeof DAPPING_KINDS)[number];
  /** Blocks between checkerboard diagonals (1 for 'pairs', 0 for 'none'). */
  readonly period: number;
  /** True when every checkerboard is the one with a vertical bottom-left tile (odd n). */
  readonly fixedType: boolean;
}

/** The dapping for a maximum line length `maxLine` (an integer >= 1, or Infinity). */
export function dappingFor(maxLine: number): Dapping {
  if (maxLine === Infinity) return { kind: 'none', period: 0, fixedType: false };
  const odd = maxLine % 2 === 1;
  if (maxLine <= PAIRS_MAX_LINE) return { kind: 'pairs', period: 1, fixedType: odd };
  return { kind: 'diagonal', period: odd ? (maxLine + 1) / 2 : maxLine / 2, fixedType: odd };
}

/** The GLSL id of the dapping kind of `maxLine` (its index in DAPPING_KINDS). */
export function dappingKind(maxLine: number): number {
  return DAPPING_KINDS.indexOf(dappingFor(maxLine).kind);
}

/** True when block (bx, by) is a checkerboard block. */
export function isCheckerboard(d: Dapping, bx: number, by: number): boolean {
  if (d.kind === 'none') return false;
  if (d.kind === 'pairs') return true;
  const r = (bx - by) % d.period;
  return r === 0;
}
