import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { glslWithoutComments } from './scripts/vite-glsl.js';

// The playground, the examples and the test pages import the package by name, as a user
// would; in this repository those names resolve to the sources.
const src = fileURLToPath(new URL('./src/', import.meta.url));

export default defineConfig({
  plugins: [glslWithoutComments()],
  server: { port: 5173 },
  preview: { port: 4173 },
  resolve: {
    alias: [
      { find: /^stochastic-wall$/, replacement: `${src}index.ts` },
      { find: /^stochastic-wall\/(internals|glsl|render|three|element)$/, replacement: `${src}$1.ts` },
    ],
  },
});
