/**
 * The playground's state and its query string (docs/PLAYGROUND.md): every parameter
 * under its API name, each value read strictly and checked as the API checks it. A bad
 * value is replaced by its default and reported, never trusted and never inserted as
 * markup.
 */
import { COORD_LIMIT } from '../core/wall.js';
import { createShading, presets, SHADING_FIELDS, type PaletteEntry, type PresetName, type Rgb, type Shading } from '../core/shading.js';
import { checkBelow, checkInteger, formatValue, quoted } from '../core/check.js';
import { MAX_SEED } from '../core/hash.js';
import { parseField } from '../core/parse.js';
import { VIEWS, type WallView } from '../library/views.js';
import { checkSide } from '../tileable/period.js';
import { openingsText, readOpenings, type PlaygroundOpening } from './openings.js';

/** Everything the playground shows: the wall, the look and the camera. */
export interface PlaygroundState {
  readonly seed: number;
  readonly colors: number;
  /** 1 to MAX_LINE_SHOWN, or Infinity (off). */
  readonly maxLine: number;
  readonly view: WallView;
  readonly samples: number;
  /** The look filtered over each pixel (the renderer's `antialias`); false point-samples it, for comparison. */
  readonly antialias: boolean;
  /** The preset the look starts from; `shading` is it, changed field by field. */
  readonly preset: PresetName;
  readonly shading: Shading;
  /** The cell coordinates at the centre of the view. */
  readonly x: number;
  readonly y: number;
  /** CSS pixels per cell height. */
  readonly scale: number;
  /** A tileable wall's period in cells (createTileableWall), or null: the unbounded wall. */
  readonly tileable: { readonly width: number; readonly height: number } | null;
  /** The doors, windows, set stones and holes the wall is laid around (openings.ts), in the order drawn. */
  readonly openings: readonly PlaygroundOpening[];
}

/** Longest line the controls offer (and the URL takes), besides off. */
export const MAX_LINE_SHOWN = 16;
/** Zoom range, CSS pixels per cell height. */
export const SCALE_LO = 1;
export const SCALE_HI = 1024;

export const DEFAULTS: PlaygroundState = Object.freeze({
  seed: 0, colors: 4, maxLine: 2, view: 'shaded', samples: 1, antialias: true, preset: 'castle', shading: presets.castle, x: 0, y: 0, scale: 36, tileable: null, openings: Object.freeze([]),
});

const PRESETS = Object.keys(presets) as PresetName[];
const MAIN = ['seed', 'colors', 'maxLine', 'view', 'samples', 'preset', 'x', 'y', 'scale'] as const;

/** A period as text: "W x H" (or "WxH"), empty for none; its sides checked as createTileableWall checks them. */
export function readPeriod(raw: string): PlaygroundState['tileable'] {
  if (raw.trim() === '') return null;
  const m = /^\s*(\d+)\s*x\s*(\d+)\s*$/i.exec(raw);
  if (!m) throw new RangeError(`tileable must be a period "W x H" in cells (even integers), or empty for the unbounded wall, got ${formatValue(raw)}`);
  return { width: checkSide('width', Number(m[1])), height: checkSide('height', Number(m[2])) };
}

/** The filter switch as text: "on" or "off". */
export function readSwitch(name: string, raw: string): boolean {
  if (raw === 'on' || raw === 'off') return raw === 'on';
  throw new RangeError(`${name} must be on or off, got ${formatValue(raw)}`);
}

/** Checks of the main parameters, text in, value out; each throws a RangeError naming the parameter. */
export const readers: { readonly [K in (typeof MAIN)[number]]: (raw: string) => PlaygroundState[K] } = {
  seed: (raw) => checkInteger('seed', parseField('seed', raw), 0, MAX_SEED),
  colors: (raw) => checkInteger('colors', parseField('colors', raw), 3, 64),
  maxLine: (raw) => {
    const n = parseField('maxLine', raw, true);
    return n === Infinity ? n : checkInteger('maxLine', n, 1, MAX_LINE_SHOWN, ' or off');
  },
  view: (raw) => oneOf('view', raw, VIEWS),
  samples: (raw) => checkInteger('samples', parseField('samples', raw), 1, 32),
  preset: (raw) => oneOf('preset', raw, PRESETS),
  x: (raw) => checkBelow('x', parseField('x', raw), COORD_LIMIT),
  y: (raw) => checkBelow('y', parseField('y', raw), COORD_LIMIT),
  scale: (raw) => {
    const s = parseField('scale', raw);
    if (!(s >= SCALE_LO && s <= SCALE_HI)) throw new RangeError(`scale must be a number of pixels per cell in [${SCALE_LO}, ${SCALE_HI}], got ${s}`);
    return s;
  },
};

function oneOf<T extends string>(name: string, raw: string, allowed: readonly T[]): T {
  if (!(allowed as readonly string[]).includes(raw)) throw new RangeError(`${name} must be one of ${allowed.join(', ')}, got ${formatValue(raw)}`);
  return raw as T;
}

/** Numbers separated by commas, each read strictly. */
function numbers(name: string, raw: string, count: number): number[] {
  const parts = raw.split(',');
  if (parts.length !== count) throw new RangeError(`${name} must be ${count} numbers separated by commas, got ${formatValue(raw)}`);
  return parts.map((p, k) => parseField(`${name}[${k}]`, p));
}

/** A shading field's value from its text: a number, "r,g,b", or palette entries "r,g,b,weight;..." */
export function readShadingField(name: keyof Shading, raw: string, base: Shading): Shading {
  const spec = SHADING_FIELDS.find((f) => f.name === name)!;
  const value: unknown = spec.floats === 16
    ? raw.split(';').map((e, k): PaletteEntry => {
      const [r, g, b, weight] = numbers(`palette[${k}]`, e, 4);
      return { color: [r!, g!, b!], weight: weight! };
    })
    : spec.floats === 3 ? numbers(name, raw, 3) : parseField(name, raw);
  return createShading({ [name]: value }, base);
}

