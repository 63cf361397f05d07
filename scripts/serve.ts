// The Vite server of a script that drives Chromium (npm run bench, npm run gallery), on the
// port an environment variable names or a free one (docs/PLAYGROUND.md, "Ports").
import { createServer } from 'vite';
import { join } from 'node:path';
import { portFrom } from './port.js';

/** A dev server for the repository root: its origin and how to close it. */
export interface Served {
  origin: string;
  close(): Promise<void>;
}

/** Starts a Vite server on the port in `process.env[portVariable]` (1-65535), else on a free port. */
export async function serve(portVariable: string): Promise<Served> {
  const port = portFrom(portVariable, process.env);
  const root = join(import.meta.dirname, '..');
  // Its own cache folder: Vite keeps one dev process per cache folder (its command lock) and
  // rewrites the pre-bundled dependencies there, so sharing npm start's would fail or race.
  const server = await createServer({ root, cacheDir: join(root, 'node_modules', `.vite-${portVariable.replace(/^WALL_|_PORT$/g, '').toLowerCase()}`), server: { port, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
  await server.listen();
  const address = server.httpServer?.address();
  if (!address || typeof address === 'string') throw new Error(`the Vite server for ${portVariable} has no TCP address`);
  return { origin: `http://127.0.0.1:${address.port}`, close: () => server.close() };
}
