import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { glslWithoutComments } from './scripts/vite-glsl.js';

// The playground, the examples and the test pages import the package by name, as a user
// would; in this repository those names resolve to the sources.
const src = fileURLToPath(new URL('./src/', import.meta.url));

export default defineConfig({
  // WALL_VITE_CACHE: the browser tests' server keeps its own cache, so that it runs beside
  // npm start (Vite allows one dev process per cache folder; docs/PLAYGROUND.md, "Ports").
  cacheDir: process.env.WALL_VITE_CACHE || 'node_modules/.vite',
  plugins: [glslWithoutComments()],
  server: { port: 5173 },
  preview: { port: 4173 },
  resolve: {
    alias: [
      { find: /^stochastic-wall$/, replacement: `${src}index.ts` },
      { find: /^stochastic-wall\/(internals|glsl|wgsl|render|three|tsl|element|r3f|babylon)$/, replacement: `${src}$1.ts` },
    ],
  },
});
