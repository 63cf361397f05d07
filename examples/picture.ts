// The picture the examples give their tests and the gallery: the scene drawn into a render
// target and read back as a PNG, for a WebGPU canvas cannot be screenshot headless on
// SwiftShader (and one that is presented there loses its device).
import type * as ThreeNS from 'three';

/** What picture draws: the size, and the target's multisampling (three's `samples`: 0, none, as a test comparing pixels wants). */
export interface PictureSize {
  width: number;
  height: number;
  samples: number;
}

/**
 * The scene as `camera` sees it, drawn into a target of `renderer` (WebGLRenderer or
 * WebGPURenderer, with `THREE` its own classes) at `size`, the camera's aspect that of the
 * picture meanwhile, and read back as a PNG data URL, rows from the top.
 */
export async function picture(THREE: typeof ThreeNS, renderer: ThreeNS.WebGLRenderer, scene: ThreeNS.Scene, camera: ThreeNS.PerspectiveCamera, size: PictureSize): Promise<string> {
  const { width, height, samples } = size;
  const webgpu = 'isWebGPURenderer' in renderer;
  const target = new THREE.WebGLRenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace, samples });
  const aspect = camera.aspect;
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  renderer.setRenderTarget(null);
  camera.aspect = aspect;
  camera.updateProjectionMatrix();
  const px = new Uint8Array(4 * width * height);
  if (webgpu) px.set(new Uint8Array(await (renderer as unknown as { readRenderTargetPixelsAsync(t: unknown, x: number, y: number, w: number, h: number): Promise<ArrayLike<number>> }).readRenderTargetPixelsAsync(target, 0, 0, width, height)));
  else renderer.readRenderTargetPixels(target, 0, 0, width, height, px);
  target.dispose();
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const image = new ImageData(width, height);
  // GL counts rows from the bottom, WebGPU from the top.
  for (let y = 0; y < height; y++) {
    const row = webgpu ? y : height - 1 - y;
    image.data.set(px.subarray(4 * width * row, 4 * width * (row + 1)), 4 * width * y);
  }
  canvas.getContext('2d')!.putImageData(image, 0, 0);
  return canvas.toDataURL('image/png');
}
