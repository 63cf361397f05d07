// Appendix B: the derived alternatives against the table printed in the paper, and
// every alternative of every case on every outer colouring (nc = 3..6).
import { describe, expect, it } from 'vitest';
import { ALTERNATIVES, caseOf, solveInner, BL, BR, TL, TR } from '../src/core/solver.js';

// Outer edges, named as in the paper, with (i, j) the block's bottom-left cell.
type Outer = 'H(i,j)' | 'H(i+1,j)' | 'H(i,j+2)' | 'H(i+1,j+2)' | 'V(i,j)' | 'V(i,j+1)' | 'V(i+2,j)' | 'V(i+2,j+1)';
// d2 entries: v_d2(V(i,j+1), V(i+2,j+1)), v_d2(V(i,j), V(i+2,j)), h_d2(H(i,j+2), H(i,j)), h_d2(H(i+1,j), H(i+1,j+2)).
type Entry = Outer | 'vd2 top' | 'vd2 bottom' | 'hd2 left' | 'hd2 right';
// Each alternative lists V(i+1,j+1), H(i,j+1), V(i+1,j), H(i+1,j+1), as printed.
const PAPER: Record<string, Entry[][]> = {
  '0000': [['V(i,j+1)', 'H(i,j)', 'V(i+2,j)', 'H(i+1,j+2)'], ['V(i+2,j+1)', 'H(i,j+2)', 'V(i,j)', 'H(i+1,j)']],
  '0001': [['vd2 top', 'H(i,j+2)', 'V(i,j)', 'H(i+1,j+2)'], ['V(i+2,j+1)', 'H(i,j+2)', 'V(i,j)', 'hd2 right'], ['V(i,j+1)', 'hd2 left', 'V(i,j)', 'H(i+1,j+2)']],
  '0010': [['V(i,j+1)', 'H(i,j)', 'vd2 bottom', 'H(i+1,j)'], ['V(i,j+1)', 'H(i,j)', 'V(i+2,j)', 'hd2 right'], ['V(i,j+1)', 'hd2 left', 'V(i,j)', 'H(i+1,j)']],
  '0011': [['V(i,j+1)', 'hd2 left', 'V(i,j)', 'hd2 right'], ['V(i,j+1)', 'H(i,j)', 'vd2 bottom', 'H(i+1,j)'], ['vd2 top', 'H(i,j+2)', 'V(i,j)', 'H(i+1,j+2)']],
  '0100': [['V(i,j+1)', 'hd2 left', 'V(i,j)', 'H(i+1,j)'], ['vd2 top', 'H(i,j+2)', 'V(i,j)', 'H(i+1,j)'], ['V(i,j+1)', 'H(i,j)', 'vd2 bottom', 'H(i+1,j)']],
  '0101': [['V(i,j+1)', 'H(i,j)', 'vd2 bottom', 'H(i+1,j)'], ['V(i+2,j+1)', 'H(i,j+2)', 'V(i,j)', 'hd2 right']],
  '0110': [['vd2 top', 'H(i,j+2)', 'V(i,j)', 'H(i+1,j)'], ['V(i+2,j+1)', 'H(i,j)', 'V(i+2,j)', 'hd2 right']],
  '0111': [['V(i,j+1)', 'hd2 left', 'V(i,j)', 'hd2 right']],
  '1000': [['V(i+2,j+1)', 'H(i,j+2)', 'V(i+2,j)', 'hd2 right'], ['vd2 top', 'H(i,j+2)', 'V(i+2,j)', 'H(i+1,j+2)'], ['V(i+2,j+1)', 'H(i,j+2)', 'vd2 bottom', 'H(i+1,j)']],
  '1001': [['V(i+2,j+1)', 'H(i,j+2)', 'vd2 bottom', 'H(i+1,j)'], ['V(i,j+1)', 'hd2 left', 'V(i,j)', 'H(i+1,j+2)']],
  '1010': [['vd2 top', 'H(i,j+2)', 'V(i+2,j)', 'H(i+1,j+2)'], ['V(i+2,j+1)', 'hd2 left', 'V(i,j)', 'H(i+1,j)']],
  '1011': [['V(i,j+1)', 'hd2 left', 'V(i,j)', 'hd2 right']],
  '1100': [['vd2 top', 'H(i,j+2)', 'vd2 bottom', 'H(i+1,j)'], ['V(i,j+1)', 'hd2 left', 'V(i,j)', 'H(i+1,j)'], ['V(i+2,j+1)', 'H(i,j+2)', 'V(i+2,j)', 'hd2 right']],
  '1101': [['vd2 top', 'H(i,j+2)', 'vd2 bottom', 'H(i+1,j)']],
  '1110': [['vd2 top', 'H(i,j+2)', 'vd2 bottom', 'H(i+1,j)']],
  '1111': [['vd2 top', 'H(i,j+2)', 'vd2 bottom', 'H(i+1,j)'], ['V(i,j+1)', 'hd2 left', 'V(i,j)', 'hd2 right']],
};

