// Drawing openings on the wall (docs/PLAYGROUND.md, "Openings"): with a tool picked, a
// drag draws a door, a window, a set stone or a hole (a click places one of a usual
// size); the edit tool moves the opening under the pointer, or resizes it from the corner
// grabbed. Every change goes through the store, so it is in the URL and in undo (a drag's
// burst of changes is one step).
import type { Store } from './state.js';
import { cameraOf, type Frames } from './frames.js';
import { toScreen, toWall } from './view.js';
import { dragged, openingAt, snap, type OpeningKind, type PlaygroundOpening } from './openings.js';

/** What a drag on the wall does: pan, draw an opening of a kind, or edit the openings. */
export type OpeningTool = 'pan' | OpeningKind | 'edit';

/** A click's opening, of a usual size (cells), centred on the point: a door a person walks through, a window, a plaque, a small hole. */
const USUAL: Record<OpeningKind, [number, number]> = { door: [1.2, 2.4], window: [1, 1.3], stone: [1.6, 0.5], hole: [0.6, 0.6] };
/** CSS pixels from a corner within which the edit tool resizes rather than moves. */
const GRAB = 10;
/** CSS pixels a pointer must travel for a drag to draw rather than click. */
const CLICK = 4;

/** The drawing of openings: the tool, the selection, and the canvas's pointer while it draws or edits. */
export interface OpeningEditor {
  readonly tool: OpeningTool;
  /** Takes the pointer pressed at CSS pixel (cx, cy) when the tool draws or edits there; false: the view pans as usual. */
  down(cx: number, cy: number): boolean;
  move(cx: number, cy: number): void;
  up(cx: number, cy: number): void;
  /** Removes the opening selected, if any. */
  remove(): void;
  /** Picks the tool (Escape: pan). */
  use(tool: OpeningTool): void;
  /** Shows the state in force: the selection kept where it still exists, the outline placed. */
  show(): void;
  /** Puts the outline where the opening is drawn now (after each frame). */
  place(): void;
}

