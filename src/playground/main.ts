// The playground (docs/PLAYGROUND.md): an unbounded wall to explore, tune, check and
// export. The WebGL2 renderer draws it; where WebGL2 is missing, the core draws the
// bricks and orientation views on a 2D canvas. Every parameter lives in the URL. This
// file wires the parts: the state (state.ts), the frames (frames.ts), the workers
// (workers.ts), the inspector, the input, and the panel (controls.ts, panel.ts).
import { presets, type PresetName } from '../core/shading.js';
import { createWallRenderer, programKeyOf, type WallRenderer } from '../render/renderer.js';
import { buildControls } from './controls.js';
import { presetWords } from './words.js';
import { $, say, showNotices } from './dom.js';
import { cameraOf, createFrames } from './frames.js';
import { createInspector } from './inspector.js';
import { listen } from './input.js';
import { createEditor } from './editor.js';
import { exportPanel, snippetPanel } from './panel.js';
import { DEFAULTS, readQuery } from './params.js';
import { createStore, rendererOptions, type Store } from './state.js';
import { clampCentre, THUMB_HEIGHT, THUMB_WIDTH } from './view.js';
import { createLineCounter, createPeriodBuilder, createShaderWarmer, drawThumbs } from './workers.js';

const canvas = $<HTMLCanvasElement>('wall');
const statusBox = $<HTMLParagraphElement>('status');
const loaded = readQuery(location.search);
showNotices($('notices'), loaded.notices);

// The first program is compiled in a worker before the page compiles it (workers.ts): on
// SwiftShader the page's own link would hold its thread for hundreds of milliseconds.
const warm = createShaderWarmer();
const first = rendererOptions({ ...loaded.state, tileable: null }, null);
try {
  await warm(programKeyOf(first));
} catch {
  // Bad options: the renderer below says why.
}
let gpu: WallRenderer | null = null;
let ctx: CanvasRenderingContext2D | null = null;
try {
  // The page starts on the unbounded wall: a period asked for comes into force once built.
  gpu = createWallRenderer(canvas, first);
  $('backend').textContent = 'WebGL2 shader';
} catch (e) {
  ctx = canvas.getContext('2d');
  $('backend').textContent = `canvas 2D: ${(e as Error).message}; the core draws the bricks and orientation views only`;
}

// The parts read the state in force through the store, made once they all exist.
let store: Store;
const frames = createFrames({ canvas, gpu, ctx, frameBox: $('frame'), now: () => store, drawn: () => (inspector.place(), editor.place()) });
const view = () => ({ state: store.state, wall: store.wall, camera: cameraOf(store.state), frame: frames.frame() });
const inspector = createInspector($('inspector'), $('outline'), $<HTMLInputElement>('inspector-ids'), view);
const countLines = createLineCounter($('lines'), view);
const periods = createPeriodBuilder($('period-progress'), () => controls.show(store.state));
store = createStore(loaded.state, {
  gpu,
  canvas,
  clamp: (s) => clampCentre(s, frames.frame()),
  periods,
  errorBox: $('error'),
  compilingBox: $('compiling'),
  warm,
  undoButton: $<HTMLButtonElement>('undo'),
  redoButton: $<HTMLButtonElement>('redo'),
});

canvas.addEventListener('webglcontextlost', () => say(statusBox, 'The WebGL context was lost (the GPU was reset or reclaimed): the wall is drawn again as soon as the browser restores it.'));
canvas.addEventListener('webglcontextrestored', () => {
  say(statusBox, null);
  frames.redraw();
});

// A change made while a compile waits builds on the state waiting, not on the one shown.
const controls = buildControls($('controls'), { change: (next) => store.update(next(store.pending)) });

