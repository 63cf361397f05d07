/**
 * The controls: one labelled input per parameter (a `<label for>` each, so a screen
 * reader and `getByLabel` find it by its API name), the shading fields as sliders in the
 * groups of SHADING_FIELDS. Text is read strictly; a bad value is reported at its field
 * and changes nothing.
 */
import { PALETTE_MAX, presets, SHADING_FIELDS, createShading, type PaletteEntry, type Rgb, type Shading, type ShadingField, type ShadingGroup } from '../core/shading.js';
import { VIEWS } from '../library/views.js';
import { MAX_LINE_SHOWN, readers, readPeriod, SCALE_HI, SCALE_LO, type PlaygroundState } from './params.js';
import { hexOf } from './view.js';
import { CHOICE_WORDS, fieldMessage, paletteWords, presetWords, WORDS, type Words } from './words.js';

/** What the controls ask of the page: a new state. */
export interface ControlEvents {
  change(next: (s: PlaygroundState) => PlaygroundState): void;
}

/** The controls built into a form; `show` writes a state into them. */
export interface Controls {
  show(s: PlaygroundState): void;
}

const GROUPS: readonly ShadingGroup[] = ['cell', 'colour', 'mortar', 'corner', 'edges', 'material', 'relief'];
/** Views that show how the tiling works rather than the wall: a group of their own. */
const DEBUG_VIEWS: readonly string[] = ['orientation', 'structure', 'bricks', 'uv', 'distance'];
/** The palette weights the slider spans (the URL takes up to 1000). */
const WEIGHT_LO = 0.1, WEIGHT_HI = 10;

const rgb = (h: string): Rgb => [1, 3, 5].map((k) => parseInt(h.slice(k, k + 2), 16) / 255) as unknown as Rgb;
/** Up to 4 significant digits, for an <output>. */
const short = (v: number) => String(Number(v.toPrecision(4)));
/** A centre coordinate to a hundredth of a pixel at `scale` pixels per cell (the URL keeps it exact). */
export const centreText = (v: number, scale: number) => String(Number(v.toFixed(Math.min(8, Math.max(0, Math.ceil(Math.log10(100 * scale)))))));

function make<K extends keyof HTMLElementTagNameMap>(tag: K, props: Partial<HTMLElementTagNameMap[K]> & Record<string, unknown> = {}): HTMLElementTagNameMap[K] {
  return Object.assign(document.createElement(tag), props);
}

