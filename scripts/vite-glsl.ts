// A Vite plugin for the GLSL and WGSL of shaders/: a `?raw` import of a .glsl or .wgsl file gives its text
// without comments or blank lines (src/library/include.ts, stripComments), in the dev
// server, the tests and the package alike. The files themselves, and the raw chunks the
// package ships under stochastic-wall/shaders/, keep their comments.
import { readFileSync } from 'node:fs';
import type { Plugin } from 'vite';
import { stripComments } from '../src/library/include.js';

export function glslWithoutComments(): Plugin {
  return {
    name: 'stochastic-wall:glsl-without-comments',
    enforce: 'pre',
    load(id) {
      if (!id.endsWith('.glsl?raw') && !id.endsWith('.wgsl?raw')) return null;
      const file = id.slice(0, -'?raw'.length);
      this.addWatchFile(file);
      return `export default ${JSON.stringify(stripComments(readFileSync(file, 'utf8')))};`;
    },
  };
}
