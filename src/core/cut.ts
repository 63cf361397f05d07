/**
 * A stone cut square to the openings laid over it, as a mason cuts one to a jamb: what
 * is left of a rectangle outside some others (cutters), split into rectangles (pieces)
 * by joints drawn from the cutters' corners, the slivers thinner than minPiece joined to
 * a piece beside them or given to the opening as mortar (fills). Pure and deterministic:
 * the same rectangle, cutters and surroundings give the same pieces in the same order
 * wherever it is asked. Why no four stones ever meet at a point: docs/OPENINGS.md.
 */

/** A rectangle [x0, x1) x [y0, y1). */
export interface Rect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** A cutter: a rectangle and the opening it belongs to. */
export interface Cutter extends Rect {
  readonly opening: number;
}

/** A piece of a cut rectangle: a stone (fill false), or a sliver given as mortar to opening `opening` (-1 for a stone). */
export interface Piece extends Rect {
  fill: boolean;
  opening: number;
}

/** A direction a joint runs from a cutter's corner. */
type Direction = 'north' | 'east' | 'south' | 'west';

/** A joint: a segment from a cutter's corner (x, y) to (x1, y1), axis-aligned; `forced` where every way of its corner was blocked and it was drawn anyway. */
export interface Joint {
  x: number;
  y: number;
  x1: number;
  y1: number;
  forced?: boolean;
}

/**
 * What a cut knows of the stone's surroundings: whether a joint outside the stone ends
 * at a point on its side (a corner of the wall's bricks, or of an opening's part), the
 * first-round joints of the neighbours across its west and south sides, and where those
 * across its east and north sides are stuck (see joints()). Without it (an opening cut
 * by the ones laid over it), nothing outside is known.
 */
export interface Surroundings {
  /** Whether a joint of what lies outside `r` ends at (x, y) on r's side: a corner of the wall's brick there or of an opening part. */
  cornerAt(x: number, y: number): boolean;
  /** Whether the neighbour across r's west or south side draws a first-round joint (north or east) that ends at (x, y), on that side. */
  neighbourEnds(x: number, y: number): boolean;
  /** Whether the neighbour across r's east or north side is stuck at a corner with one of its ways ending at (x, y), r's naive first round drawn. */
  stuckAt(x: number, y: number): boolean;
}

const NOTHING: Surroundings = { cornerAt: () => false, neighbourEnds: () => false, stuckAt: () => false };

/** The quadrants around a point, counter-clockwise from north-east, as [east, north] sides; arm k runs between quadrants k and k + 1. */
const QUADRANTS = [[true, true], [false, true], [false, false], [true, false]] as const;

/** Whether the quadrant `q` of point (x, y) (its cell on that side, half-open) lies in rectangle c. */
function inQuadrant(c: Rect, x: number, y: number, east: boolean, north: boolean): boolean {
  const inX = east ? c.x0 <= x && x < c.x1 : c.x0 < x && x <= c.x1;
  const inY = north ? c.y0 <= y && y < c.y1 : c.y0 < y && y <= c.y1;
  return inX && inY;
}

/**
 * The corners of the free region (r outside the cutters) that need a joint: the points
 * with exactly one of their four quadrants covered, and that one by a cutter (outside r
 * counts as covered). The joint runs along one of the two directions away from the
 * covered quadrant: `first` the one preferred (north, or east where north is not one),
 * `second` the other.
 */
function reflexCorners(r: Rect, cutters: readonly Rect[]) {
  const seen = new Set<string>(), out: { x: number; y: number; first: Direction; second: Direction }[] = [];
  for (const c of cutters) {
    for (const [x, y] of [[c.x0, c.y0], [c.x1, c.y0], [c.x0, c.y1], [c.x1, c.y1]] as const) {
      if (x < r.x0 || x > r.x1 || y < r.y0 || y > r.y1 || seen.has(`${x},${y}`)) continue;
      seen.add(`${x},${y}`);
      const covered = QUADRANTS.map(
        ([east, north]) => !inQuadrant(r, x, y, east, north) || cutters.some((d) => inQuadrant(d, x, y, east, north)),
      );
      if (covered.filter(Boolean).length !== 1) continue;
      const which = covered.findIndex(Boolean);
      const [east, north] = QUADRANTS[which]!;
      if (!inQuadrant(r, x, y, east, north)) continue; // the covered quadrant is outside r: r's own side
      // The joint runs away from the covered quadrant: covered north-east runs south or west, and so on.
      const v: Direction = north ? 'south' : 'north', h: Direction = east ? 'west' : 'east';
      out.push(v === 'north' ? { x, y, first: 'north', second: h } : h === 'east' ? { x, y, first: 'east', second: 'south' } : { x, y, first: 'west', second: 'south' });
    }
  }
  return out.sort((a, b) => a.y - b.y || a.x - b.x);
}

