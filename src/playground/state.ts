// The playground's state and the one way to change it (docs/PLAYGROUND.md). A change is
// checked by the renderer first, so that a bad one changes nothing and says why; one
// that needs a program compiled waits a frame, the page saying so; one that needs a
// tileable period waits for the period's worker. Once in force it is recorded for undo
// and redo, written to the URL, and every part of the page that shows it is told.
import { createWall, type Wall } from '../core/wall.js';
import { laidWallOfPeriod, wallOfPeriod } from '../tileable/wall.js';
import { periodIs, type Period } from '../tileable/period.js';
import { programKeyOf, type WallRenderer, type WallRendererOptions } from '../render/renderer.js';
import type { ProgramKey } from '../render/programs.js';
import { say } from './dom.js';
import { writeQuery, type PlaygroundState } from './params.js';
import { createUndo } from './undo.js';
import { laidOpenings, laidWall } from './openings.js';
import type { PeriodBuilder } from './workers.js';

/** The state in force, the wall it draws, and the way to change them. */
export interface Store {
  /** The state in force. */
  readonly state: PlaygroundState;
  /** What a change builds on: the state waiting for its compile, else the one in force. */
  readonly pending: PlaygroundState;
  /** The core's wall of the state in force (the tileable one while its period is built). */
  readonly wall: Wall;
  /** The renderer's options of `s`, with the period built (so that it is not built again). */
  options(s: PlaygroundState): WallRendererOptions;
  /** Makes `next` the state: the one way to change it. */
  update(next: PlaygroundState): void;
  /** Brings back a state (undo, redo, the page's load): not a step of its own; null does nothing. */
  travel(to: PlaygroundState | null): void;
  undo(): void;
  redo(): void;
  /** Writes the URL now (it otherwise follows the state a moment after each change). */
  writeUrl(): void;
  /** Calls `show` with the state each time one comes into force. */
  onChange(show: (s: PlaygroundState) => void): void;
}

/** What the store needs of the page. */
export interface StoreParts {
  gpu: WallRenderer | null;
  /** The canvas, whose data attributes tell the tests what is owed and drawn. */
  canvas: HTMLCanvasElement;
  /** `s` with its centre kept inside the domain for the canvas as it is. */
  clamp(s: PlaygroundState): PlaygroundState;
  /** Builds tileable periods off the page's thread. */
  periods: PeriodBuilder;
  errorBox: HTMLElement;
  compilingBox: HTMLElement;
  /** Compiles a program off the page's thread first (workers.ts, createShaderWarmer). */
  warm(key: ProgramKey): Promise<void>;
  undoButton: HTMLButtonElement;
  redoButton: HTMLButtonElement;
}

/** The renderer's options of `s`, its tileable wall the period built (so that the renderer does not build it again). */
export function rendererOptions(s: PlaygroundState, period: Period | null): WallRendererOptions {
  return { seed: s.seed, colors: s.colors, maxLine: s.maxLine, view: s.view, samples: s.samples, antialias: s.antialias, shading: s.shading, tileable: s.tileable ? period : null };
}