/** Builds the controls into `form`. */
export function buildControls(form: HTMLElement, on: ControlEvents): Controls {
  const writers: ((s: PlaygroundState) => void)[] = [];
  /** Shows `value` unless the field is being typed in; true when it did. */
  const set = <T extends HTMLInputElement | HTMLSelectElement>(input: T, value: string) => {
    if (document.activeElement === input) return false;
    input.value = value;
    return true;
  };
  /** A refused text is said at its own field (described by the message, marked invalid); null: accepted. */
  const refuse = (input: HTMLInputElement, message: string | null) => {
    const note = document.getElementById(`${input.id}-error`)!;
    note.textContent = message ?? '';
    note.hidden = message === null;
    if (message === null) {
      input.removeAttribute('aria-invalid');
      input.removeAttribute('aria-describedby');
    } else {
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', note.id);
    }
  };

  /**
   * A row: a label in words (its id is made from the API name), the tooltip on both with
   * the API name at its end, and an optional <output> or button after the input.
   */
  const row = (parent: HTMLElement, name: string, input: HTMLElement, words: Words, ...after: HTMLElement[]) => {
    const id = `control-${name.replace(/\W+/g, '-')}`;
    const tip = `${words.tip} (in the URL and the code: ${name.replace(/ \d+ (color|weight)$/, '')})`;
    input.id = id;
    input.title = tip;
    const label = make('label', { htmlFor: id, title: tip, textContent: words.label });
    const r = make('div', { className: 'row' });
    r.append(label, input, ...after);
    parent.append(r);
    // A typed field's message, under it (see refuse).
    if (input instanceof HTMLInputElement && input.type === 'text') {
      const note = make('p', { className: 'field-error', id: `${id}-error`, hidden: true });
      note.setAttribute('aria-live', 'polite');
      parent.append(note);
    }
  };
  const group = (title: string) => {
    const f = make('fieldset');
    f.append(make('legend', { textContent: title }));
    form.append(f);
    return f;
  };
  /** A text field read by readers[name]. */
  const text = (parent: HTMLElement, name: 'seed' | 'colors' | 'samples' | 'x' | 'y', ...after: HTMLElement[]) => {
    const input = make('input', { type: 'text', name, spellcheck: false });
    input.setAttribute('inputmode', name === 'x' || name === 'y' ? 'decimal' : 'numeric');
    input.addEventListener('input', () => {
      try {
        const v = readers[name](input.value);
        refuse(input, null);
        on.change((s) => ({ ...s, [name]: v }));
      } catch (e) {
        refuse(input, fieldMessage(name, WORDS[name], (e as Error).message));
      }
    });
    const show = name === 'x' || name === 'y' ? (s: PlaygroundState) => centreText(s[name], s.scale) : (s: PlaygroundState) => String(s[name]);
    // A value written from the state replaces a refused text, and its message with it.
    writers.push((s) => set(input, show(s)) && refuse(input, null));
    row(parent, name, input, WORDS[name], ...after);
  };
  /** A list of values, or of groups of them (an <optgroup> each). */
  const select = (parent: HTMLElement, name: 'maxLine' | 'view' | 'antialias' | 'preset', values: readonly string[] | readonly (readonly [string, readonly string[]])[], apply: (v: string, s: PlaygroundState) => PlaygroundState, value: (s: PlaygroundState) => string) => {
    const input = make('select', { name });
    const words = name === 'preset' ? presetWords : (v: string) => CHOICE_WORDS[name]?.[v] ?? v;
    const options = (parent: HTMLElement, list: readonly string[]) => list.forEach((v) => parent.append(make('option', { value: v, textContent: words(v) })));
    for (const v of values) {
      if (typeof v === 'string') options(input, [v]);
      else {
        const g = make('optgroup', { label: v[0] });
        options(g, v[1]);
        input.append(g);
      }
    }
    input.addEventListener('input', () => on.change((s) => apply(input.value, s)));
    writers.push((s) => set(input, value(s)));
    row(parent, name, input, WORDS[name]);
  };
  const slider = (parent: HTMLElement, name: string, lo: number, hi: number, read: (s: PlaygroundState) => number, apply: (v: number, s: PlaygroundState) => PlaygroundState, log = false) => {
    const to = (v: number) => (log ? Math.log2(v) : v), from = (v: number) => (log ? 2 ** v : v);
    const input = make('input', { type: 'range', name, min: String(to(lo)), max: String(to(hi)), step: 'any' });
    const out = make('output');
    input.addEventListener('input', () => on.change((s) => apply(Math.min(hi, Math.max(lo, from(Number(input.value)))), s)));
    writers.push((s) => {
      set(input, String(to(read(s))));
      out.textContent = short(read(s));
    });
    row(parent, name, input, WORDS[name as keyof typeof WORDS], out);
  };
  const colour = (parent: HTMLElement, name: string, read: (s: PlaygroundState) => Rgb, apply: (c: Rgb, s: PlaygroundState) => PlaygroundState) => {
    const input = make('input', { type: 'color', name });
    input.addEventListener('input', () => on.change((s) => apply(rgb(input.value), s)));
    writers.push((s) => set(input, hexOf(read(s))));
    row(parent, name, input, WORDS[name as keyof typeof WORDS]);
  };
  const withShading = (s: PlaygroundState, changes: Partial<Record<ShadingField, unknown>>): PlaygroundState => ({ ...s, shading: createShading(changes as Partial<Shading>, s.shading) });

  // The wall (§3.1, §4.3).
  const wall = group('wall');
  const dice = make('button', { type: 'button', textContent: 'dice', title: 'a random seed' });
  dice.setAttribute('aria-label', 'random seed');
  dice.addEventListener('click', () => on.change((s) => ({ ...s, seed: Math.floor(Math.random() * 1048577) })));
  text(wall, 'seed', dice);
  text(wall, 'colors');
  select(wall, 'maxLine', [...Array.from({ length: MAX_LINE_SHOWN }, (_, k) => String(k + 1)), 'off'], (v, s) => ({ ...s, maxLine: v === 'off' ? Infinity : Number(v) }), (s) => (s.maxLine === Infinity ? 'off' : String(s.maxLine)));
  select(wall, 'view', [['the wall', VIEWS.filter((v) => !DEBUG_VIEWS.includes(v))], ['how it is built', DEBUG_VIEWS]], (v, s) => ({ ...s, view: v as PlaygroundState['view'] }), (s) => s.view);
  text(wall, 'samples');
  select(wall, 'antialias', ['on', 'off'], (v, s) => ({ ...s, antialias: v === 'on' }), (s) => (s.antialias ? 'on' : 'off'));
  // The tileable wall's period (built in a worker by main.ts).
  const period = make('input', { type: 'text', name: 'tileable', spellcheck: false, placeholder: 'off' });
  period.addEventListener('input', () => on.change((s) => {
    try {
      const tileable = readPeriod(period.value);
      refuse(period, null);
      return { ...s, tileable };
    } catch (e) {
      refuse(period, fieldMessage('tileable', WORDS.tileable, (e as Error).message));
      return s;
    }
  }));
  writers.push((s) => set(period, s.tileable ? `${s.tileable.width}x${s.tileable.height}` : '') && refuse(period, null));
  row(wall, 'tileable', period, WORDS.tileable);

  // The camera.
  const camera = group('camera');
  text(camera, 'x');
  text(camera, 'y');
  slider(camera, 'scale', SCALE_LO, SCALE_HI, (s) => s.scale, (v, s) => ({ ...s, scale: v }), true);

  // The look (§3.2), by the groups of SHADING_FIELDS.
  const look = group('look');
  select(look, 'preset', Object.keys(presets), (v, s) => ({ ...s, preset: v as PlaygroundState['preset'], shading: presets[v as PlaygroundState['preset']] }), (s) => s.preset);
  const reset = make('button', { type: 'button', textContent: 'reset to the preset', title: 'every field of the look back to the style picked' });
  reset.addEventListener('click', () => on.change((s) => ({ ...s, shading: presets[s.preset] })));
  look.append(reset);
  for (const g of GROUPS) {
    const f = make('fieldset', { className: 'group' });
    f.append(make('legend', { textContent: g }));
    look.append(f);
    for (const spec of SHADING_FIELDS.filter((x) => x.group === g)) {
      const name = spec.name;
      if (name === 'palette') palette(f);
      else if (spec.floats === 3) colour(f, name, (s) => s.shading[name] as Rgb, (c, s) => withShading(s, { [name]: c }));
      else slider(f, name, spec.min, spec.max, (s) => s.shading[name] as number, (v, s) => withShading(s, { [name]: v }));
    }
  }

  /** 1 to PALETTE_MAX entries, each a colour and a weight; add and remove buttons. */
  function palette(parent: HTMLElement) {
    const list = make('div', { className: 'palette' });
    const add = make('button', { type: 'button', textContent: 'add a colour', title: `another stone colour (at most ${PALETTE_MAX})` });
    const edit = (s: PlaygroundState, k: number, e: Partial<PaletteEntry> | null) => {
      const p = s.shading.palette.map((x) => ({ ...x }));
      if (e) p[k] = { ...p[k]!, ...e };
      else p.splice(k, 1);
      return withShading(s, { palette: p });
    };
    add.addEventListener('click', () => on.change((s) => withShading(s, { palette: [...s.shading.palette, { color: s.shading.palette.at(-1)!.color, weight: 1 }] })));
    parent.append(list, add);
    let shown = -1;
    writers.push((s) => {
      const p = s.shading.palette;
      add.disabled = p.length >= PALETTE_MAX;
      if (p.length !== shown) {
        shown = p.length;
        list.replaceChildren();
        p.forEach((_, k) => {
          const c = make('input', { type: 'color', name: `palette${k}` });
          c.addEventListener('input', () => on.change((t) => edit(t, k, { color: rgb(c.value) })));
          const w = make('input', { type: 'range', name: `weight${k}`, min: String(WEIGHT_LO), max: String(WEIGHT_HI), step: 'any' });
          w.addEventListener('input', () => on.change((t) => edit(t, k, { weight: Number(w.value) })));
          const remove = make('button', { type: 'button', textContent: '×', disabled: p.length === 1, title: `remove stone colour ${k + 1}` });
          remove.setAttribute('aria-label', `remove palette ${k + 1}`);
          remove.addEventListener('click', () => on.change((t) => edit(t, k, null)));
          row(list, `palette ${k + 1} color`, c, paletteWords(k + 1, 'color'));
          row(list, `palette ${k + 1} weight`, w, paletteWords(k + 1, 'weight'), remove);
        });
      }
      p.forEach((e, k) => {
        set(list.querySelector<HTMLInputElement>(`[name=palette${k}]`)!, hexOf(e.color));
        set(list.querySelector<HTMLInputElement>(`[name=weight${k}]`)!, String(e.weight));
      });
    });
  }

  return {
    show(s) {
      for (const w of writers) w(s);
    },
  };
}
