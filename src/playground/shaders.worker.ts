// The shader programs the page is about to draw with, compiled here first (docs/PLAYGROUND.md,
// "A first load that never stalls"). A link on SwiftShader takes hundreds of milliseconds,
// and the page's first question about a program waits for it; a program linked here is in
// the GPU process's program cache, so the page's own link of the same source is quick.
import { compileProgram, viewFragment, type ProgramKey } from '../render/programs.js';

/** A program to compile, numbered. */
export interface ShadersRequest {
  id: number;
  key: ProgramKey;
}

/** The program of request `id` compiled, or why not (the page then compiles it alone). */
export type ShadersReply = { id: number } | { id: number; error: string };

let gl: WebGL2RenderingContext | null = null;
self.onmessage = (e: MessageEvent<ShadersRequest>) => {
  const { id, key } = e.data;
  try {
    gl ??= new OffscreenCanvas(1, 1).getContext('webgl2');
    if (!gl) throw new Error('no WebGL2 in workers');
    gl.deleteProgram(compileProgram(gl, viewFragment(key)).program);
    self.postMessage({ id } satisfies ShadersReply);
  } catch (err) {
    self.postMessage({ id, error: (err as Error).message } satisfies ShadersReply);
  }
};