/**
 * Where a joint from (x, y) along `d` stops: at r's side (`side` true), or at the first
 * cutter it meets (one it enters, or runs along the side of, from that cutter's corner),
 * or the first joint drawn before it that it meets across. The end is one of the
 * numbers compared, never a sum: the pieces' sides are exactly the sides and cuts.
 */
function shoot(r: Rect, cutters: readonly Rect[], drawn: readonly Joint[], x: number, y: number, d: Direction): Joint & { side: boolean } {
  const along = d === 'east' || d === 'west', ahead = d === 'east' || d === 'north';
  const from = along ? x : y, level = along ? y : x;
  let end = along ? (ahead ? r.x1 : r.x0) : ahead ? r.y1 : r.y0, side = true;
  const meet = (at: number, lo: number, hi: number) => {
    if (lo <= level && level <= hi && (ahead ? at > from && at < end : at < from && at > end)) {
      end = at;
      side = false;
    }
  };
  for (const c of cutters) {
    if (along) meet(ahead ? c.x0 : c.x1, c.y0, c.y1);
    else meet(ahead ? c.y0 : c.y1, c.x0, c.x1);
  }
  for (const j of drawn) {
    const vertical = j.x === j.x1;
    if (along && vertical) meet(j.x, Math.min(j.y, j.y1), Math.max(j.y, j.y1));
    if (!along && !vertical) meet(j.y, Math.min(j.x, j.x1), Math.max(j.x, j.x1));
  }
  return along ? { x, y, x1: end, y1: y, side } : { x, y, x1: x, y1: end, side };
}

/** How much of the joints a neighbour draws: its first round as drawn alone ('naive') or yielding to a stuck neighbour ('first'); where its second round is stuck ('stuck'); all of them ('all'). */
export type Round = 'naive' | 'first' | 'stuck' | 'all';

/**
 * The joints of r cut by `cutters`, drawn in two rounds so that two neighbours never end
 * joints at one point of the side they share (docs/OPENINGS.md).
 * - First, from each corner with a way north or east, that way (north where both are;
 *   the other where a corner outside ends at its end, `cornerAt`). A neighbour can draw
 *   these for itself ('naive'). One whose end would leave the neighbour across stuck
 *   (`stuckAt`: both of a corner's ways blocked there) takes its other way if that is
 *   clear ('first').
 * - Then the corners left (ways west or south, or a first-round corner's second way),
 *   each the way whose end on r's side meets neither a corner outside nor a first-round
 *   joint of the neighbour there (`neighbourEnds`). Where both ways are blocked, the
 *   first is drawn, `forced`: its ends are what 'stuck' lists, and cutPieces undoes
 *   the cross at its end.
 * A corner a joint already reaches needs none.
 */
