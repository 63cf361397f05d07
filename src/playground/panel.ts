// The panel's export section (a PNG in tiles, a material set, an SVG of the bricks, with
// progress and cancel) and its code to copy, both with the state in force.
import { parseField } from '../core/parse.js';
import { $ } from './dom.js';
import { exportMaterialSet, exportPng, exportSvg, RGB8, type Warm } from './export.js';
import { cameraOf, type Frames } from './frames.js';
import { writeQuery } from './params.js';
import { snippet, type SnippetKind } from './snippets.js';
import type { Store } from './state.js';
import { visibleRect } from './view.js';
import { zip } from './zip.js';

/** Wires the export section to `store`; `drawn`: the renderer is there to draw the PNGs, their programs compiled by `warm` first. */
export function exportPanel(store: Store, frames: Frames, drawn: boolean, warm: Warm): void {
  const progressRow = $<HTMLDivElement>('export-progress');
  const progress = progressRow.querySelector('progress')!;
  const exportStatus = $<HTMLParagraphElement>('export-status');
  const exportLink = $<HTMLAnchorElement>('export-link');
  /** The links a material set's separate files download from. */
  const setLinks = Array.from({ length: 4 }, () => document.createElement('a'));
  let cancel: AbortController | null = null;
  /**
   * The picture's size and scale from the export fields. Same pixels per cell: the view,
   * grown or cut about its centre; same area: the view's cells fill the picture's width;
   * one period: the picture is exactly one period of the tileable wall, so that it tiles
   * with no seam (its height follows from its width).
   */
  function pictureSize(): { width: number; height: number; scale: number } {
    const state = store.state;
    // Read as the other fields are; exportPng checks the range.
    const read = (side: 'width' | 'height') => parseField(`export ${side}`, ($(`export-${side}`) as HTMLInputElement).value);
    const width = read('width');
    let height = read('height');
    const f = frames.frame();
    const fit = ($('export-fit') as HTMLSelectElement).value;
    let scale = state.scale * f.ratio * (fit === 'area' ? width / f.width : 1);
    if (fit === 'period') {
      const p = state.tileable;
      if (!p) throw new RangeError('a seamless export needs a tileable wall: set tileable to a period, e.g. 16x16');
      scale = width / (p.width * state.shading.aspect);
      const exact = p.height * scale;
      if (!Number.isInteger(exact)) throw new RangeError(`one period of ${p.width} x ${p.height} cells (aspect ${state.shading.aspect}) ${width} pixels wide is ${exact} pixels high: pick a width that makes it a whole number`);
      if (exact !== height) ($('export-height') as HTMLInputElement).value = String(exact);
      height = exact;
    }
    return { width, height, scale };
  }
  /** Hands `blob` to the browser as a download named `name`. */
  function download(blob: Blob, name: string, link: HTMLAnchorElement): void {
    if (link.href) URL.revokeObjectURL(link.href);
    Object.assign(link, { href: URL.createObjectURL(blob), download: name });
    link.click();
  }
  async function run(kind: 'png' | 'svg' | 'set'): Promise<void> {
    if (cancel) return;
    const state = store.state;
    const what = ($('export-picture') as HTMLSelectElement).value as 'view' | 'albedo' | 'normal' | 'roughness' | 'height';
    const job = (cancel = new AbortController());
    progressRow.hidden = false;
    progress.value = 0;
    exportStatus.textContent = '';
    const started = performance.now();
    const text = `stochastic-wall playground ?${writeQuery(state)}`;
    const onProgress = (d: number) => (progress.value = d);
    try {
      let blob: Blob, name: string;
      if (kind === 'svg') {
        exportStatus.textContent = 'exporting SVG…';
        const cellMm = parseField('cell size', ($('export-cell-mm') as HTMLInputElement).value);
        blob = await exportSvg(store.wall, state.shading, visibleRect(cameraOf(state), frames.frame()), text, cellMm, onProgress, job.signal);
        name = `stochastic-wall-${state.seed}-bricks.svg`;
      } else {
        const { width, height, scale } = pictureSize();
        const view = { x: state.x, y: state.y, scale };
        if (kind === 'png') {
          const shown = what === 'view' ? state.view : what;
          exportStatus.textContent = `exporting ${width} x ${height} PNG…`;
          blob = await exportPng({ ...store.options(state), view: shown }, view, width, height, text, onProgress, job.signal, RGB8, warm);
          name = `stochastic-wall-${state.seed}-${shown}-${width}x${height}.png`;
        } else {
          exportStatus.textContent = `exporting the ${width} x ${height} material set…`;
          const normal = ($('export-normal') as HTMLSelectElement).value as 'opengl' | 'directx';
          const files = await exportMaterialSet(store.options(state), view, width, height, `stochastic-wall-${state.seed}`, text, normal, onProgress, job.signal, warm);
          if (($('export-pack') as HTMLSelectElement).value === 'files') {
            // One download per map, each from a link of its own (a link's URL lives until it is reused).
            files.forEach((f, k) => download(f.blob, f.name, setLinks[k]!));
            const mb = files.reduce((n, f) => n + f.blob.size, 0) / 1e6;
            exportStatus.textContent = `${files.map((f) => f.name).join(', ')}: ${mb.toFixed(2)} MB in ${((performance.now() - started) / 1000).toFixed(1)} s`;
            return;
          }
          const entries = await Promise.all(files.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.blob.arrayBuffer()) })));
          blob = zip(entries, new Date());
          name = `stochastic-wall-${state.seed}-material-${normal}-${width}x${height}.zip`;
        }
      }
      download(blob, name, exportLink);
      Object.assign(exportLink, { textContent: `download ${name} again`, hidden: false });
      exportStatus.textContent = `${name}: ${(blob.size / 1e6).toFixed(2)} MB in ${((performance.now() - started) / 1000).toFixed(1)} s`;
    } catch (e) {
      exportStatus.textContent = (e as Error).name === 'AbortError' ? 'export cancelled' : `export failed: ${(e as Error).message}`;
    } finally {
      cancel = null;
      progressRow.hidden = true;
    }
  }
  $('export-png').addEventListener('click', () => void run('png'));
  $('export-svg').addEventListener('click', () => void run('svg'));
  $('export-set').addEventListener('click', () => void run('set'));
  $('export-cancel').addEventListener('click', () => cancel?.abort());
  if (!drawn) for (const id of ['export-png', 'export-set']) ($(id) as HTMLButtonElement).disabled = true;
}

/** Wires the code to copy to `store`; returns what refreshes it with the state in force. */
export function snippetPanel(store: Store): () => void {
  const kind = $<HTMLSelectElement>('snippet-kind');
  const code = $<HTMLTextAreaElement>('snippet-code');
  const refresh = () => void (code.value = snippet(kind.value as SnippetKind, store.state));
  kind.addEventListener('input', refresh);
  $('snippet-copy').addEventListener('click', () => {
    const done = (m: string) => ($('snippet-status').textContent = m);
    navigator.clipboard.writeText(code.value).then(() => done('copied'), (e: Error) => {
      code.select();
      done(`select and copy by hand (${e.message})`);
    });
  });
  return refresh;
}