/**
 * `v` in plain decimal (parseField takes no exponent), with the digits of its shortest
 * form, so that it reads back as exactly `v`.
 */
export function decimal(v: number): string {
  const m = /^(-?)(\d)(?:\.(\d+))?e([+-]\d+)$/.exec(String(v));
  if (!m) return String(v);
  const [, sign, lead, rest = '', e] = m, exp = Number(e), digits = lead! + rest;
  return exp < 0 ? `${sign}0.${'0'.repeat(-exp - 1)}${digits}` : `${sign}${digits.padEnd(exp + 1, '0')}`;
}

/** A shading field's value as query text (readShadingField reads it back exactly). */
export function shadingFieldText(name: keyof Shading, s: Shading): string {
  const v = s[name];
  if (typeof v === 'number') return decimal(v);
  if (name === 'palette') return (v as readonly PaletteEntry[]).map((e) => [...e.color, e.weight].map(decimal).join(',')).join(';');
  return (v as Rgb).map(decimal).join(',');
}

/** Equal field values (numbers, colours, palettes). */
function same(a: unknown, b: unknown): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/** The fields of `s` that differ from its preset. */
export function changedFields(s: PlaygroundState): (keyof Shading)[] {
  const p = presets[s.preset];
  return SHADING_FIELDS.map((f) => f.name).filter((n) => !same(s.shading[n], p[n]));
}

/** Most unknown parameter names a notice lists (a URL may carry thousands). */
const NOTICES_MAX = 10;

/**
 * The state a query string asks for, and a notice per parameter refused (it keeps its
 * default) and one for the unknown ones, saying why; every value quoted cut short.
 */
export function readQuery(query: string): { state: PlaygroundState; notices: string[] } {
  const q = new URLSearchParams(query);
  const notices: string[] = [];
  const out: Record<string, unknown> = { ...DEFAULTS };
  const attempt = (name: string, read: () => void) => {
    const raw = q.get(name);
    if (raw === null) return;
    try {
      read();
    } catch (e) {
      notices.push(`${name}=${quoted(raw)} was ignored (${(e as Error).message}); it is ${name in DEFAULTS ? defaultText(name) : 'the preset\'s value'}`);
    }
  };
  for (const name of MAIN) attempt(name, () => (out[name] = readers[name](q.get(name)!)));
  attempt('tileable', () => (out.tileable = readPeriod(q.get('tileable')!)));
  attempt('antialias', () => (out.antialias = readSwitch('antialias', q.get('antialias')!)));
  attempt('openings', () => {
    const list = readOpenings(q.get('openings')!);
    // On a tileable wall the openings repeat with its period: each must lie inside it.
    const t = out.tileable as PlaygroundState['tileable'];
    list.forEach((o, k) => {
      if (t && !(o.x >= 0 && o.y >= 0 && o.x + o.width <= t.width && o.y + o.height <= t.height)) throw new RangeError(`openings[${k}] must lie inside one period of the tileable wall, [0, ${t.width}] x [0, ${t.height}] (the openings repeat with it)`);
    });
    out.openings = list;
  });
  let shading = presets[out.preset as PresetName];
  for (const f of SHADING_FIELDS) attempt(f.name, () => (shading = readShadingField(f.name, q.get(f.name)!, shading)));
  out.shading = shading;
  const known = new Set<string>([...MAIN, 'antialias', 'tileable', 'openings', ...SHADING_FIELDS.map((f) => f.name)]);
  const unknown = [...new Set(q.keys())].filter((name) => !known.has(name));
  if (unknown.length) notices.push(`unknown parameter${unknown.length > 1 ? 's' : ''} ${unknown.slice(0, NOTICES_MAX).map(quoted).join(', ')}${unknown.length > NOTICES_MAX ? ` and ${unknown.length - NOTICES_MAX} more` : ''} ${unknown.length > 1 ? 'were' : 'was'} ignored: the playground takes ${[...known].join(', ')}`);
  for (const name of known) if (q.getAll(name).length > 1) notices.push(`${name} was given ${q.getAll(name).length} times: the first, ${quoted(q.get(name)!)}, is used and the others were ignored`);
  return { state: Object.freeze(out as unknown as PlaygroundState), notices };
}

function defaultText(name: string): string {
  const v = (DEFAULTS as unknown as Record<string, unknown>)[name];
  return `${v === Infinity || v === null ? 'off' : v === true ? 'on' : Array.isArray(v) ? 'none' : String(v)} (the default)`;
}

/** The query string of `s`: every main parameter, antialias when off, the period and the openings when set, and the shading fields that differ from the preset. */
export function writeQuery(s: PlaygroundState): string {
  const pairs: [string, string][] = MAIN.map((n) => [n, n === 'maxLine' && s.maxLine === Infinity ? 'off' : typeof s[n] === 'number' ? decimal(s[n]) : s[n]]);
  if (!s.antialias) pairs.push(['antialias', 'off']);
  if (s.tileable) pairs.push(['tileable', `${s.tileable.width}x${s.tileable.height}`]);
  if (s.openings.length) pairs.push(['openings', openingsText(s.openings, decimal)]);
  for (const n of changedFields(s)) pairs.push([n, shadingFieldText(n, s.shading)]);
  // Commas, semicolons and colons stay readable: URLSearchParams decodes them either way.
  return pairs.map(([k, v]) => `${k}=${encodeURIComponent(v).replace(/%2C/g, ',').replace(/%3B/g, ';').replace(/%3A/g, ':')}`).join('&');
}
