// No engine: the library string (stochastic-wall/glsl) in front of a main of our own,
// drawn with plain WebGL2 calls. Each pixel shows its brick's random value as a grey,
// darker in the mortar: the same bricks the core gives (a test compares them).
import { library } from 'stochastic-wall/glsl';

/** Where the canvas looks: the cell at its centre and pixels per cell. */
export const VIEW = { x: 12.5, y: -3.25, scale: 16, seed: 7, colors: 5, maxLine: 3 };

const fragment = `#version 300 es
precision highp float;
precision highp int;
${library}
uniform vec2 size;
out vec4 color;
void main() {
  vec2 p = vec2(${VIEW.x}, ${VIEW.y}) + (gl_FragCoord.xy - 0.5 * size) / ${VIEW.scale.toFixed(1)};
  WallBrick k = wallBrick(p, WallParams(${VIEW.seed.toFixed(1)}, ${VIEW.colors.toFixed(1)}, ${VIEW.maxLine.toFixed(1)}));
  float grey = 0.35 + 0.5 * k.random;
  color = vec4(vec3(k.distance < 0.04 ? 0.4 * grey : grey), 1.0);
}`;
const vertex = `#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}`;

function compile(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const s = gl.createShader(type)!;
  gl.shaderSource(s, source);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'compile failed');
  return s;
}

const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
const status = document.querySelector('#status')!;
const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false });
if (!gl) {
  status.textContent = 'WebGL2 is not available in this browser.';
} else {
  const program = gl.createProgram()!;
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, vertex));
  gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, fragment));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program) ?? 'link failed');
  gl.useProgram(program);
  gl.bindVertexArray(gl.createVertexArray());
  gl.uniform2f(gl.getUniformLocation(program, 'size'), canvas.width, canvas.height);
  gl.viewport(0, 0, canvas.width, canvas.height);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  status.textContent = `${library.length} characters of GLSL, one draw call.`;
}
Object.assign(window, { example: { VIEW, ready: true } });
