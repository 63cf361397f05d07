/**
 * The line-length histogram in the style of the paper's Fig. 22: bars of vertical and
 * horizontal lines by length, the limit n marked, and the same numbers as a table.
 * Built with DOM calls only (no markup strings).
 */
import { MARGIN, type LineCounts } from './lines.js';

const SVG = 'http://www.w3.org/2000/svg';

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number>, text?: string): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Draws `c` (maxLine: the limit, Infinity for none) into `figure`: an SVG chart, a summary and a table. */
export function showLines(figure: HTMLElement, c: LineCounts, maxLine: number): void {
  const longest = c.longest;
  const n = maxLine === Infinity ? 0 : maxLine;
  const lengths = Math.max(longest, n, 4);
  const top = Math.max(1, ...c.vertical, ...c.horizontal);
  const W = 260, H = 96, left = 28, bottom = 16, bw = (W - left - 4) / lengths;
  const svg = el('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': 'line lengths histogram' });
  svg.append(el('text', { x: 2, y: 10, class: 'axis' }, String(top)), el('text', { x: 2, y: H - bottom, class: 'axis' }, '0'));
  svg.append(el('rect', { x: W - 92, y: 3, width: 6, height: 6, class: 'vertical' }), el('text', { x: W - 84, y: 9, class: 'axis' }, 'vertical'));
  svg.append(el('rect', { x: W - 48, y: 3, width: 6, height: 6, class: 'horizontal' }), el('text', { x: W - 40, y: 9, class: 'axis' }, 'horizontal'));
  for (let k = 1; k <= lengths; k++) {
    const x = left + (k - 1) * bw;
    for (const [series, counts, dx] of [['vertical', c.vertical, 0], ['horizontal', c.horizontal, bw / 2]] as const) {
      const v = counts[k] ?? 0;
      const h = ((H - bottom - 12) * v) / top;
      const bar = el('rect', { x: x + dx + 0.5, y: H - bottom - h, width: Math.max(0.5, bw / 2 - 1), height: h, class: series });
      bar.append(el('title', {}, `${v} ${series} lines of ${k}`));
      svg.append(bar);
    }
    if (lengths <= 24 || k % 5 === 0 || k === 1) svg.append(el('text', { x: x + bw / 2, y: H - 4, class: 'axis', 'text-anchor': 'middle' }, String(k)));
  }
  if (n) {
    const x = left + n * bw;
    svg.append(el('line', { x1: x, x2: x, y1: 4, y2: H - bottom, class: 'limit' }), el('text', { x: x + 2, y: 22, class: 'limit-label' }, `limit ${n}`));
  }
  const summary = document.createElement('p');
  summary.className = 'summary';
  summary.textContent = `longest straight joint: ${longest} cells${n ? (longest <= n ? `, within the limit of ${n}` : `, over the limit of ${n}!`) : ' (no limit)'} · ${c.region.width} x ${c.region.height} cells in view${c.cut ? ` · ${c.cut} ran past the ${MARGIN}-cell margin (counted as seen)` : ''}`;
  const table = document.createElement('table');
  const head = table.createTHead().insertRow();
  for (const t of ['length', 'vertical', 'horizontal']) head.append(Object.assign(document.createElement('th'), { textContent: t, scope: 'col' }));
  const body = table.createTBody();
  for (let k = 1; k <= longest; k++) {
    const row = body.insertRow();
    if (n && k > n) row.className = 'over';
    for (const v of [k, c.vertical[k] ?? 0, c.horizontal[k] ?? 0]) row.insertCell().textContent = String(v);
  }
  figure.dataset.longest = String(longest);
  figure.dataset.limit = n ? String(n) : 'off';
  figure.replaceChildren(svg, summary, table);
}
