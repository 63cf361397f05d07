// No engine: the library string (stochastic-wall/wgsl) in front of a shader of our own,
// drawn with plain WebGPU calls. Each pixel shows its brick's random value as a grey,
// darker in the mortar: the same bricks the core gives (a test compares them), and the
// same picture as examples/webgl2.
import { library } from 'stochastic-wall/wgsl';

/** Where the canvas looks: the cell at its centre and pixels per cell. */
export const VIEW = { x: 12.5, y: -3.25, scale: 16, seed: 7, colors: 5, maxLine: 3 };

const shader = `${library}
@group(0) @binding(0) var<uniform> size: vec2f;

@vertex fn vertex(@builtin(vertex_index) i: u32) -> @builtin(position) vec4f {
  return vec4f(f32((i & 1u) << 2u) - 1.0, f32((i & 2u) << 1u) - 1.0, 0.0, 1.0);
}

@fragment fn fragment(@builtin(position) at: vec4f) -> @location(0) vec4f {
  // WebGPU counts rows from the top; the wall's y goes up.
  let pixel = vec2f(at.x, size.y - at.y);
  let p = vec2f(${VIEW.x}, ${VIEW.y}) + (pixel - 0.5 * size) / ${VIEW.scale.toFixed(1)};
  let k = wallBrick(p, WallParams(${VIEW.seed.toFixed(1)}, ${VIEW.colors.toFixed(1)}, ${VIEW.maxLine.toFixed(1)}));
  let grey = 0.35 + 0.5 * k.random;
  return vec4f(vec3f(select(grey, 0.4 * grey, k.distance < 0.04)), 1.0);
}`;

const canvas = document.querySelector<HTMLCanvasElement>('#wall')!;
// ?offscreen: no canvas, only the read-back. Headless Chromium on SwiftShader (the tests)
// loses its WebGPU instance once a WebGPU canvas is presented (docs/WGSL.md).
const onScreen = !new URLSearchParams(location.search).has('offscreen');
const status = document.querySelector('#status')!;

/** Sets WebGPU up and draws; returns what reads the picture back, or null with a message in #status. */
async function start(): Promise<(() => Promise<Uint8Array>) | null> {
  const adapter = await navigator.gpu?.requestAdapter();
  if (!adapter) {
    status.textContent = 'WebGPU is not available in this browser.';
    return null;
  }
  const device = await adapter.requestDevice();
  const format = navigator.gpu.getPreferredCanvasFormat();
  const module = device.createShaderModule({ code: shader });
  // Compiler errors, line-numbered, the bad line marked.
  const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
  if (errors.length) {
    const lines = shader.split('\n');
    status.innerHTML = `<pre>${errors.map((m) => `${m.lineNum}: ${lines[m.lineNum - 1]}\n^^^ ${m.message}`).join('\n')}</pre>`;
    return null;
  }
  const pipeline = device.createRenderPipeline({ layout: 'auto', vertex: { module }, fragment: { module, targets: [{ format }] } });
  const size = device.createBuffer({ size: 8, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
  device.queue.writeBuffer(size, 0, new Float32Array([canvas.width, canvas.height]));
  const group = device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries: [{ binding: 0, resource: { buffer: size } }] });
  const draw = (target: GPUTexture, encoder: GPUCommandEncoder) => {
    const pass = encoder.beginRenderPass({ colorAttachments: [{ view: target.createView(), loadOp: 'clear', storeOp: 'store' }] });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, group);
    pass.draw(3);
    pass.end();
  };
  if (onScreen) {
    const context = canvas.getContext('webgpu')!;
    context.configure({ device, format, alphaMode: 'opaque' });
    const encoder = device.createCommandEncoder();
    draw(context.getCurrentTexture(), encoder);
    device.queue.submit([encoder.finish()]);
  }
  status.textContent = `${library.length} characters of WGSL, one draw call (${adapter.info.vendor} ${adapter.info.architecture}).`;
  // The same draw into a texture of our own, copied to a buffer: the picture as RGBA
  // bytes, rows from the top (a headless browser may not show a WebGPU canvas at all).
  return async () => {
    const { width, height } = canvas;
    const texture = device.createTexture({ size: [width, height], format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
    const read = device.createBuffer({ size: width * height * 4, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const encoder = device.createCommandEncoder();
    draw(texture, encoder);
    encoder.copyTextureToBuffer({ texture }, { buffer: read, bytesPerRow: width * 4 }, [width, height]);
    device.queue.submit([encoder.finish()]);
    await read.mapAsync(GPUMapMode.READ);
    const px = new Uint8Array(read.getMappedRange().slice(0));
    read.destroy();
    texture.destroy();
    // The canvas format may be BGRA: swap to RGBA.
    if (format === 'bgra8unorm') for (let k = 0; k < px.length; k += 4) [px[k], px[k + 2]] = [px[k + 2]!, px[k]!];
    return px;
  };
}

Object.assign(window, { example: { VIEW, pixels: await start(), ready: true } });