export function joints(r: Rect, cutters: readonly Rect[], around: Surroundings = NOTHING, round: Round = 'all', least = 0): Joint[] {
  const drawn: Joint[] = [], stuck: Joint[] = [];
  // A joint may not end where it would part the fourth way around its end (four things
  // meeting there: a cross), nor on r's side where a joint ends outside.
  const clear = (j: Joint & { side: boolean }, d: Direction) =>
    !crossAt(r, cutters, [...drawn, j], j.x1, j.y1) && (!j.side || (!around.cornerAt(j.x1, j.y1) && !((d === 'west' || d === 'south') && around.neighbourEnds(j.x1, j.y1))));
  const reached = (x: number, y: number) => drawn.some((j) => (j.x === x && j.y === y) || (j.x1 === x && j.y1 === y));
  const leavesStuck = (j: Joint & { side: boolean }) =>
    round !== 'naive' && round !== 'stuck' && j.side && (j.x1 === r.x1 || j.y1 === r.y1) && around.stuckAt(j.x1, j.y1);
  const thin = (j: Joint) => thinBeside(r, cutters, drawn, j, least);
  const later: { x: number; y: number; ways: Direction[] }[] = [];
  for (const c of reflexCorners(r, cutters)) {
    if (c.first === 'west') {
      later.push({ x: c.x, y: c.y, ways: ['west', 'south'] });
      continue;
    }
    if (reached(c.x, c.y)) continue;
    const a = shoot(r, cutters, drawn, c.x, c.y, c.first);
    if (c.second !== 'east') {
      // North-west or south-east: the first-round way, unless it is blocked, leaves a
      // sliver where the other would not, or leaves the neighbour stuck, and the other
      // way (west or south) is clear: then that one, in the second round. Only a way
      // sure to be taken leaves this round, so a neighbour reading it reads what is drawn.
      const other = shoot(r, cutters, drawn, c.x, c.y, c.second);
      const ok = clear(a, c.first);
      if (ok && !(thin(a) && !thin(other)) && !leavesStuck(a)) drawn.push(a);
      else if (clear(other, c.second)) later.push({ x: c.x, y: c.y, ways: [c.second] });
      else if (ok) drawn.push(a);
      else later.push({ x: c.x, y: c.y, ways: [c.second, c.first] });
      continue;
    }
    const b = shoot(r, cutters, drawn, c.x, c.y, 'east');
    const ok = [a, b].filter((j, k) => clear(j, k ? 'east' : 'north') && !leavesStuck(j));
    drawn.push(ok.find((j) => !thin(j)) ?? ok[0] ?? (clear(a, 'north') ? a : { ...a, forced: true }));
  }
  if (round === 'naive' || round === 'first') return drawn;
  for (const c of later) {
    if (reached(c.x, c.y)) continue;
    const tried = c.ways.map((d) => ({ d, j: shoot(r, cutters, drawn, c.x, c.y, d) }));
    const ok = tried.filter((t) => clear(t.j, t.d));
    if (ok.length === 0 && tried.length > 1) stuck.push(...tried.map((t) => t.j).filter((j) => j.side));
    drawn.push((ok.find((t) => !thin(t.j)) ?? ok[0])?.j ?? { ...tried[0]!.j, forced: true });
  }
  return round === 'stuck' ? stuck : drawn;
}

/**
 * Whether the four ways out of point (x, y) of r all part what lies either side: a
 * joint of `drawn` runs that way from it, or the two quadrants beside that way are
 * different things (two cutters, a cutter and free stone, r and outside). Outside r is
 * one thing here: what lies beyond its side is the surroundings' to say.
 */
function crossAt(r: Rect, cutters: readonly Rect[], drawn: readonly Joint[], x: number, y: number): boolean {
  const thing = ([east, north]: readonly [boolean, boolean]) =>
    !inQuadrant(r, x, y, east, north) ? -2 : cutters.findIndex((c) => inQuadrant(c, x, y, east, north));
  const things = QUADRANTS.map(thing);
  // Arm k (north, west, south, east in turn) lies between quadrants k and k + 1.
  const arm = [[0, 1], [-1, 0], [0, -1], [1, 0]] as const;
  return arm.every(([dx, dy], k) => {
    const a = things[k]!, b = things[(k + 1) % 4]!;
    if (a !== b) return true;
    if (a === -2) return false;
    return drawn.some((j) => {
      const vertical = j.x === j.x1;
      if (dx === 0 ? !vertical || j.x !== x : vertical || j.y !== y) return false;
      const lo = dx === 0 ? Math.min(j.y, j.y1) : Math.min(j.x, j.x1), hi = dx === 0 ? Math.max(j.y, j.y1) : Math.max(j.x, j.x1), at = dx === 0 ? y : x;
      return dx + dy > 0 ? lo <= at && at < hi : lo < at && at <= hi;
    });
  });
}

/**
 * Whether joint j leaves a piece thinner than `least` beside it: the nearest parallel
 * side, cut or joint that runs along part of it, on either side, is closer than that.
 */
function thinBeside(r: Rect, cutters: readonly Rect[], drawn: readonly Joint[], j: Joint, least: number): boolean {
  if (least <= 0) return false;
  const horizontal = j.y === j.y1, at = horizontal ? j.y : j.x;
  const lo = horizontal ? Math.min(j.x, j.x1) : Math.min(j.y, j.y1), hi = horizontal ? Math.max(j.x, j.x1) : Math.max(j.y, j.y1);
  const lines: number[] = horizontal ? [r.y0, r.y1] : [r.x0, r.x1];
  for (const c of cutters) if (horizontal ? c.x0 < hi && lo < c.x1 : c.y0 < hi && lo < c.y1) lines.push(...(horizontal ? [c.y0, c.y1] : [c.x0, c.x1]));
  for (const d of drawn) {
    if (horizontal !== (d.y === d.y1)) continue;
    const dlo = horizontal ? Math.min(d.x, d.x1) : Math.min(d.y, d.y1), dhi = horizontal ? Math.max(d.x, d.x1) : Math.max(d.y, d.y1);
    if (dlo < hi && lo < dhi) lines.push(horizontal ? d.y : d.x);
  }
  return lines.some((v) => v !== at && Math.abs(v - at) < least && (horizontal ? v >= r.y0 && v <= r.y1 : v >= r.x0 && v <= r.x1));
}

