/**
 * What frames an opening, in the mason's words: a door or window's hole, the lintel
 * over its head bearing on the wall each side, the sill under a window, and quoins
 * (dressed stones laid long and short in turn) up its jambs. Each helper returns
 * openings for createWall, hole first, so nothing of the frame overlaps the hole.
 * docs/OPENINGS.md.
 */
import { checkBoolean, checkNumber, checkOptions, formatValue } from './check.js';
import type { OpeningOptions } from './opening.js';

/** A lintel: its height and how far it bears on the wall each side of the hole, in cell heights. */
export interface LintelOptions {
  /** In (0, 16]; default 0.6. */
  height?: number | undefined;
  /** In [0, 16]; default 0.5, or the quoins' long length where there are quoins (the lintel rests on them). */
  bearing?: number | undefined;
}

/** Quoins up both jambs: stones one course high, long and short in turn, from the foot of the hole to its head. */
export interface JambOptions {
  /** How far a long quoin runs into the wall, in (0, 16]; default 0.9. */
  long?: number | undefined;
  /** How far a short one runs, in (0, 16]; default 0.5. */
  short?: number | undefined;
  /** A course's height, in (0, 16]; default 0.6: the jamb's height is split into whole courses nearest to it. */
  course?: number | undefined;
}

/** A sill: its height under the hole and how far it stands out each side. */
export interface SillOptions {
  /** In (0, 16]; default 0.35. */
  height?: number | undefined;
  /** In [0, 16]; default 0.25. */
  overhang?: number | undefined;
}

/** A door: its hole's bottom-left corner (x, y) and size, in cell units, and what frames it. */
export interface DoorOptions {
  /** Bottom-left corner of the hole: finite numbers, |.| < 2^23 with the frame. */
  x: number;
  y: number;
  /** Size of the hole, in (0, 2^20]. */
  width: number;
  height: number;
  /** The lintel over the head: options, true (default) or false (none). */
  lintel?: LintelOptions | boolean | undefined;
  /** Quoins up the jambs: options, true, or false (default: none). */
  jambs?: JambOptions | boolean | undefined;
}

/** A window: a door's options and a sill. */
export interface WindowOptions extends DoorOptions {
  /** The sill under the hole: options, true (default) or false (none). */
  sill?: SillOptions | boolean | undefined;
}

const SIZE = '(0, 16]', SPAN = '[0, 16]';
const size = (name: string, v: unknown, fallback: number) => checkNumber(name, v, fallback, (x) => x > 0 && x <= 16, SIZE);
const span = (name: string, v: unknown, fallback: number) => checkNumber(name, v, fallback, (x) => x >= 0 && x <= 16, SPAN);

/** A part's options: false for none; true, undefined (when `byDefault`) or an object for some, checked against `known`. */
function part<T extends object>(what: string, name: string, value: unknown, byDefault: boolean, known: readonly string[]): Partial<T> | null {
  if (value === undefined) return byDefault ? Object.create(null) : null;
  if (typeof value === 'boolean') return checkBoolean(name, value, byDefault) ? Object.create(null) : null;
  if (typeof value !== 'object' || value === null) throw new TypeError(`${what}: ${name} must be true, false or an options object, got ${formatValue(value)}`);
  return checkOptions(`${what}: ${name}`, value as T, known);
}

const rect = (x0: number, y0: number, x1: number, y1: number, kind: 'hole' | 'stone'): OpeningOptions => ({ x0, y0, x1, y1, kind });

/** The openings of a door or window (what, with or without a sill). */
function frame(what: string, options: WindowOptions | undefined, known: readonly string[], sillByDefault: boolean): OpeningOptions[] {
  const o = checkOptions(what, options, known);
  const at = (name: 'x' | 'y') => checkNumber(name, o[name], undefined, (v) => Math.abs(v) < 2 ** 23, '(-8388608, 8388608)');
  const extent = (name: 'width' | 'height') => checkNumber(name, o[name], undefined, (v) => v > 0 && v <= 2 ** 20, '(0, 1048576]');
  const x = at('x'), y = at('y'), w = extent('width'), h = extent('height');
  const jambs = part<JambOptions>(what, 'jambs', o.jambs, false, ['long', 'short', 'course']);
  const long = jambs ? size('jambs.long', jambs.long, 0.9) : 0, short = jambs ? size('jambs.short', jambs.short, 0.5) : 0;
  const course = jambs ? size('jambs.course', jambs.course, 0.6) : 0;
  const lintel = part<LintelOptions>(what, 'lintel', o.lintel, true, ['height', 'bearing']);
  const sill = known.includes('sill') ? part<SillOptions>(what, 'sill', o.sill, sillByDefault, ['height', 'overhang']) : null;
  const out = [rect(x, y, x + w, y + h, 'hole')];
  if (lintel) {
    const lh = size('lintel.height', lintel.height, 0.6), bear = span('lintel.bearing', lintel.bearing, jambs ? long : 0.5);
    out.push(rect(x - bear, y + h, x + w + bear, y + h + lh, 'stone'));
  }
  if (sill) {
    const sh = size('sill.height', sill.height, 0.35), over = span('sill.overhang', sill.overhang, 0.25);
    out.push(rect(x - over, y - sh, x + w + over, y, 'stone'));
  }
  if (jambs) {
    // Whole courses from the foot to the head, each side long and short in turn.
    const n = Math.max(1, Math.round(h / course));
    for (let k = 0; k < n; k++) {
      const y0 = y + (k * h) / n, y1 = k + 1 === n ? y + h : y + ((k + 1) * h) / n, run = k % 2 === 0 ? long : short;
      out.push(rect(x - run, y0, x, y1, 'stone'), rect(x + w, y0, x + w + run, y1, 'stone'));
    }
  }
  for (const r of out) {
    if (!(Math.abs(r.x0) < 2 ** 23 && Math.abs(r.x1) < 2 ** 23 && Math.abs(r.y0) < 2 ** 23 && Math.abs(r.y1) < 2 ** 23)) {
      throw new RangeError(`${what}: the frame must lie within (-8388608, 8388608) on both axes, got [${r.x0}, ${r.x1}) x [${r.y0}, ${r.y1})`);
    }
  }
  return out;
}

/** A door's openings for createWall: its hole, a lintel over it (default on), quoins up its jambs (default off); RangeError naming a bad field. */
export function door(options: DoorOptions): OpeningOptions[] {
  return frame('door', options, ['x', 'y', 'width', 'height', 'lintel', 'jambs'], false);
}

/** A window's openings for createWall: a door's, and a sill under the hole (default on). Not named `window`, which would hide the browser's global where imported. */
export function windowOpening(options: WindowOptions): OpeningOptions[] {
  return frame('windowOpening', options, ['x', 'y', 'width', 'height', 'lintel', 'jambs', 'sill'], true);
}
