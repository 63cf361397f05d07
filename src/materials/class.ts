/**
 * The wall material classes of both three.js integrations, written once: a class per
 * base material that owns its uniforms (`material.wall`), checks its options, changes
 * them live (`setWall`), and gives clone() and copy() uniforms of their own holding the
 * source's live values. stochastic-wall/three (defines patched into three's shaders) and
 * stochastic-wall/tsl (nodes) each pass the hooks that differ (docs/THREE.md).
 * No three.js import: the backends pass their classes in.
 */
import { checkOptions, formatValue } from '../core/check.js';
import type { Period, TileableOf } from '../tileable/period.js';
import { MATERIAL_KNOWN, materialParameters, materialSettings, mergedOptions, plainOptions, type MaterialSettings, type WallMaterialOptions } from './options.js';

/** The part of three's Material the classes use (both Material and NodeMaterial have it). */
export interface BaseMaterial {
  userData: Record<string, unknown>;
  needsUpdate: boolean;
  setValues(values: Record<string, unknown>): void;
  copy(source: BaseMaterial): this;
}
/** A three.js material class the wall can extend. */
export type BaseClass = new () => BaseMaterial;

/** What every wall material adds to its three.js class, with uniforms U. */
export interface WallFields<U> {
  /** True on every wall material. */
  readonly isWallMaterial: true;
  /** The uniforms, its own (clone and copy make new ones). */
  readonly wall: U;
  /** The wall options in force (setWall's merged changes). */
  readonly wallOptions: Readonly<WallMaterialOptions>;
  /** Changes the wall: `changes` over the options in force (undefined: the default). RangeError naming a bad field. */
  setWall(changes: WallMaterialOptions): this;
}

/** What a wall material owns beyond three's fields. */
interface WallState {
  options: WallMaterialOptions;
  /** The tileable wall drawn: setWall keeps it while its period, seed, colors and maxLine stay. */
  period: Period | null;
  /** What the program (or the nodes) was compiled for: the backend's key of its settings. */
  compiled: string | null;
}

/** What differs between the backends. */
export interface WallClassHooks<U> {
  /** The factory's name in messages ('wallMaterial'). */
  what: string;
  /** The class name over the default base ('WallMaterial'); others are 'WallMaterial(Base)'. */
  className: string;
  /** The classes the wall can extend, the default first, and their names in the message that refuses another. */
  bases: readonly BaseClass[];
  /** The root of the classes an instance may be (three's Material or NodeMaterial). */
  root: abstract new () => BaseMaterial;
  /** material.wall is enumerable (three's WebGLRenderer), or not (NodeMaterial.copy would share it). */
  enumerable: boolean;
  /** The period the tileable option asks for (`kept`, the one in force, when it still fits), or null; a subpath that draws none refuses it. */
  tileable(input: unknown, kept: Period | null, wall: { seed: number; colors: number; maxLine: number }, what: string): Period | null;
  newUniforms(m: MaterialSettings): U;
  writeUniforms(u: U, m: MaterialSettings): void;
  /** Copies the live values of `from` into `to` (whether setWall or a hand on `.value` put them there). */
  copyUniforms(to: U, from: U): void;
  /** The key of what `m` compiles: a change of key recompiles. */
  compileKey(m: MaterialSettings): string;
  /** False when what `m` compiled is no longer in `material` (its defines replaced by three's parameters, say): it is compiled again. */
  compiledIn?(material: BaseMaterial & WallFields<U>, m: MaterialSettings): boolean;
  /** Makes `material` draw `m` where the key changed (defines, or nodes); `previous` the settings compiled before, null at first. */
  compile(material: BaseMaterial & WallFields<U>, m: MaterialSettings, previous: MaterialSettings | null): void;
  /** Called once on each class made (a backend's accessors on its prototype, say). */
  made?(cls: BaseClass): void;
  /** Called at the end of the constructor (a backend's warnings, say). */
  created?(material: BaseMaterial & WallFields<U>): void;
  /** Called at the end of copy(source), `source` a wall material or not. */
  copied?(material: BaseMaterial & WallFields<U>, source: BaseMaterial): void;
}

/** The wall classes of one backend and its factory function. */
export interface WallClasses<U> {
  /** The wall class extending `Base`, made once per base; a wall class (or a subclass of one) is its own. */
  classOf(Base: BaseClass): new (options?: WallMaterialOptions & { material?: object | undefined }) => BaseMaterial & WallFields<U>;
  /** A material of `options.baseMaterial`'s class (a class or an instance, whose parameters are copied), default the first base. */
  create(options: (WallMaterialOptions & { material?: unknown; baseMaterial?: unknown }) | undefined): BaseMaterial & WallFields<U>;
}

