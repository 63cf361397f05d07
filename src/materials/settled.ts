// Waiting for the GPU without holding the page's thread: a fence, asked between tasks
// (WebGL 2 updates a fence's status between tasks only). The bakes wait on it between
// slices; the renderer's read-back (render/readback.ts) before it reads a pixel buffer.

/** A promise of the GPU having done every command `gl` was given so far (a fence, polled): at once on a lost context. */
export function glSettled(gl: WebGL2RenderingContext): Promise<void> {
  const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (!fence) return Promise.resolve();
  gl.flush();
  return new Promise((resolve) => {
    const poll = () => {
      if (gl.clientWaitSync(fence, 0, 0) === gl.TIMEOUT_EXPIRED && !gl.isContextLost()) return void setTimeout(poll, 1);
      gl.deleteSync(fence);
      resolve();
    };
    poll();
  });
}