/** The sorted distinct values of `v`. */
function distinct(v: number[]): number[] {
  v.sort((a, b) => a - b);
  return v.filter((x, k) => k === 0 || x !== v[k - 1]);
}

/**
 * The pieces r's joints and cutters make: the grid of every side, cut and joint
 * coordinate inside r, its free cells joined to their neighbours where no joint lies
 * between (union-find), each group the rectangle it spans.
 */
function piecesFrom(r: Rect, cutters: readonly Rect[], drawn: readonly Joint[]): Rect[] {
  const xs = [r.x0, r.x1], ys = [r.y0, r.y1];
  const inside = (v: number, lo: number, hi: number) => v > lo && v < hi;
  for (const c of cutters) {
    for (const x of [c.x0, c.x1]) if (inside(x, r.x0, r.x1)) xs.push(x);
    for (const y of [c.y0, c.y1]) if (inside(y, r.y0, r.y1)) ys.push(y);
  }
  for (const j of drawn) {
    for (const x of [j.x, j.x1]) if (inside(x, r.x0, r.x1)) xs.push(x);
    for (const y of [j.y, j.y1]) if (inside(y, r.y0, r.y1)) ys.push(y);
  }
  const gx = distinct(xs), gy = distinct(ys), nx = gx.length - 1, ny = gy.length - 1;
  const ax = new Map(gx.map((v, k) => [v, k])), by = new Map(gy.map((v, k) => [v, k]));
  // Index ranges of the grid a span covers (its ends are grid lines, or beyond r).
  const cols = (lo: number, hi: number) => [lo <= r.x0 ? 0 : ax.get(lo)!, hi >= r.x1 ? nx : ax.get(hi)!] as const;
  const rows = (lo: number, hi: number) => [lo <= r.y0 ? 0 : by.get(lo)!, hi >= r.y1 ? ny : by.get(hi)!] as const;
  // Covered cells, and the grid edges a joint lies on: each marked once, so the cost is the cells, not cells x cutters.
  const covered = new Uint8Array(nx * ny), walls = new Uint8Array((nx + 1) * ny), floors = new Uint8Array(nx * (ny + 1));
  for (const c of cutters) {
    const [a0, a1] = cols(c.x0, c.x1), [b0, b1] = rows(c.y0, c.y1);
    for (let b = b0; b < b1; b++) covered.fill(1, b * nx + a0, b * nx + a1);
  }
  for (const j of drawn) {
    if (j.x === j.x1) {
      const a = ax.get(j.x)!, [b0, b1] = rows(Math.min(j.y, j.y1), Math.max(j.y, j.y1));
      for (let b = b0; b < b1; b++) walls[b * (nx + 1) + a] = 1;
    } else {
      const b = by.get(j.y)!, [a0, a1] = cols(Math.min(j.x, j.x1), Math.max(j.x, j.x1));
      floors.fill(1, b * nx + a0, b * nx + a1);
    }
  }
  const free = (a: number, b: number) => covered[b * nx + a] === 0;
  const parent = Array.from({ length: nx * ny }, (_, k) => k);
  const find = (k: number): number => (parent[k] === k ? k : (parent[k] = find(parent[k]!)));
  for (let b = 0; b < ny; b++) {
    for (let a = 0; a < nx; a++) {
      if (!free(a, b)) continue;
      if (a + 1 < nx && free(a + 1, b) && !walls[b * (nx + 1) + a + 1]) parent[find(b * nx + a)] = find(b * nx + a + 1);
      if (b + 1 < ny && free(a, b + 1) && !floors[(b + 1) * nx + a]) parent[find(b * nx + a)] = find((b + 1) * nx + a);
    }
  }
  const groups = new Map<number, { a0: number; b0: number; a1: number; b1: number; cells: number }>();
  for (let b = 0; b < ny; b++) {
    for (let a = 0; a < nx; a++) {
      if (!free(a, b)) continue;
      const k = find(b * nx + a), g = groups.get(k);
      if (!g) groups.set(k, { a0: a, b0: b, a1: a + 1, b1: b + 1, cells: 1 });
      else {
        g.a0 = Math.min(g.a0, a);
        g.b0 = Math.min(g.b0, b);
        g.a1 = Math.max(g.a1, a + 1);
        g.b1 = Math.max(g.b1, b + 1);
        g.cells++;
      }
    }
  }
  // Every corner of the free region has its joint, so every group fills the rectangle it spans.
  return [...groups.values()].map((g) => {
    if (g.cells !== (g.a1 - g.a0) * (g.b1 - g.b0)) throw new Error('stochastic-wall: a cut left a piece that is not a rectangle (a bug: please report the wall and its openings)');
    return { x0: gx[g.a0]!, y0: gy[g.b0]!, x1: gx[g.a1]!, y1: gy[g.b1]! };
  });
}