/** The wall classes of a backend, from its hooks. */
export function wallClasses<U>(hooks: WallClassHooks<U>): WallClasses<U> {
  const states = new WeakMap<BaseMaterial, WallState>();
  const settings = new WeakMap<BaseMaterial, MaterialSettings>();
  const classes = new WeakMap<BaseClass, BaseClass>();
  /** The wall classes made: a base that is one of them (or extends one) needs no other. */
  const made = new Set<BaseClass>();
  const KNOWN = [...MATERIAL_KNOWN, 'material'] as const;
  type Wall = BaseMaterial & WallFields<U>;

  /** Writes checked settings `m` of options `o` into `material`; a recompile when its key changes (or always, `force`). */
  function apply(material: Wall, o: WallMaterialOptions, m: MaterialSettings, force: boolean): void {
    const s = states.get(material)!;
    hooks.writeUniforms(material.wall, m);
    const key = hooks.compileKey(m);
    if (force || key !== s.compiled || hooks.compiledIn?.(material, m) === false) {
      hooks.compile(material, m, settings.get(material) ?? null);
      material.needsUpdate = true;
    }
    settings.set(material, m);
    s.options = o;
    s.period = m.period;
    s.compiled = key;
    material.userData.stochasticWall = plainOptions(o);
  }

  /** The tileable option read with the period in force kept while nothing it depends on changes. */
  const keeping = (kept: Period | null): TileableOf => (input, wall, what) => hooks.tileable(input, kept, wall, what);

  /** The class of `base` or an instance's class, checked to be one the wall can extend. */
  function baseClass(base: unknown): BaseClass {
    const cls = typeof base === 'function' ? base : base instanceof hooks.root ? base.constructor : null;
    if (typeof cls !== 'function' || !hooks.bases.some((b) => cls === b || cls.prototype instanceof b)) {
      const names = hooks.bases.map((b) => b.name);
      throw new TypeError(`baseMaterial must be ${names.slice(0, -1).join(', ')} or ${names.at(-1)} (a class or an instance), got ${formatValue(base)}`);
    }
    return cls as BaseClass;
  }

  function classOf(Base: BaseClass) {
    baseClass(Base);
    // A wall class (or a subclass of one) draws the wall already: it is its own.
    if (made.has(Base) || [...made].some((w) => Base.prototype instanceof w)) return Base as unknown as new (options?: WallMaterialOptions & { material?: object | undefined }) => Wall;
    let cls = classes.get(Base);
    if (!cls) {
      const Wall = class extends Base {
        declare readonly isWallMaterial: true;
        declare readonly wall: U;
        constructor(options?: WallMaterialOptions & { material?: object | undefined }) {
          super();
          const { material: params, ...wall } = checkOptions(hooks.what, options, KNOWN);
          const m = materialSettings(hooks.what, wall, keeping(null));
          Object.defineProperty(this, 'wall', { value: hooks.newUniforms(m), enumerable: hooks.enumerable });
          states.set(this, { options: {}, period: null, compiled: null });
          apply(this as unknown as Wall, wall, m, false);
          const defaults = 'roughness' in this ? { roughness: 1, metalness: 0 } : {};
          this.setValues({ ...defaults, ...materialParameters<object>(params, Base.name) } as Record<string, unknown>);
          // Three's parameters may have replaced what the wall compiled (`defines`): put back.
          apply(this as unknown as Wall, wall, m, false);
          hooks.created?.(this as unknown as Wall);
        }
        get wallOptions(): Readonly<WallMaterialOptions> {
          return states.get(this)!.options;
        }
        setWall(changes: WallMaterialOptions): this {
          const { options, period } = states.get(this)!;
          const next = mergedOptions(options, changes);
          apply(this as unknown as Wall, next, materialSettings('setWall', next, keeping(period)), false);
          return this;
        }
        override copy(source: BaseMaterial): this {
          if (!(source instanceof hooks.root)) throw new TypeError(`${this.constructor.name}.copy takes a ${hooks.root.name}, got ${formatValue(source)}`);
          super.copy(source);
          const me = this as unknown as Wall;
          const from = states.get(source);
          const { options, period } = from ?? states.get(this)!;
          // Three's copy resets what the wall compiled (defines, nodes): compiled again, then the live values.
          apply(me, options, materialSettings(hooks.what, options, keeping(period)), true);
          if (from) hooks.copyUniforms(me.wall, (source as Wall).wall);
          hooks.copied?.(me, source);
          return this;
        }
      };
      const name = Base === hooks.bases[0] ? hooks.className : `${hooks.className}(${Base.name})`;
      Object.defineProperty(Wall, 'name', { value: name });
      Object.defineProperty(Wall.prototype, 'isWallMaterial', { value: true });
      cls = Wall as unknown as BaseClass;
      hooks.made?.(cls);
      classes.set(Base, cls);
      made.add(cls);
    }
    return cls as unknown as new (options?: WallMaterialOptions & { material?: object | undefined }) => Wall;
  }

  function create(options: (WallMaterialOptions & { material?: unknown; baseMaterial?: unknown }) | undefined): Wall {
    const { baseMaterial, material: params, ...wall } = checkOptions(hooks.what, options, [...KNOWN, 'baseMaterial']);
    const Cls = classOf(baseMaterial === undefined ? hooks.bases[0]! : baseClass(baseMaterial));
    const material = new Cls({ ...wall, material: params as object | undefined });
    if (baseMaterial instanceof hooks.root) {
      // The instance's parameters, then the `material` option's over them, then the wall
      // asked for (over a wall material's own, and over defines the parameters replaced).
      material.copy(baseMaterial);
      material.setValues(materialParameters<object>(params, Cls.name) as Record<string, unknown>);
      apply(material, wall, materialSettings(hooks.what, wall, keeping(states.get(material)!.period)), false);
    }
    return material;
  }

  return { classOf, create };
}
