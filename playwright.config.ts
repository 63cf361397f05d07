import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';
import { freePort, portFrom } from './scripts/port.js';

// Debian's Chromium on SwiftShader (browsers cannot be downloaded here); the
// background-networking flags stop it calling out of a closed network.
const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
if (!existsSync(executablePath)) {
  throw new Error(`Chromium not found at ${executablePath}: run "node scripts/setup.mjs --chromium" or set CHROMIUM_PATH`);
}

// WALL_TEST_PORT: the test server's port, else a free one. The runner picks it once and
// puts it in its environment, which the workers inherit (they load this file again).
process.env.WALL_TEST_PORT = String(portFrom('WALL_TEST_PORT', process.env) || freePort());
const origin = `http://127.0.0.1:${process.env.WALL_TEST_PORT}`;

export default defineConfig({
  testDir: 'e2e',
  timeout: 60_000,
  workers: 1,
  reporter: [['list']],
  use: {
    baseURL: origin,
    viewport: { width: 640, height: 400 },
    launchOptions: {
      executablePath,
      args: [
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
        // WebGPU (e2e/webgpu.spec.ts): on SwiftShader too, for pages served over http.
        '--enable-unsafe-webgpu',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
        '--no-sandbox',
        '--disable-quic',
      ],
    },
  },
  webServer: {
    // The README's start command itself, on the test port, with its own Vite cache so that
    // it runs beside a playground started from the same checkout.
    command: `npm start -- --port ${process.env.WALL_TEST_PORT} --strictPort --host 127.0.0.1`,
    env: { WALL_VITE_CACHE: 'node_modules/.vite-test' },
    url: origin,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
