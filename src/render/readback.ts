/**
 * Pixels read back without holding the page's thread (docs/RENDERER.md, "Reading back"):
 * a readPixels into memory waits until the GPU has drawn them (a tenth of a second and
 * more on SwiftShader, seconds for a first draw that builds its pipeline). Into a pixel
 * buffer instead, then out of it once a fence says the GPU has passed the copy.
 */
import { glSettled } from '../materials/settled.js';

/** The w x h pixels of the framebuffer bound to `gl`, rows bottom first, into `out` (RGBA bytes or floats); leaves `out` as it was when the context is lost meanwhile. */
export async function readPixelsAsync(gl: WebGL2RenderingContext, out: Uint8Array<ArrayBuffer> | Float32Array<ArrayBuffer>, width: number, height: number): Promise<void> {
  const buffer = gl.createBuffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, out.byteLength, gl.STREAM_READ);
  gl.readPixels(0, 0, width, height, gl.RGBA, out instanceof Float32Array ? gl.FLOAT : gl.UNSIGNED_BYTE, 0);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  await glSettled(gl);
  if (gl.isContextLost()) return;
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
  gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, out);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  gl.deleteBuffer(buffer);
}
