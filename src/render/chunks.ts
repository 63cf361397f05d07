/** The GLSL chunks of shaders/, imported as text by Vite (three.js style), and the generated ones. */
import { withGenerated } from './constants.js';

const files = import.meta.glob('../../shaders/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

/** Every chunk of shaders/, by name (file name without .glsl). */
export const CHUNKS: Readonly<Record<string, string>> = withGenerated(Object.fromEntries(
  Object.entries(files).map(([path, text]) => [path.replace(/^.*\/(.*)\.glsl$/, '$1'), text]),
));