/** The store of a page starting at `initial` (on the unbounded wall: a period asked for comes into force once built). */
export function createStore(initial: PlaygroundState, parts: StoreParts): Store {
  const { gpu, canvas, periods, errorBox } = parts;
  let state: PlaygroundState = { ...initial, tileable: null };
  /** The tileable wall's period last built, or null. */
  let period: Period | null = null;
  /** True when `s` asks for no period, or for the one built. */
  const periodFits = (s: PlaygroundState): boolean => s.tileable === null || (period !== null && periodIs(period, { ...s.tileable, seed: s.seed, colors: s.colors, maxLine: s.maxLine }));
  /** The tileable wall laid around the openings last, for its period and list: laid again only when either changes. */
  let tiled: { period: Period; openings: PlaygroundState['openings']; wall: Wall } | null = null;
  /** The wall laid around `s`'s openings (once per list; on a tileable wall, repeating with its period), or null for none. */
  const laidOf = (s: PlaygroundState): Wall | null => {
    if (!(s.tileable && period)) return laidWall(s);
    if (s.openings.length === 0) return null;
    if (tiled?.period !== period || tiled.openings !== s.openings) tiled = { period, openings: s.openings, wall: laidWallOfPeriod(period, laidOpenings(s.openings)) };
    return tiled.wall;
  };
  const wallOf = (s: PlaygroundState): Wall => laidOf(s) ?? (s.tileable && period ? wallOfPeriod(period) : createWall({ seed: s.seed, colors: s.colors, maxLine: s.maxLine }));
  let wall = wallOf(state);
  // The wall laid around the openings (laid once per list): the renderer's table is made from it.
  const options = (s: PlaygroundState): WallRendererOptions => ({ ...rendererOptions(s, period), openings: laidOf(s) });
  const shows: ((s: PlaygroundState) => void)[] = [];

  // Undo and redo (undo.ts): a step per change of the wall or the look, a gesture's burst
  // of changes as one; a state brought back by them is not recorded again.
  const steps = createUndo({ limit: 500, burstMs: 500 });
  let replaying = false;
  function travel(to: PlaygroundState | null): void {
    if (!to) return;
    replaying = true;
    try {
      update(to);
    } finally {
      replaying = false;
    }
  }
  /** A state that had to wait (a compile, a period), as what asked for it: undo, redo or the page's load is not a step of its own. */
  const bringIn = (next: PlaygroundState, quiet: boolean) => (quiet ? travel(next) : update(next));

  // The URL follows the state, replaced in place (a history entry per change would flood it).
  let urlTimer = 0;
  const writeUrl = () => {
    clearTimeout(urlTimer);
    history.replaceState(null, '', `?${writeQuery(state)}`);
  };

  // A program to compile takes seconds on SwiftShader: a worker compiles it first (the
  // page's own link then comes from the GPU process's cache), the page says so meanwhile,
  // and the state comes into force once it is linked; changes made meanwhile replace the
  // one waiting.
  let compiling: { next: PlaygroundState; quiet: boolean } | null = null;
  function needsCompile(next: PlaygroundState): boolean {
    try {
      return gpu !== null && !gpu.compiled(options(next));
    } catch {
      return false; // bad options: set() below refuses them and says why
    }
  }
  /** Compiles what the state waiting needs in the worker, then brings it in (compiled again here, from the cache) as the change (or the undo) that asked for it. */
  function compile(): void {
    const { next } = compiling!;
    parts.warm(programKeyOf(options(next))).then(() => {
      // A change made meanwhile that needs another program: that one first.
      if (compiling!.next !== next && needsCompile(compiling!.next)) return compile();
      const { next: n, quiet } = compiling!;
      compiling = null;
      try {
        gpu?.set(options(n));
      } catch {
        // set() in update refuses it again, and says why
      }
      say(parts.compilingBox, null);
      bringIn(n, quiet);
    });
  }

  let refused = false;
  function update(next: PlaygroundState): void {
    next = parts.clamp(next);
    if (!periodFits(next)) return periods.build(next, replaying);
    // A new period asked for (or none) supersedes the one being built; other changes let it go on.
    if (periods.building && next.tileable !== state.tileable) periods.stop();
    if (compiling || needsCompile(next)) {
      const waiting = compiling !== null;
      compiling = { next, quiet: replaying };
      if (waiting) return;
      say(parts.compilingBox, 'compiling the shader…');
      canvas.dataset.owed = '1';
      compile();
      return;
    }
    try {
      gpu?.set(options(next));
      if (next.seed !== state.seed || next.colors !== state.colors || next.maxLine !== state.maxLine || JSON.stringify(next.tileable) !== JSON.stringify(state.tileable) || next.openings !== state.openings) wall = wallOf(next);
    } catch (e) {
      say(errorBox, (e as Error).message);
      refused = true;
      return;
    }
    if (refused) {
      say(errorBox, null);
      refused = false;
    }
    if (!replaying) steps.record(state, next, performance.now());
    parts.undoButton.disabled = !steps.canUndo;
    parts.redoButton.disabled = !steps.canRedo;
    state = next;
    clearTimeout(urlTimer);
    urlTimer = window.setTimeout(writeUrl, 150);
    for (const show of shows) show(state);
  }

  // A period built comes into force as what asked for it; one that failed says why.
  periods.done((built, next, quiet) => {
    period = built;
    bringIn({ ...state, seed: next.seed, colors: next.colors, maxLine: next.maxLine, tileable: next.tileable }, quiet);
  }, (message) => say(errorBox, `tileable: ${message}`));

  return {
    get state() {
      return state;
    },
    get pending() {
      return compiling ? compiling.next : state;
    },
    get wall() {
      return wall;
    },
    options,
    update,
    travel,
    undo: () => travel(steps.undo(state)),
    redo: () => travel(steps.redo(state)),
    writeUrl,
    onChange: (show) => void shows.push(show),
  };
}
