// The facade sweep (docs/OPENINGS.md): facades of doors and windows at round coordinates,
// jambs or none, 3 to 12 colours, and what meets at each corner of their pieces. Shared
// by the bench (all 150) and the unit test (the facades where a corner's ways were all
// blocked, which once left crosses).
import { createWall, door, windowOpening, type Brick, type OpeningOptions, type Wall } from '../src/index.js';

/** Facade `f` of the sweep: its wall and the region its openings fill, three rows round. */
export function facade(f: number): { wall: Wall; region: [number, number, number, number] } {
  let s = f + 1;
  const rand = () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 2 ** 32);
  const q = [0.1, 0.25, 0.5][f % 3]!, round = (v: number) => Math.round(v / q) * q;
  const colors = 3 + Math.floor(rand() * 10), list: OpeningOptions[] = [];
  const w = round(1 + rand() * 2), h = round(1 + rand() * 2), gap = round(2 + rand() * 3);
  for (let floor = 0; floor < 3; floor++) {
    for (let bay = 0; bay < 4; bay++) {
      const jambs = rand() < 0.5 ? { long: round(0.6 + rand() * 0.6), short: round(0.3 + rand() * 0.3), course: round(0.4 + rand() * 0.4) || q } : false;
      const o = { x: bay * (w + gap), y: round(floor * (h + 1.5) + 0.5), width: w, height: h, jambs };
      list.push(...(floor === 0 && bay % 2 === 0 ? door({ ...o, y: 0 }) : windowOpening(o)));
    }
  }
  return { wall: createWall({ seed: f, colors, maxLine: 1 + (f % 4), openings: list }), region: [-3, -3, 4 * (w + gap) + 3, 3 * (h + 1.5) + 3] };
}

/** What a point is in, for crosses: a stone piece, an opening (its parts are one hole or stone), or mortar (fills are mortar all over: two side by side have no joint between). */
export const thing = (b: Brick) => (b.kind === 'fill' ? 'mortar' : b.opening >= 0 ? `opening ${b.opening}` : `${b.id}/${b.piece}`);

/** The arms out of a point: north, west, south, east; arm k lies between quadrants k and k + 1 (north-east, north-west, south-west, south-east). */
const ARMS = [[0, 1], [-1, 0], [0, -1], [1, 0]] as const;

/**
 * What meets at (x, y) of `wall`: 'cross' where a joint runs along each of the four arms
 * (the two things beside it differ), 'layout' where that is so but each arm lies on an
 * opening's side (the layout's own lines, which no wall laid around them undoes), else
 * null. `e` is how far from the point the quadrants are asked.
 */
export function meeting(wall: Wall, x: number, y: number, e: number, name: (b: Brick) => string = thing): 'cross' | 'layout' | null {
  const around = [[e, e], [-e, e], [-e, -e], [e, -e]].map(([dx, dy]) => name(wall.brickAt(x + dx!, y + dy!)));
  if (!around.every((t, k) => t !== around[(k + 1) % 4])) return null;
  const onSide = ([dx, dy]: readonly [number, number]) => wall.openings.some((o) => (dx === 0
    ? (o.x0 === x || o.x1 === x) && o.y0 <= y + dy * e && y + dy * e <= o.y1
    : (o.y0 === y || o.y1 === y) && o.x0 <= x + dx * e && x + dx * e <= o.x1));
  return ARMS.every(onSide) ? 'layout' : 'cross';
}
