// stochastic-wall/element: <stochastic-wall>, a live wall in any web page with one
// module script. Importing this module defines the element (its one side effect).
//
// Attributes: seed, colors, max-line ("Infinity" for no limit), view, samples, shading
// (a preset's name), scale (pixels per cell height), x, y (the cell at the centre), and
// interactive (drag to pan, wheel to zoom). It resizes with its box, draws nothing while off screen, and shows in its
// box why it cannot draw: WebGL2 missing, or the attribute that was refused and why
// (over the last good picture).
import { checkCamera, createWallRenderer, SCALE_MAX, MAX_CANVAS, type WallRenderer, type WallRendererOptions, type WallView } from './render/renderer.js';
import { COORD_LIMIT } from './core/wall.js';
import { shadingOption, type PresetName } from './core/shading.js';
import { parseField } from './core/parse.js';

const STYLE = `
:host { display: block; position: relative; width: 300px; height: 150px; overflow: hidden; contain: content; }
canvas { display: block; width: 100%; height: 100%; touch-action: none; }
p { position: absolute; inset: auto 0 0 0; margin: 0; padding: 6px 8px; font: 13px system-ui, sans-serif; color: #fff; background: #a00d; }
p[hidden] { display: none; }
`;

/** Attribute name to renderer option, for the wall's own options. */
const OPTIONS: Readonly<Record<string, keyof WallRendererOptions>> = { seed: 'seed', colors: 'colors', 'max-line': 'maxLine', view: 'view', samples: 'samples', shading: 'shading' };

/** HTMLElement where there is a DOM; a plain class elsewhere, so that importing this module on a server does not throw. */
const Base = (globalThis.HTMLElement ?? class {}) as typeof HTMLElement;

/** The <stochastic-wall> element. */
export class StochasticWallElement extends Base {
  static readonly observedAttributes = ['seed', 'colors', 'max-line', 'view', 'samples', 'shading', 'scale', 'x', 'y', 'interactive'];
  private readonly root: ShadowRoot;
  private canvas: HTMLCanvasElement | null = null;
  /** The shading's cell aspect, for the largest scale the renderer takes. */
  private aspect = 1;
  private readonly message: HTMLParagraphElement;
  private renderer: WallRenderer | null = null;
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

  /** The message shown in the box, or '' when it draws. */
  get error(): string {
    return this.message.hidden ? '' : (this.message.textContent ?? '');
  }

  connectedCallback(): void {
    // A canvas per connection: a disposed renderer releases its canvas's context.
    const canvas = (this.canvas = document.createElement('canvas'));
    canvas.setAttribute('part', 'canvas');
    canvas.addEventListener('pointerdown', this.onDown);
    canvas.addEventListener('pointermove', this.onMove);
    canvas.addEventListener('pointerup', this.onUp);
    canvas.addEventListener('wheel', this.onWheel, { passive: false });
    this.root.prepend(canvas);
    try {
      this.renderer = createWallRenderer(canvas);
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
    this.resizes?.disconnect();
    this.sightings?.disconnect();
    this.renderer?.dispose();
    this.renderer = null;
    this.canvas?.remove();
    this.canvas = null;
  }

  attributeChangedCallback(): void {
    if (this.renderer) this.apply();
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
        options[option] = option === 'view' || option === 'shading' ? raw.trim() : parseField(attr, raw, attr === 'max-line');
      }
      const read = (attr: string, fallback: number) => {
        const raw = this.getAttribute(attr);
        return raw === null ? fallback : parseField(attr, raw);
      };
      const { aspect } = shadingOption(options.shading as PresetName | undefined);
      const camera = checkCamera({ x: read('x', 0), y: read('y', 0), scale: read('scale', 32) }, aspect);
      this.renderer!.set({ seed: 0, colors: 4, maxLine: 2, view: 'shaded', samples: 1, shading: 'castle', ...options });
      this.camera = camera;
      this.aspect = aspect;
      this.show('');
    } catch (e) {
      this.show((e as Error).message);
    }
    this.redraw();
  }

  private redraw(): void {
    if (this.queued || !this.renderer) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      if (!this.renderer || !this.visible) return;
      const dpr = devicePixelRatio || 1;
      const size = (css: number) => Math.min(MAX_CANVAS, Math.max(1, Math.round(css * dpr)));
      this.renderer.resize(size(this.clientWidth), size(this.clientHeight));
      this.renderer.render({ ...this.camera, scale: Math.min(SCALE_MAX / Math.max(1, this.aspect), this.camera.scale * dpr) });
      this.frames++;
    });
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
