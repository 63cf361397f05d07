// Float read-back for the test pages: a program drawn into an RGBA32F target
// (EXT_color_buffer_float) and its pixels returned, so that shaders are compared with
// the core without 8-bit rounding.
import * as twgl from 'twgl.js';

/** Draws `p` with `uniforms` (full-screen triangle, `vao`) into a w x h RGBA32F target and reads it back; throws on a GL error. */
export function drawFloat(gl: WebGL2RenderingContext, vao: WebGLVertexArrayObject | null, p: twgl.ProgramInfo, uniforms: Record<string, unknown>, w: number, h: number): Float32Array {
  const fb = twgl.createFramebufferInfo(gl, [{ internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, min: gl.NEAREST, mag: gl.NEAREST }], w, h);
  gl.viewport(0, 0, w, h);
  gl.useProgram(p.program);
  gl.bindVertexArray(vao);
  twgl.setUniforms(p, uniforms);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const out = new Float32Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, out);
  const err = gl.getError();
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.deleteFramebuffer(fb.framebuffer);
  for (const t of fb.attachments) gl.deleteTexture(t as WebGLTexture);
  if (err !== gl.NO_ERROR) throw new Error(`GL error ${err}`);
  return out;
}