/** The editor of `store`'s openings, drawing its outline in `draft`, reading its tool from `select`, saying the selection in `status`. */
export function createEditor(canvas: HTMLCanvasElement, store: Store, frames: Frames, parts: { draft: HTMLElement; select: HTMLSelectElement; status: HTMLElement; remove: HTMLButtonElement; clear: HTMLButtonElement }): OpeningEditor {
  const { draft, select, status } = parts;
  let tool: OpeningTool = 'pan';
  let selected = -1;
  /** The drag in progress: where it began (wall and CSS pixels), and for an edit the opening as it was and the corner held still. */
  let drag: { from: [number, number]; at: [number, number]; travelled: boolean; base: PlaygroundOpening | null; fixed: [number, number] | null; draft: PlaygroundOpening | null } | null = null;

  const point = (cx: number, cy: number) => toWall(cameraOf(store.state), frames.frame(), cx, cy);
  // Changes build on the state waiting for its compile, as the controls' do.
  const list = () => store.pending.openings;
  const replace = (k: number, o: PlaygroundOpening) => store.update({ ...store.pending, openings: Object.freeze(list().map((p, n) => (n === k ? Object.freeze(o) : p))) });

  /** The outline: the opening drawn so far, else the one selected. */
  function place(): void {
    const o = drag?.draft ?? list()[selected];
    draft.hidden = !o;
    if (!o) return;
    const c = cameraOf(store.state), f = frames.frame();
    const [left, top] = toScreen(c, f, o.x, o.y + o.height), [right, bottom] = toScreen(c, f, o.x + o.width, o.y);
    draft.classList.toggle('selected', !drag?.draft);
    Object.assign(draft.style, { left: `${left}px`, top: `${top}px`, width: `${right - left}px`, height: `${bottom - top}px` });
  }

  function show(): void {
    if (selected >= list().length) selected = -1;
    const o = list()[selected];
    const n = (v: number) => String(Number(v.toFixed(3)));
    status.textContent = o ? `${o.kind} ${selected + 1} of ${list().length}: ${n(o.width)} x ${n(o.height)} cells at (${n(o.x)}, ${n(o.y)})` : list().length ? `${list().length} opening${list().length > 1 ? 's' : ''}` : '';
    parts.remove.disabled = !o;
    parts.clear.disabled = list().length === 0;
    canvas.classList.toggle('drawing', tool !== 'pan');
    place();
  }

  function use(next: OpeningTool): void {
    tool = next;
    select.value = next;
    show();
  }
  select.addEventListener('change', () => use(select.value as OpeningTool));
  parts.remove.addEventListener('click', () => remove());
  parts.clear.addEventListener('click', () => {
    selected = -1;
    store.update({ ...store.pending, openings: Object.freeze([]) });
  });

  function remove(): void {
    if (selected < 0) return;
    const k = selected;
    selected = -1;
    store.update({ ...store.pending, openings: Object.freeze(list().filter((_, n) => n !== k)) });
  }

  return {
    get tool() {
      return tool;
    },
    down(cx, cy) {
      if (tool === 'pan') return false;
      const p = point(cx, cy);
      if (tool !== 'edit') {
        drag = { from: p, at: [cx, cy], travelled: false, base: null, fixed: null, draft: null };
        return true;
      }
      const c = cameraOf(store.state), f = frames.frame();
      const corners = (o: PlaygroundOpening): [number, number][] => [[o.x, o.y], [o.x + o.width, o.y], [o.x, o.y + o.height], [o.x + o.width, o.y + o.height]];
      // The corner within GRAB pixels of the pointer (the selected opening's first, then the last drawn's), if any.
      const cornerNear = (o: PlaygroundOpening) => corners(o).findIndex(([x, y]) => {
        const [sx, sy] = toScreen(c, f, x, y);
        return Math.hypot(sx - cx, sy - cy) <= GRAB;
      });
      const order = [selected, ...list().map((_, n) => list().length - 1 - n)].filter((n) => n >= 0 && n < list().length);
      const grabbed = order.find((n) => cornerNear(list()[n]!) >= 0);
      const k = grabbed ?? openingAt(list(), ...p);
      selected = k;
      show();
      if (k < 0) return false;
      const o = list()[k]!, near = cornerNear(o);
      // Resized from the corner grabbed (the opposite one stays), else moved.
      drag = { from: p, at: [cx, cy], travelled: false, base: o, fixed: near < 0 ? null : corners(o)[3 - near]!, draft: null };
      return true;
    },
    move(cx, cy) {
      if (!drag) return;
      drag.travelled ||= Math.hypot(cx - drag.at[0], cy - drag.at[1]) >= CLICK;
      if (!drag.travelled) return;
      const p = point(cx, cy);
      if (!drag.base) {
        drag.draft = dragged(tool as OpeningKind, ...drag.from, ...p);
        return place();
      }
      const b = drag.base;
      replace(selected, drag.fixed ? dragged(b.kind, ...drag.fixed, ...p) : { ...b, x: snap(b.x + p[0] - drag.from[0]), y: snap(b.y + p[1] - drag.from[1]) });
    },
    up(cx, cy) {
      if (!drag) return;
      const d = drag;
      drag = null;
      if (d.base || tool === 'edit' || tool === 'pan') return show();
      const kind = tool;
      const [w, h] = USUAL[kind];
      const p = point(cx, cy);
      const o = d.travelled ? dragged(kind, ...d.from, ...p) : dragged(kind, p[0] - w / 2, p[1] - h / 2, p[0] + w / 2, p[1] + h / 2);
      const before = list().length;
      store.update({ ...store.pending, openings: Object.freeze([...list(), Object.freeze(o)]) });
      // Selected when the store took it (it refuses what the wall cannot lay, and says why).
      if (list().length > before) selected = list().length - 1;
      show();
    },
    remove,
    use,
    show,
    place,
  };
}