// The styles, each a thumbnail drawn by the renderer in a worker once the page's own
// first frame is up; a click picks the preset, as the list does.
const thumbs = $<HTMLDivElement>('thumbs');
for (const name of Object.keys(presets) as PresetName[]) {
  const b = Object.assign(document.createElement('button'), { type: 'button', title: `the ${presetWords(name)} style (in the URL and the code: ${name})` });
  b.dataset.preset = name;
  b.setAttribute('aria-label', `style ${presetWords(name)}`);
  b.append(Object.assign(document.createElement('img'), { alt: '', width: THUMB_WIDTH, height: THUMB_HEIGHT }), presetWords(name));
  b.addEventListener('click', () => store.update({ ...store.pending, preset: name, shading: presets[name] }));
  thumbs.append(b);
}

$('undo').addEventListener('click', () => store.undo());
$('redo').addEventListener('click', () => store.redo());
$('reset-all').addEventListener('click', () => store.update({ ...DEFAULTS }));
$('copy-link').addEventListener('click', () => {
  store.writeUrl();
  const said = (m: string) => ($('link-status').textContent = m);
  navigator.clipboard.writeText(location.href).then(() => said('link copied'), (e: Error) => said(`copy this link by hand: ${location.href} (${e.message})`));
});
const shortcuts = $<HTMLDialogElement>('shortcuts');
$('help').addEventListener('click', () => shortcuts.showModal());

const editor = createEditor(canvas, store, frames, { draft: $('draft'), select: $<HTMLSelectElement>('opening-tool'), status: $('opening-status'), remove: $<HTMLButtonElement>('opening-remove'), clear: $<HTMLButtonElement>('openings-clear') });
listen(canvas, store, frames, inspector, shortcuts, editor);

// The panel folds away (phones).
const toggle = $<HTMLButtonElement>('toggle');
toggle.addEventListener('click', () => {
  const open = toggle.getAttribute('aria-expanded') !== 'true';
  toggle.setAttribute('aria-expanded', String(open));
  $('panel').hidden = !open;
});
if (matchMedia('(max-width: 560px)').matches) toggle.click();

// Jumps past the controls (over 50 tab stops) to the export and the code.
for (const b of Array.from(document.querySelectorAll<HTMLButtonElement>('#jump button'))) {
  b.addEventListener('click', () => {
    const to = $(b.dataset.to!);
    to.scrollIntoView({ block: 'center' });
    to.focus();
  });
}

exportPanel(store, frames, gpu !== null, warm);

// The 3D preview (preview.ts), three.js loaded when it is first shown.
const previewButton = $<HTMLButtonElement>('preview-toggle'), previewCanvas = $<HTMLCanvasElement>('preview-canvas');
let preview: import('./preview.js').Preview | null = null;
previewButton.addEventListener('click', async () => {
  const open = previewCanvas.hidden;
  previewCanvas.hidden = !open;
  previewButton.setAttribute('aria-expanded', String(open));
  previewButton.textContent = open ? 'hide the 3D view' : 'show in 3D';
  if (open && !preview) {
    say($('preview-status'), 'loading three.js…');
    preview = (await import('./preview.js')).createPreview(previewCanvas, $('preview-status'));
    Object.assign(window, { playgroundPreview: preview });
  }
  if (open) preview!.show(store.state);
});
const refreshSnippet = snippetPanel(store);

// What shows the state, told of each one that comes into force.
store.onChange((s) => {
  for (const b of Array.from(thumbs.children)) b.setAttribute('aria-pressed', String((b as HTMLElement).dataset.preset === s.preset));
  // The period in force, for the tests (a period asked for is built first).
  canvas.dataset.tileable = s.tileable ? `${s.tileable.width}x${s.tileable.height}` : '';
  controls.show(s);
  frames.redraw();
  countLines();
  refreshSnippet();
  inspector.refresh();
  editor.show();
  if (preview && !previewCanvas.hidden) preview.show(s);
});

// The state of the URL is where the page starts, not a change to undo.
store.travel(loaded.state);
// The thumbnails once the first frame has been drawn (its program compiled first).
requestAnimationFrame(() => setTimeout(() => drawThumbs(thumbs, gpu !== null), 0));
