// npm run picture:openings: docs/openings.svg and docs/openings.png (or in OPENINGS_OUT), the core's pieces of
// a wall laid around a door with quoins, two windows with sills and lintels, and a set
// plaque (docs/OPENINGS.md): each stone in a colour of its value, cut pieces outlined,
// fills as mortar, the openings' stones in sandstone, holes dark. Drawn from
// bricksIn, so it shows the core's answer, not a shader's.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { createWall, door, windowOpening, type Brick } from '../src/index.js';
import { launchChromium } from './browser.js';

const openings = [
  ...door({ x: 7.2, y: 0, width: 2.1, height: 4.2, jambs: true }),
  ...windowOpening({ x: 2, y: 2.1, width: 2.2, height: 2.3 }),
  ...windowOpening({ x: 12.6, y: 2.1, width: 2.2, height: 2.3, jambs: { course: 0.575 } }),
  { x0: 7.1, y0: 6.4, x1: 9.4, y1: 7.3, kind: 'stone' as const },
];
const wall = createWall({ seed: 11, colors: 5, maxLine: 2, openings });
const [W, H, S] = [17, 9, 56];
const bricks = wall.bricksIn(0, 0, W, H);

/** A stone's colour from its value: warm greys, as a rubble wall. */
function colour(b: Brick): string {
  if (b.kind === 'fill') return '#8a8378';
  if (b.opening >= 0) return `hsl(38, 45%, ${62 + 14 * b.random}%)`;
  return `hsl(${20 + 25 * b.random}, ${12 + 14 * b.random}%, ${38 + 26 * ((b.random * 7.31) % 1)}%)`;
}

const out = process.env.OPENINGS_OUT ?? 'docs';
const y = (v: number) => (H - v) * S;
const rects = bricks
  .map((b) => {
    if (b.kind === 'hole') return `<rect x="${(b.x0 * S).toFixed(1)}" y="${y(b.y1).toFixed(1)}" width="${((b.x1 - b.x0) * S).toFixed(1)}" height="${((b.y1 - b.y0) * S).toFixed(1)}" fill="#1d2226"/>`;
    const inset = b.kind === 'fill' ? 0 : 0.035 * S;
    const x0 = Math.max(b.x0, 0) * S + inset, x1 = Math.min(b.x1, W) * S - inset, y0 = y(Math.min(b.y1, H)) + inset, y1 = y(Math.max(b.y0, 0)) - inset;
    const cut = b.opening < 0 && (b.piece > 0 || wall.bricksIn(b.x0, b.y0, b.x1, b.y1).some((o) => o.i === b.i && o.j === b.j && o.piece > 0));
    return `<rect x="${x0.toFixed(1)}" y="${y0.toFixed(1)}" width="${Math.max(0, x1 - x0).toFixed(1)}" height="${Math.max(0, y1 - y0).toFixed(1)}" fill="${colour(b)}"${cut ? ' stroke="#e8c547" stroke-width="2"' : ''}/>`;
  });
const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${W * S}" height="${H * S}" viewBox="0 0 ${W * S} ${H * S}">
<rect width="100%" height="100%" fill="#6f685e"/>
${rects.join('\n')}
</svg>
`;
writeFileSync(join(out, 'openings.svg'), svg);
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: W * S, height: H * S } });
  await page.setContent(`<body style="margin:0;background:#dfe6ea">${svg}</body>`);
  await page.screenshot({ path: join(out, 'openings.png') });
} finally {
  await browser.close();
}
const fills = bricks.filter((b) => b.kind === 'fill').length, cut = bricks.filter((b) => b.opening < 0 && b.piece > 0).length;
console.log(`wrote ${join(out, 'openings.svg')} and openings.png: ${bricks.length} bricks in ${W} x ${H} cells, ${openings.length} openings, ${cut} pieces cut after a first, ${fills} fills`);
