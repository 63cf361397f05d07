import { defineConfig } from 'vitest/config';
import { fileURLToPath } from 'node:url';

// The examples import the package by name, as a user would; here those names resolve to
// the sources (as vite.config.ts resolves them for the pages).
const src = fileURLToPath(new URL('./src/', import.meta.url));

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    testTimeout: 120_000,
  },
  resolve: {
    alias: [
      { find: /^stochastic-wall$/, replacement: `${src}index.ts` },
      { find: /^stochastic-wall\/(internals|glsl|wgsl|render|three|tsl|element)$/, replacement: `${src}$1.ts` },
    ],
  },
});
