// Pan and zoom: a pointer drags, two pinch; the wheel and the keys zoom about a point;
// Ctrl+Z and Ctrl+Shift+Z undo and redo; `?` shows the shortcuts.
import { DEFAULTS, SCALE_HI, SCALE_LO } from './params.js';
import { toWall } from './view.js';
import { cameraOf, type Frames } from './frames.js';
import type { Inspector } from './inspector.js';
import type { Store } from './state.js';
import type { OpeningEditor } from './editor.js';

/** Listens to the canvas and the keyboard, changing `store`'s state; `editor` takes a drag when a tool draws openings. */
export function listen(canvas: HTMLCanvasElement, store: Store, frames: Frames, inspector: Inspector, shortcuts: HTMLDialogElement, editor: OpeningEditor): void {
  // The camera moves build on the state waiting for its shader (store.pending), as the
  // controls do: a pan made meanwhile must not drop the change that waits.
  function pan(dx: number, dy: number): void {
    const s = store.pending;
    store.update({ ...s, x: s.x - dx / (s.scale * s.shading.aspect), y: s.y + dy / s.scale });
  }
  function zoomAt(factor: number, cx: number, cy: number): void {
    const s = store.pending;
    const scale = Math.max(SCALE_LO, Math.min(SCALE_HI, s.scale * factor));
    const f = frames.frame();
    const [x0, y0] = toWall(cameraOf(s), f, cx, cy);
    const [x1, y1] = toWall({ ...cameraOf(s), scale }, f, cx, cy);
    store.update({ ...s, scale, x: s.x + x0 - x1, y: s.y + y0 - y1 });
  }
  const pointers = new Map<number, { x: number; y: number }>();
  let moved = 0;
  /** The pointer the editor took (a drag that draws or edits an opening), or null. */
  let editing: number | null = null;
  const local = (e: PointerEvent | WheelEvent): [number, number] => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    if (editing !== null) return;
    if (pointers.size === 0 && editor.down(...local(e))) return void (editing = e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    moved = 0;
  });
  canvas.addEventListener('pointermove', (e) => {
    if (editing === e.pointerId) return editor.move(...local(e));
    const last = pointers.get(e.pointerId);
    // A mouse is followed as it moves, dragging or not (a drag moves the wall with it).
    if (e.pointerType === 'mouse') queueMicrotask(() => inspector.at(...local(e)));
    if (!last) return;
    const now = { x: e.clientX, y: e.clientY };
    moved += Math.hypot(now.x - last.x, now.y - last.y);
    if (pointers.size === 1) pan(now.x - last.x, now.y - last.y);
    else if (pointers.size === 2) {
      const other = [...pointers.entries()].find(([id]) => id !== e.pointerId)![1];
      const r = canvas.getBoundingClientRect();
      const before = Math.hypot(last.x - other.x, last.y - other.y), after = Math.hypot(now.x - other.x, now.y - other.y);
      // The midpoint follows the fingers, and the distance between them scales the wall.
      pan((now.x - last.x) / 2, (now.y - last.y) / 2);
      if (before > 0) zoomAt(after / before, (now.x + other.x) / 2 - r.left, (now.y + other.y) / 2 - r.top);
    }
    pointers.set(e.pointerId, now);
  });
  canvas.addEventListener('pointerup', (e) => {
    if (editing === e.pointerId) {
      editing = null;
      return editor.up(...local(e));
    }
    if (pointers.delete(e.pointerId) && pointers.size === 0 && moved < 4) inspector.at(...local(e));
  });
  // A mouse off the wall (onto the panel, out of the page) leaves nothing inspected; a
  // finger's tap stays inspected until the next.
  canvas.addEventListener('pointerleave', (e) => {
    if (e.pointerType === 'mouse' && !pointers.has(e.pointerId)) inspector.leave();
  });
  canvas.addEventListener('pointercancel', (e) => {
    if (editing === e.pointerId) (editing = null), editor.up(...local(e));
    pointers.delete(e.pointerId);
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    zoomAt(Math.exp(-e.deltaY * 0.002), ...local(e));
  }, { passive: false });
  addEventListener('keydown', (e) => {
    const t = e.target as HTMLElement;
    // Ctrl+Z and Ctrl+Shift+Z (or Ctrl+Y) anywhere but in a text field, which undoes its own typing.
    const typing = t.closest('input[type=text], textarea') !== null;
    if ((e.ctrlKey || e.metaKey) && !e.altKey && !typing && /^[zy]$/i.test(e.key)) {
      e.preventDefault();
      return e.key.toLowerCase() === 'y' || e.shiftKey ? store.redo() : store.undo();
    }
    if (t.closest('input, select, textarea') || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'Delete' || e.key === 'Backspace') return editor.remove();
    if (e.key === 'Escape' && editor.tool !== 'pan') return editor.use('pan');
    if (e.key === '?') {
      e.preventDefault();
      return shortcuts.open ? shortcuts.close() : shortcuts.showModal();
    }
    const w = canvas.clientWidth, h = canvas.clientHeight, step = Math.min(w, h) / 8;
    const keys: Record<string, () => void> = {
      ArrowLeft: () => pan(step, 0),
      ArrowRight: () => pan(-step, 0),
      ArrowUp: () => pan(0, step),
      ArrowDown: () => pan(0, -step),
      '+': () => zoomAt(1.25, w / 2, h / 2),
      '=': () => zoomAt(1.25, w / 2, h / 2),
      '-': () => zoomAt(1 / 1.25, w / 2, h / 2),
      '0': () => store.update({ ...store.pending, x: DEFAULTS.x, y: DEFAULTS.y, scale: DEFAULTS.scale }),
    };
    const act = keys[e.key];
    if (act) {
      e.preventDefault();
      act();
    }
  });
  addEventListener('resize', () => store.update(store.pending));
}
