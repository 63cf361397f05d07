// The servers that tests, benchmarks and the gallery start run beside the playground
// (`npm start`) of the same checkout and beside another checkout's run: ports from an
// environment variable or free, and caches of their own (docs/PLAYGROUND.md, "Ports").
import { afterEach, describe, expect, it } from 'vitest';
import { spawn, type ChildProcess } from 'node:child_process';
import { join } from 'node:path';
import { freePort, portFrom } from '../scripts/port.js';
import { serve, type Served } from '../scripts/serve.js';

const root = join(__dirname, '..');
const started: ChildProcess[] = [];
const served: Served[] = [];

afterEach(async () => {
  // npm start is npm, a shell and Vite: the whole process group goes.
  for (const child of started.splice(0)) if (child.pid && child.exitCode === null) process.kill(-child.pid, 'SIGTERM');
  for (const s of served.splice(0)) await s.close();
});

function start(command: string, env: Record<string, string>): { child: ChildProcess; log: () => string } {
  let log = '';
  const child = spawn(command, { cwd: root, shell: true, detached: true, env: { ...process.env, ...env } });
  child.stdout!.on('data', (d) => (log += d));
  child.stderr!.on('data', (d) => (log += d));
  started.push(child);
  return { child, log: () => log };
}

async function answers(url: string, what: { child: ChildProcess; log: () => string }): Promise<string> {
  for (const t0 = Date.now(); Date.now() - t0 < 60_000; await new Promise((r) => setTimeout(r, 250))) {
    if (what.child.exitCode !== null) throw new Error(`exited with ${what.child.exitCode} before answering at ${url}:\n${what.log()}`);
    const page = await fetch(url).then((r) => (r.ok ? r.text() : ''), () => '');
    if (page) return page;
  }
  throw new Error(`no answer at ${url} within 60 s:\n${what.log()}`);
}

describe('ports', () => {
  it('come from their variable, or are free; a bad value names the variable and the range', () => {
    expect(portFrom('WALL_TEST_PORT', {})).toBe(0);
    expect(portFrom('WALL_TEST_PORT', { WALL_TEST_PORT: '' })).toBe(0);
    expect(portFrom('WALL_TEST_PORT', { WALL_TEST_PORT: '4174' })).toBe(4174);
    for (const bad of ['0', '65536', '41.5', 'abc', '-1']) {
      expect(() => portFrom('WALL_BENCH_PORT', { WALL_BENCH_PORT: bad })).toThrow(new RangeError(`WALL_BENCH_PORT must be a port number in [1, 65535], got ${JSON.stringify(bad)}`));
    }
    const a = freePort();
    expect(a).toBeGreaterThan(0);
    expect(a).toBeLessThan(65536);
  });

  it("the browser tests' server, the bench's and the gallery's start while npm start runs", async () => {
    // The playground as a user starts it, on Vite's own cache. Where one of this checkout
    // already runs (npm test beside npm start), Vite's lock refuses a second on that cache:
    // the one running is the playground the other servers must start beside.
    const port = freePort();
    const playground = start(`npm start -- --port ${port} --strictPort --host 127.0.0.1`, {});
    const page = await answers(`http://127.0.0.1:${port}/`, playground).catch((e: Error) => {
      if (/Found another Vite dev process/.test(playground.log())) return 'stochastic-wall playground (already running)';
      throw e;
    });
    expect(page).toContain('stochastic-wall playground');

    const { default: config } = await import('../playwright.config.js');
    const web = config.webServer as { command: string; env: Record<string, string>; url: string };
    expect(web.url).not.toBe(`http://127.0.0.1:${port}`);
    // Its own cache: never npm start's (vite.config.ts's default).
    expect(web.env.WALL_VITE_CACHE).toBeTruthy();
    expect(web.env.WALL_VITE_CACHE).not.toBe('node_modules/.vite');
    const tests = start(web.command, web.env);
    expect(await answers(web.url, tests)).toContain('stochastic-wall playground');

    for (const variable of ['WALL_BENCH_PORT', 'WALL_GALLERY_PORT']) {
      const s = await serve(variable);
      served.push(s);
      expect(await fetch(s.origin).then((r) => r.text())).toContain('stochastic-wall playground');
    }
  }, 120_000);
});
