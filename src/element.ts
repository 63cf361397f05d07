// stochastic-wall/element: <stochastic-wall>, a live wall in any web page with one
// module script. Importing this module defines the element (its one side effect).
//
// Attributes: seed, colors, max-line ("Infinity" for no limit), view, samples,
// antialias ("true" or "false"), shading (a preset's name), scale (pixels per cell height), x, y (the cell at the centre), and
// interactive (drag to pan, wheel to zoom). It resizes with its box, draws nothing while
// off screen, and shows in its box why it cannot draw: WebGL2 missing or its context
// lost, or the attribute that was refused and why (over the last good picture).
//
// Every element of a page shares one WebGL2 context: a browser keeps about 16 live
// contexts per page and evicts the oldest beyond that, so one context per element would
// blank a gallery of thumbnails. The shared renderer draws each element's frame in turn
// on a canvas of its own, copied into the element's 2D canvas (as pages with many
// three.js views do).
import { checkCamera, createWallRenderer, SCALE_MAX, SCALE_MIN, MAX_CANVAS, type WallRenderer, type WallRendererOptions } from './render/renderer.js';
import { COORD_LIMIT, type Wall } from './core/wall.js';
import { shadingOption, type PresetName } from './core/shading.js';
import { parseField } from './core/parse.js';
import { quoted } from './core/check.js';

const STYLE = `
:host { display: block; position: relative; width: 300px; height: 150px; overflow: hidden; contain: content; }
canvas { display: block; width: 100%; height: 100%; touch-action: none; }
p { position: absolute; inset: auto 0 0 0; margin: 0; padding: 6px 8px; font: 13px system-ui, sans-serif; color: #fff; background: #a00d; }
p[hidden] { display: none; }
`;

/** Attribute name to renderer option, for the wall's own options. */
const OPTIONS: Readonly<Record<string, keyof WallRendererOptions>> = { seed: 'seed', colors: 'colors', 'max-line': 'maxLine', view: 'view', samples: 'samples', antialias: 'antialias', shading: 'shading' };
/** The options an element draws with where its attributes say nothing. */
const DEFAULTS: WallRendererOptions = { seed: 0, colors: 4, maxLine: 2, view: 'shaded', samples: 1, antialias: true, shading: 'castle', tileable: null, openings: null };

const LOST = 'The WebGL context was lost (the GPU was reset or reclaimed): the wall comes back as soon as the browser restores it.';

/** The tileable attribute's text: a period "WxH" in cells (the renderer checks the sides), or "none" (or empty) for the unbounded wall; RangeError naming it otherwise. */
function parsePeriod(raw: string): { width: number; height: number } | null {
  const text = raw.trim();
  if (text === '' || /^none$/i.test(text)) return null;
  const sides = /^([^x]+)x([^x]+)$/i.exec(text);
  if (!sides) throw new RangeError(`tileable: ${quoted(raw)} is not a period "WIDTHxHEIGHT" in cells (e.g. 16x16) or none`);
  return { width: parseField('tileable width', sides[1]!), height: parseField('tileable height', sides[2]!) };
}

/** A boolean attribute's text: "true" or "false" (any case, spaces around); RangeError naming it otherwise. */
function parseSwitch(name: string, raw: string): boolean {
  const text = raw.trim().toLowerCase();
  if (text !== 'true' && text !== 'false') throw new RangeError(`${name}: ${JSON.stringify(raw)} is not true or false`);
  return text === 'true';
}

/** HTMLElement where there is a DOM; a plain class elsewhere, so that importing this module on a server does not throw. */
const Base = (globalThis.HTMLElement ?? class {}) as typeof HTMLElement;

/** The elements on the page, and the renderer they share (made for the first, disposed after the last). */
const live = new Set<StochasticWallElement>();
let shared: WallRenderer | null = null;

/** The shared renderer, made on first use (on a fresh canvas again when its context was lost for good); throws when WebGL2 is missing. */
function sharedRenderer(fresh = false): WallRenderer {
  if (shared && fresh) {
    shared.dispose();
    shared = null;
  }
  if (!shared) {
    const canvas = document.createElement('canvas');
    const renderer = createWallRenderer(canvas);
    canvas.addEventListener('webglcontextlost', () => live.forEach((e) => e.contextChanged()));
    // After the renderer's own handler (added first), which rebuilds its programs.
    canvas.addEventListener('webglcontextrestored', () => live.forEach((e) => e.contextChanged()));
    shared = renderer;
  }
  return shared;
}

