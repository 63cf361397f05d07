#!/usr/bin/env node
// Self set-up for the README commands: `--deps` installs npm dependencies when they are
// missing or stale; `--chromium` finds Chromium for the browser tests (CHROMIUM_PATH,
// then /usr/bin/chromium), installs Debian's package with apt when it is missing and
// that is possible, and otherwise stops with a message saying what to do.
import { existsSync, statSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = new Set(process.argv.slice(2));

function run(cmd) {
  console.log(`[setup] ${cmd}`);
  execSync(cmd, { cwd: root, stdio: 'inherit' });
}

if (args.has('--deps')) {
  const marker = join(root, 'node_modules', '.package-lock.json');
  const lock = join(root, 'package-lock.json');
  if (!existsSync(marker) || statSync(marker).mtimeMs < statSync(lock).mtimeMs) run('npm ci --no-audit --no-fund');
}

export function chromiumPath() {
  return process.env.CHROMIUM_PATH || '/usr/bin/chromium';
}

if (args.has('--chromium')) {
  let path = chromiumPath();
  if (!existsSync(path) && !process.env.CHROMIUM_PATH) {
    const root = typeof process.getuid === 'function' && process.getuid() === 0;
    const apt = existsSync('/usr/bin/apt-get');
    if (root && apt) {
      run('apt-get update -qq');
      run('DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium');
    } else {
      console.error(
        `[setup] Chromium not found at ${path}. The browser tests need it.\n` +
          `        Debian/Ubuntu: sudo apt-get install chromium   (gives /usr/bin/chromium)\n` +
          `        elsewhere: install Chromium or Chrome and set CHROMIUM_PATH=/path/to/it`,
      );
      process.exit(1);
    }
  }
  if (!existsSync(path)) {
    console.error(`[setup] Chromium not found at ${path} (CHROMIUM_PATH=${process.env.CHROMIUM_PATH ?? ''}). Set CHROMIUM_PATH to a Chromium binary.`);
    process.exit(1);
  }
}