// Slot layout of tiling.ts: H(col c, row r) at 2r + c, V(col c, row r) at 6 + 2c + r.
const SLOT: Record<Outer, number> = {
  'H(i,j)': 0, 'H(i+1,j)': 1, 'H(i,j+2)': 4, 'H(i+1,j+2)': 5,
  'V(i,j)': 6, 'V(i,j+1)': 7, 'V(i+2,j)': 10, 'V(i+2,j+1)': 11,
};

/** The printed v_d2 / h_d2, literally: m' in [0, nc - 2). */
function paperD2(m: number, c1: number, c2: number): number {
  const lo = Math.min(c1, c2), hi = Math.max(c1, c2);
  if (m < lo) return m;
  if (m < hi - 1) return m + 1;
  return m + 2;
}

function paperEntry(e: Int8Array, entry: Entry, m: number): number {
  switch (entry) {
    case 'vd2 top': return paperD2(m, e[7]!, e[11]!);
    case 'vd2 bottom': return paperD2(m, e[6]!, e[10]!);
    case 'hd2 left': return paperD2(m, e[4]!, e[0]!);
    case 'hd2 right': return paperD2(m, e[1]!, e[5]!);
    default: return e[SLOT[entry]]!;
  }
}

/** Orientation pattern of the four tiles, or -1 if a tile is invalid (eq. 1, 2). */
function tilesPattern(e: Int8Array, nc: number): number {
  const cells = [
    [e[0], e[2], e[6], e[8]], [e[1], e[3], e[8], e[10]],
    [e[2], e[4], e[7], e[9]], [e[3], e[5], e[9], e[11]],
  ];
  let pattern = 0;
  for (let k = 0; k < 4; k++) {
    const [bottom, top, left, right] = cells[k]!;
    for (const c of cells[k]!) if (!(c! >= 0 && c! < nc)) return -1;
    const vertical = bottom === top && left !== right;
    const horizontal = left === right && bottom !== top;
    if (vertical === horizontal) return -1;
    if (vertical) pattern |= 1 << k;
  }
  return pattern;
}

function* colourings(nc: number): Generator<Int8Array> {
  const e = new Int8Array(12);
  const outer = [0, 1, 4, 5, 6, 7, 10, 11];
  const n = nc ** 8;
  for (let k = 0; k < n; k++) {
    let r = k;
    for (const s of outer) {
      e[s] = r % nc;
      r = Math.floor(r / nc);
    }
    yield e;
  }
}

describe('Appendix B solver', () => {
  it('derives exactly the alternatives printed in the paper, 1 to 3 per case', () => {
    const counts = ALTERNATIVES.map((a) => a.length);
    expect(counts).toEqual([2, 3, 3, 3, 3, 2, 2, 1, 3, 2, 2, 1, 3, 1, 1, 2]);
    // Evaluate the printed formulas on every colouring with 5 colours: each printed
    // alternative must always give valid tiles, with one fixed pattern, and the
    // patterns of a case must be our alternatives.
    const nc = 5;
    const seen = new Map<number, Set<number>[]>();
    for (const e of colourings(nc)) {
      const kase = caseOf(e, 0);
      const printed = PAPER[kase.toString(2).padStart(4, '0')]!;
      const perAlt = seen.get(kase) ?? printed.map(() => new Set<number>());
      seen.set(kase, perAlt);
      printed.forEach((alt, a) => {
        for (let m = 0; m < nc - 2; m++) {
          const s = [9, 2, 8, 3];
          alt.forEach((entry, k) => (e[s[k]!] = paperEntry(e, entry, m)));
          const pattern = tilesPattern(e, nc);
          if (pattern < 0) expect.fail(`case ${kase} alternative ${a}: invalid tile for ${[...e]}`);
          perAlt[a]!.add(pattern);
        }
      });
    }
    for (let kase = 0; kase < 16; kase++) {
      const patterns = seen.get(kase)!.map((set) => {
        expect(set.size).toBe(1);
        return [...set][0]!;
      });
      expect(patterns.sort((a, b) => a - b)).toEqual([...ALTERNATIVES[kase]!]);
    }
  });

  for (const nc of [3, 4, 5, 6]) {
    it(`gives four valid tiles for every outer colouring and every alternative, nc = ${nc}`, () => {
      // Every d2 digit pair is tried for nc <= 4; a spread of them above.
      const digits = nc <= 4 ? nc - 1 : 2;
      let checked = 0;
      for (const e of colourings(nc)) {
        const alts = ALTERNATIVES[caseOf(e, 0)]!;
        for (const pattern of alts) {
          for (let a = 0; a < digits; a++) {
            for (let b = 0; b < digits; b++) {
              solveInner(nc, e, 0, pattern, 6 * (64 * b + a + 7 * (checked % 3)));
              const got = tilesPattern(e, nc);
              if (got !== pattern) expect.fail(`nc ${nc}: colouring ${[...e]} pattern ${pattern} gave ${got}`);
              checked++;
            }
          }
        }
      }
      expect(checked).toBeGreaterThan(nc ** 8);
    });
  }

  it('names cells as the bit layout says', () => {
    expect([BL, BR, TL, TR]).toEqual([1, 2, 4, 8]);
    expect(ALTERNATIVES[0]).toEqual([BR | TL, BL | TR]);
    expect(ALTERNATIVES[15]).toEqual([0, 15]);
  });
});