/** Whether p is thinner than `least` across an axis on which it is shorter than r (a brick narrower than that by itself is no sliver). */
function thin(p: Rect, r: Rect, least: number): { x: boolean; y: boolean } {
  const w = p.x1 - p.x0, h = p.y1 - p.y0;
  return { x: w < least && w < r.x1 - r.x0, y: h < least && h < r.y1 - r.y0 };
}

/** Pieces of r in reading order: bottom row first, then left to right. */
const reading = (a: Rect, b: Rect) => a.y0 - b.y0 || a.x0 - b.x0;

/**
 * What is left of `r` outside `cutters` (each meeting r), as pieces in reading order:
 * split by joints() from the cutters' corners. A sliver, a piece thinner than `least`
 * across an axis (where r itself is not), is joined to a piece that shares its whole
 * side across that axis (the union is a rectangle, thicker; a joint goes, none comes);
 * one with no such neighbour becomes a fill, mortar given to the first cutter it touches
 * across its thin axis. With least 0 nothing is a sliver.
 */
export function cutPieces(r: Rect, cutters: readonly Cutter[], least: number, around: Surroundings = NOTHING): Piece[] {
  const drawn = joints(r, cutters, around, 'all', least);
  const pieces: Piece[] = piecesFrom(r, cutters, drawn).map((p) => ({ ...p, fill: false, opening: -1 }));
  const join = (q: Piece, s: Piece) => {
    q.x0 = Math.min(q.x0, s.x0);
    q.y0 = Math.min(q.y0, s.y0);
    q.x1 = Math.max(q.x1, s.x1);
    q.y1 = Math.max(q.y1, s.y1);
    pieces.splice(pieces.indexOf(s), 1);
  };
  for (let joined = true; joined; ) {
    joined = false;
    for (const s of pieces) {
      const t = thin(s, r, least);
      if (!t.x && !t.y) continue;
      const q = pieces.find((q) => q !== s && (
        (t.x && q.y0 === s.y0 && q.y1 === s.y1 && (q.x1 === s.x0 || q.x0 === s.x1)) ||
        (t.y && q.x0 === s.x0 && q.x1 === s.x1 && (q.y1 === s.y0 || q.y0 === s.y1))));
      if (!q) continue;
      join(q, s);
      joined = true;
      break;
    }
  }
  for (const s of pieces) {
    const t = thin(s, r, least);
    if (!t.x && !t.y) continue;
    const across = (c: Rect) =>
      (t.x && (c.x1 === s.x0 || c.x0 === s.x1) && c.y0 < s.y1 && s.y0 < c.y1) || (t.y && (c.y1 === s.y0 || c.y0 === s.y1) && c.x0 < s.x1 && s.x0 < c.x1);
    s.fill = true;
    s.opening = (cutters.find(across) ?? cutters[0]!).opening;
  }
  // A forced joint may end where four things meet. Then two stone pieces beside one arm
  // there are joined where their union is a rectangle; else the two beside the joint's
  // own arm become mortar, given to the first opening that cut the stone. Either way an
  // arm there parts nothing, and neither adds a line (docs/OPENINGS.md).
  for (const j of drawn) {
    if (!j.forced) continue;
    const at = QUADRANTS.map(([east, north]) => pieces.find((p) => inQuadrant(p, j.x1, j.y1, east, north)));
    const pair = (k: number) => [at[k % 4], at[(k + 1) % 4]] as const;
    const k = [0, 1, 2, 3].find((k) => {
      const [a, b] = pair(k);
      return a && b && a !== b && !a.fill && !b.fill && (k % 2 ? a.x0 === b.x0 && a.x1 === b.x1 : a.y0 === b.y0 && a.y1 === b.y1);
    });
    // The joint's own arm: it comes from the south (arm 2), north (0), west (1) or east (3).
    const [a, b] = pair(k ?? (j.x === j.x1 ? (j.y1 > j.y ? 2 : 0) : j.x1 > j.x ? 1 : 3));
    if (!a || !b || a === b) continue;
    if (k !== undefined) join(a, b);
    else for (const s of [a, b]) if (!s.fill) Object.assign(s, { fill: true, opening: cutters[0]!.opening });
  }
  return pieces.sort(reading);
}
