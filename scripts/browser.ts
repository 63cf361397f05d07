// The headless Chromium of the scripts that drive it (npm run bench, npm run gallery):
// Debian's build (browsers cannot be downloaded here), or CHROMIUM_PATH, with the
// background-networking flags that stop it calling out of a closed network.
import { chromium, type Browser } from '@playwright/test';

/**
 * Launches Chromium on the ANGLE backend `angle`: swiftshader (the default, a CPU
 * rasteriser), or vulkan, gl, ... on a machine with a GPU.
 */
export function launchChromium(angle = 'swiftshader'): Promise<Browser> {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    args: [`--use-angle=${angle}`, ...(angle === 'swiftshader' ? ['--enable-unsafe-swiftshader'] : ['--enable-gpu', '--use-gl=angle']), '--enable-unsafe-webgpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--no-sandbox', '--ignore-gpu-blocklist'],
  });
}
