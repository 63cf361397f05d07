// The npm package as a user gets it: `npm pack`, then a fresh project installs the
// tarball (no dependencies, so no network), imports it by name with its types, and
// runs the README example.
import { describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { readmeExample } from './helpers.js';

const root = resolve(__dirname, '..');
const sh = (cmd: string, args: string[], cwd: string) => execFileSync(cmd, args, { cwd, encoding: 'utf8', timeout: 120_000 });

describe('npm package', () => {
  it('packs, installs into a fresh project, type-checks and runs the README example', () => {
    const dir = mkdtempSync(join(tmpdir(), 'pack-'));
    try {
      // Packed from a copy of the sources: prepack rebuilds dist/, which other tests read.
      const copy = join(dir, 'src-copy');
      for (const f of ['package.json', 'README.md', 'tsconfig.json', 'tsconfig.build.json', 'src', 'shaders', 'scripts']) cpSync(join(root, f), join(copy, f), { recursive: true });
      symlinkSync(join(root, 'node_modules'), join(copy, 'node_modules'));
      sh('npm', ['pack', '--silent', '--pack-destination', dir], copy);
      const tarball = readdirSync(dir).find((f) => f.endsWith('.tgz'))!;
      const files = sh('tar', ['-tzf', join(dir, tarball)], dir).split('\n').filter(Boolean);
      for (const f of ['package/dist/index.js', 'package/dist/index.d.ts', 'package/dist/stochastic-wall.glsl', 'package/shaders/tiling.glsl', 'package/README.md']) {
        expect(files).toContain(f);
      }
      expect(files.filter((f) => /^package\/(src|tests|e2e|bench|node_modules)\//.test(f))).toEqual([]);

      const app = join(dir, 'app');
      mkdirSync(app);
      writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', private: true, type: 'module' }));
      sh('npm', ['install', '--silent', '--offline', '--no-audit', '--no-fund', join(dir, tarball)], app);

      const { code, expected } = readmeExample();
      writeFileSync(join(app, 'example.ts'), code);
      writeFileSync(join(app, 'example.mjs'), code);
      // The package's types resolve through its exports map, the way a user's compiler sees them.
      sh(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', 'example.ts'], app);
      const printed = sh('node', ['example.mjs'], app).trim().split('\n');
      expect(printed.length).toBeGreaterThan(0);
      expect(printed).toEqual(expected);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
