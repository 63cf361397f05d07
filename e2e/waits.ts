// What a page's thread asks of the GPU that makes it wait (docs/PLAYGROUND.md, "A page
// that answers at once"). A test here never asserts a time: a main-thread task's length
// on a 2-core machine that also runs SwiftShader says more of the machine than of the
// page. What keeps the page's tasks short is structural, and that is what these record:
// - a wait: a WebGL call that blocks until the GPU has caught up (a readPixels into
//   memory, finish, getError, a clientWaitSync with a timeout);
// - a link: a program linked on the page's thread (its fragment source), which waits for
//   the link unless the same source was linked in the shader worker first;
// - a warmed key: a program key that a worker has linked and said so.
import type { Page } from '@playwright/test';

/** What watchGpu has seen since the page opened (or the last take). */
export interface GpuRecord {
  waits: string[];
  /** The fragment source of every program linked on the page's thread, in order, with the number of keys warmed before it. */
  links: { fragment: string; warmedBefore: number }[];
  /** The program keys a worker has linked and answered for (no error), in the order of the answers. */
  warmed: unknown[];
}

declare global {
  interface Window {
    gpuWatch?: GpuRecord & { own: number };
  }
}

/** A page init script: records the page's GPU waits, links and warmed keys in window.gpuWatch (a test's own read-backs run with gpuWatch.own raised). */
export function watchGpu(): void {
  const record: GpuRecord & { own: number } = { waits: [], links: [], warmed: [], own: 0 };
  window.gpuWatch = record;
  const proto = WebGL2RenderingContext.prototype;
  // Kept here, not asked of the context: asking is itself a round trip to the GPU process.
  const sources = new WeakMap<WebGLShader, string>(), fragments = new WeakMap<WebGLProgram, WebGLShader>(), isFragment = new WeakSet<WebGLShader>();
  const wrap = <K extends 'readPixels' | 'finish' | 'getError' | 'clientWaitSync' | 'shaderSource' | 'attachShader' | 'linkProgram'>(name: K, before: (gl: WebGL2RenderingContext, args: Parameters<WebGL2RenderingContext[K]>) => void) => {
    const original = proto[name] as (...a: unknown[]) => unknown;
    Object.defineProperty(proto, name, {
      configurable: true,
      writable: true,
      value: function (this: WebGL2RenderingContext, ...args: Parameters<WebGL2RenderingContext[K]>) {
        if (!record.own) before(this, args);
        return original.apply(this, args);
      },
    });
  };
  const stack = () => (new Error().stack ?? '').split('\n').slice(3, 6).map((l) => l.trim()).join(' < ');
  wrap('readPixels', (gl) => !gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING) && record.waits.push(`readPixels into memory: ${stack()}`));
  wrap('finish', () => record.waits.push(`finish: ${stack()}`));
  wrap('getError', () => record.waits.push(`getError: ${stack()}`));
  wrap('clientWaitSync', (_gl, args) => Number(args[2]) > 0 && record.waits.push(`clientWaitSync(${String(args[2])} ns): ${stack()}`));
  const create = proto.createShader;
  proto.createShader = function (this: WebGL2RenderingContext, type: GLenum) {
    const shader = create.call(this, type);
    if (shader && type === this.FRAGMENT_SHADER) isFragment.add(shader);
    return shader;
  };
  wrap('shaderSource', (_gl, [shader, source]) => sources.set(shader, source));
  wrap('attachShader', (_gl, [program, shader]) => isFragment.has(shader) && fragments.set(program, shader));
  wrap('linkProgram', (_gl, [program]) => {
    const shader = fragments.get(program);
    record.links.push({ fragment: (shader && sources.get(shader)) ?? '(unknown)', warmedBefore: record.warmed.length });
  });
  // A worker's reply is seen before the page's own listener (added after construction), so
  // a link that the reply lets go on comes after it in the record.
  const Native = window.Worker;
  window.Worker = class extends Native {
    readonly #asked = new Map<unknown, unknown>();
    constructor(...args: ConstructorParameters<typeof Worker>) {
      super(...args);
      this.addEventListener('message', (e: MessageEvent<{ id?: unknown; error?: unknown } | null>) => {
        const reply = e.data;
        if (reply && typeof reply === 'object' && this.#asked.has(reply.id) && !('error' in reply)) record.warmed.push(this.#asked.get(reply.id));
      });
    }
    override postMessage(...args: [unknown, ...unknown[]]): void {
      const message = args[0] as { id?: unknown; key?: unknown } | null;
      if (message && typeof message === 'object' && 'key' in message && 'id' in message) this.#asked.set(message.id, message.key);
      (super.postMessage as (...a: unknown[]) => void)(...args);
    }
  };
}

/** What the page's watcher has recorded since the last take, and empties it. */
export async function takeGpu(page: Page): Promise<GpuRecord> {
  return page.evaluate(() => {
    const r = window.gpuWatch!;
    const taken = { waits: r.waits.splice(0), links: r.links.splice(0), warmed: [...r.warmed] };
    return taken;
  });
}
