// Ports of the servers that tests, benchmarks and the gallery start: the one an environment
// variable names, else a free one, so that they run beside npm start and beside another
// checkout's run (docs/PLAYGROUND.md, "Ports").
import { execFileSync } from 'node:child_process';

/** The port `env[variable]` names, in [1, 65535]; unset or empty gives 0 (a free port); anything else is a RangeError. */
export function portFrom(variable: string, env: NodeJS.ProcessEnv): number {
  const text = env[variable];
  if (text === undefined || text === '') return 0;
  const port = Number(text);
  if (!Number.isInteger(port) || port < 1 || port > 65535) throw new RangeError(`${variable} must be a port number in [1, 65535], got ${JSON.stringify(text)}`);
  return port;
}

/** A port free now on 127.0.0.1, found synchronously (for a config file that cannot await). */
export function freePort(): number {
  const script = "const s = require('node:net').createServer().listen(0, '127.0.0.1', () => { console.log(s.address().port); s.close(); });";
  return Number(execFileSync(process.execPath, ['-e', script], { encoding: 'utf8' }));
}
