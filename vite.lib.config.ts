// The npm package's JavaScript: one ES module per subpath (src/<name>.ts to
// dist/<name>.js), shared code split into chunks, GLSL and WGSL files inlined as strings (so the
// shipped code needs no bundler; without their comments: scripts/vite-glsl.ts),
// dependencies left as imports. Types come from tsc
// (tsconfig.build.json), never written by hand.
import { defineConfig } from 'vite';
import { glslWithoutComments } from './scripts/vite-glsl.js';

/** The package's subpaths, by entry name: '.' is index. */
export const ENTRIES = ['index', 'internals', 'glsl', 'wgsl', 'render', 'three', 'tsl', 'element', 'r3f', 'babylon'] as const;

export default defineConfig({
  plugins: [glslWithoutComments()],
  // The hash-call counters are for npm run bench, not for users (src/core/hash.ts).
  define: { __WALL_COUNT_CALLS__: 'false' },
  publicDir: false,
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    sourcemap: true,
    minify: false,
    target: 'es2022',
    lib: {
      entry: Object.fromEntries(ENTRIES.map((e) => [e, `src/${e}.ts`])),
      formats: ['es'],
    },
    rollupOptions: {
      external: ['twgl.js', 'three', /^three\//, 'react', 'react-dom', /^@react-three\//, /^@babylonjs\//, /^stochastic-wall\//],
      output: { chunkFileNames: 'chunks/[name]-[hash].js' },
    },
  },
});
