// A test page bundled against another release of three.js (esbuild): the page and the
// package's sources as Vite serves them (stochastic-wall's names resolved to src/, the
// shaders' `?raw` text without comments, as scripts/vite-glsl.ts gives it), with `three`
// resolved to `threeModule` instead of the installed three. The tests route the bundle
// to the page, so the same harness and checks run on both releases.
import { build, type Plugin } from 'esbuild';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { stripComments } from '../src/library/include.js';

const root = join(import.meta.dirname, '..');

/** Resolves three to `threeModule`, the package's names to src/, and `?raw` shader imports to their text. */
function sources(threeModule: string): Plugin {
  return {
    name: 'stochastic-wall:test-sources',
    setup(b) {
      b.onResolve({ filter: /^three$/ }, () => ({ path: threeModule }));
      b.onResolve({ filter: /^stochastic-wall(\/\w+)?$/ }, (a) => ({ path: join(root, 'src', `${a.path === 'stochastic-wall' ? 'index' : a.path.slice('stochastic-wall/'.length)}.ts`) }));
      b.onResolve({ filter: /\.(glsl|wgsl)\?raw$/ }, (a) => ({ path: join(a.resolveDir, a.path.slice(0, -'?raw'.length)), namespace: 'raw' }));
      b.onLoad({ filter: /.*/, namespace: 'raw' }, (a) => ({ contents: `export default ${JSON.stringify(stripComments(readFileSync(a.path, 'utf8')))};`, loader: 'js' }));
    },
  };
}

/** The page `entry` (a path from the repository root) bundled with three resolved to `threeModule` (a path from the root). */
export async function bundleWith(entry: string, threeModule: string): Promise<string> {
  const out = await build({ entryPoints: [join(root, entry)], bundle: true, format: 'esm', write: false, logLevel: 'silent', plugins: [sources(join(root, threeModule))] });
  return out.outputFiles[0]!.text;
}

/** TypeScript source `code` (a module, as pasted into an app's main.ts, or main.tsx with React's automatic JSX) bundled as a bundler would: its imports resolved as in `bundleWith`. */
export async function bundleCode(code: string, threeModule: string, loader: 'ts' | 'tsx'): Promise<string> {
  const out = await build({ stdin: { contents: code, loader, resolveDir: root, sourcefile: `main.${loader}` }, jsx: 'automatic', define: { 'process.env.NODE_ENV': '"development"' }, bundle: true, format: 'esm', write: false, logLevel: 'silent', plugins: [sources(join(root, threeModule))] });
  return out.outputFiles[0]!.text;
}

/** Serves `script` as a page of its own at `path` (.html; the script beside it as .js) on the test server's origin. */
export async function routePage(page: Page, path: string, script: string): Promise<void> {
  const js = path.replace(/\.html$/, '.js');
  await page.route(`**${path}`, (r) => r.fulfill({ contentType: 'text/html', body: `<!doctype html><html lang="en"><head><meta charset="utf-8" /></head><body><script type="module" src="${js}"></script></body></html>` }));
  await page.route(`**${js}`, (r) => r.fulfill({ contentType: 'text/javascript', body: script }));
}

/** README.md's ```<lang> <tag> block as it is, bundled as a bundler would bundle an app's main file (three resolved to the installed three), served as the page at `path` (.html). */
export async function routeReadmeBlock(page: Page, path: string, tag: string, loader: 'ts' | 'tsx'): Promise<void> {
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  const code = new RegExp('```' + loader + ' ' + tag + '\\n([\\s\\S]*?)```').exec(readme)?.[1];
  if (!code) throw new Error(`README.md has no \`\`\`${loader} ${tag} block`);
  await routePage(page, path, await bundleCode(code, 'node_modules/three/build/three.module.js', loader));
}