/**
 * The page's resolution in force (devicePixelRatio: a window moved to another screen, a
 * zoom), watched while an element is on the page: a change redraws every element at the
 * new ratio, and the watch is set again for it.
 */
let resolution: MediaQueryList | null = null;
function watchResolution(on: boolean): void {
  resolution?.removeEventListener('change', resolutionChanged);
  resolution = on && typeof matchMedia === 'function' ? matchMedia(`(resolution: ${devicePixelRatio || 1}dppx)`) : null;
  resolution?.addEventListener('change', resolutionChanged);
}
function resolutionChanged(): void {
  watchResolution(true);
  live.forEach((e) => e.contextChanged());
}

/** The <stochastic-wall> element. */
export class StochasticWallElement extends Base {
  static readonly observedAttributes = ['seed', 'colors', 'max-line', 'view', 'samples', 'antialias', 'shading', 'tileable', 'scale', 'x', 'y', 'interactive'];
  private readonly root: ShadowRoot;
  private canvas: HTMLCanvasElement | null = null;
  private context: CanvasRenderingContext2D | null = null;
  /** The shading's cell aspect, for the scale range across a cell. */
  private aspect = 1;
  private readonly message: HTMLParagraphElement;
  /** The options the attributes give (checked), and why the last change was refused ('' when it was not). */
  private options: WallRendererOptions = DEFAULTS;
  private refused = '';
  private connected = false;
  private camera = { x: 0, y: 0, scale: 32 };
  private visible = true;
  private queued = false;
  private drag: { x: number; y: number } | null = null;
  private resizes: ResizeObserver | null = null;
  private sightings: IntersectionObserver | null = null;
  /** Frames drawn so far (it does not draw while off screen). */
  frames = 0;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = STYLE;
    this.message = document.createElement('p');
    this.message.setAttribute('role', 'alert');
    this.message.setAttribute('part', 'message');
    this.message.hidden = true;
    this.root.append(style, this.message);
  }

  /**
   * A wall createWall laid around openings, with the seed, colors and maxLine the
   * attributes give, drawn with its holes transparent (docs/OPENINGS.md); null (the
   * default): the plain wall. A property, not an attribute: openings are data, and the
   * element then needs no wall code of its own. A wall that does not fit is said in the box.
   */
  get openings(): Wall | null {
    return this.laid;
  }
  set openings(wall: Wall | null) {
    this.laid = wall;
    if (this.connected && shared) this.apply();
  }
  private laid: Wall | null = null;

  /** The message shown in the box, or '' when it draws. */
  get error(): string {
    return this.message.hidden ? '' : (this.message.textContent ?? '');
  }

  connectedCallback(): void {
    const canvas = (this.canvas = document.createElement('canvas'));
    canvas.setAttribute('part', 'canvas');
    canvas.addEventListener('pointerdown', this.onDown);
    canvas.addEventListener('pointermove', this.onMove);
    canvas.addEventListener('pointerup', this.onUp);
    canvas.addEventListener('wheel', this.onWheel, { passive: false });
    this.root.prepend(canvas);
    this.context = canvas.getContext('2d');
    this.connected = true;
    live.add(this);
    if (live.size === 1) watchResolution(true);
    try {
      sharedRenderer();
    } catch (e) {
      this.show((e as Error).message);
      return;
    }
    this.resizes = new ResizeObserver(() => this.redraw());
    this.resizes.observe(this);
    this.sightings = new IntersectionObserver((entries) => {
      this.visible = entries.some((e) => e.isIntersecting);
      if (this.visible) this.redraw();
    });
    this.sightings.observe(this);
    this.apply();
  }

  disconnectedCallback(): void {
    this.connected = false;
    this.resizes?.disconnect();
    this.sightings?.disconnect();
    live.delete(this);
    if (live.size === 0) {
      watchResolution(false);
      // Not at once: an element moved to another parent is disconnected, then connected in
      // the same task, and keeps the shared context (no new context, no programs compiled again).
      queueMicrotask(() => {
        if (live.size === 0 && shared) {
          shared.dispose();
          shared = null;
        }
      });
    }
    this.canvas?.remove();
    this.canvas = null;
    this.context = null;
  }

  attributeChangedCallback(): void {
    if (this.connected && shared) this.apply();
  }

  /** The shared context was lost or restored, or the page's resolution changed: say so, or draw again. */
  contextChanged(): void {
    this.show(this.refused || (shared?.contextLost ? LOST : ''));
    this.redraw();
  }

  private show(text: string): void {
    this.message.textContent = text;
    this.message.hidden = !text;
  }

  /** Reads every attribute; a bad one is shown, and the last good picture stays. */
  private apply(): void {
    try {
      const options: Record<string, unknown> = {};
      for (const [attr, option] of Object.entries(OPTIONS)) {
        const raw = this.getAttribute(attr);
        if (raw === null) continue;
        options[option] = option === 'view' || option === 'shading' ? raw.trim() : option === 'antialias' ? parseSwitch(attr, raw) : parseField(attr, raw, attr === 'max-line');
      }
      const period = this.getAttribute('tileable');
      if (period !== null) options.tileable = parsePeriod(period);
      const read = (attr: string, fallback: number) => {
        const raw = this.getAttribute(attr);
        return raw === null ? fallback : parseField(attr, raw);
      };
      const { aspect } = shadingOption(options.shading as PresetName | undefined);
      const camera = checkCamera({ x: read('x', 0), y: read('y', 0), scale: read('scale', 32) }, aspect);
      const next = { ...DEFAULTS, ...options, openings: this.laid };
      // Checked (and compiled) by the renderer itself, so a refusal is its own message. A
      // context still lost when the page asks for a change gets a fresh one (the browser
      // does not restore a context it evicted).
      sharedRenderer(shared?.contextLost === true).set(next);
      this.options = next;
      this.camera = camera;
      this.aspect = aspect;
      this.refused = '';
    } catch (e) {
      this.refused = (e as Error).message;
    }
    this.show(this.refused || (shared?.contextLost ? LOST : ''));
    this.redraw();
  }

  private redraw(): void {
    if (this.queued || !this.connected || !shared) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      if (!this.connected || !this.visible || !this.context || !shared) return;
      try {
        this.draw(shared, this.context);
      } catch (e) {
        this.show((e as Error).message);
      }
    });
  }

  /** Draws this element's frame with the shared renderer and copies it into the box. */
  private draw(renderer: WallRenderer, context: CanvasRenderingContext2D): void {
    if (renderer.contextLost) return;
    const dpr = devicePixelRatio || 1;
    const size = (css: number) => Math.min(MAX_CANVAS, Math.max(1, Math.round(css * dpr)));
    const width = size(this.clientWidth), height = size(this.clientHeight);
    // In device pixels, kept inside the renderer's range across a cell and up it (a
    // devicePixelRatio below 1 included).
    const scale = Math.min(SCALE_MAX / Math.max(1, this.aspect), Math.max(SCALE_MIN / Math.min(1, this.aspect), this.camera.scale * dpr));
    renderer.set(this.options);
    renderer.resize(width, height);
    renderer.render({ ...this.camera, scale });
    if (renderer.contextLost) return;
    const canvas = context.canvas;
    if (canvas.width !== width || canvas.height !== height) Object.assign(canvas, { width, height });
    context.imageSmoothingEnabled = false;
    // Holes are transparent: the last picture must not show through them.
    context.clearRect(0, 0, width, height);
    context.drawImage(renderer.canvas, 0, 0);
    this.frames++;
  }

  private readonly onDown = (e: PointerEvent) => {
    if (!this.hasAttribute('interactive')) return;
    this.drag = { x: e.clientX, y: e.clientY };
    (e.target as Element).setPointerCapture(e.pointerId);
  };

  private readonly onMove = (e: PointerEvent) => {
    if (!this.drag) return;
    const limit = COORD_LIMIT - 1;
    const c = this.camera;
    c.x = Math.max(-limit, Math.min(limit, c.x - (e.clientX - this.drag.x) / c.scale));
    c.y = Math.max(-limit, Math.min(limit, c.y + (e.clientY - this.drag.y) / c.scale));
    this.drag = { x: e.clientX, y: e.clientY };
    this.redraw();
  };

  private readonly onUp = () => {
    this.drag = null;
  };

  private readonly onWheel = (e: WheelEvent) => {
    if (!this.hasAttribute('interactive')) return;
    e.preventDefault();
    this.camera.scale = Math.max(2, Math.min(512, this.camera.scale * Math.exp(-e.deltaY * 0.001)));
    this.redraw();
  };
}

if (typeof customElements !== 'undefined' && !customElements.get('stochastic-wall')) customElements.define('stochastic-wall', StochasticWallElement);

declare global {
  interface HTMLElementTagNameMap {
    'stochastic-wall': StochasticWallElement;
  }
}
