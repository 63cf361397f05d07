// Wall materials as react-three-fiber elements (docs/R3F.md). react-three-fiber sets a prop
// by assigning it to the instance, and puts a removed prop back to the value a fresh
// instance has (it makes one with no arguments, which is why the constructor here takes
// none it declares). So each wall option is an accessor: reading it gives the value in
// force, assigning it goes through setWall (new uniforms; a recompile only where the
// defines change). Nothing of React is imported: the element is a three.js class.
//
// Only types from the rest of the package: what runs here imports nothing of it but
// stochastic-wall/three's class, by name (src/r3f.ts), so that the other subpaths' code
// is split into chunks as it was.
import type { WallMaterialOptions } from '../materials/options.js';

/**
 * Every wall option with the value it has when not given, as a value it takes
 * (react-three-fiber puts a removed prop back to a fresh instance's value). The type
 * holds the list to WallMaterialOptions' fields; tests/r3f.test.ts checks each value
 * against the materials' own defaults.
 */
export const WALL_PROP_DEFAULTS = /* @__PURE__ */ Object.freeze({
  seed: 0,
  colors: 4,
  maxLine: 2,
  mapping: 'uv',
  scale: 8,
  origin: /* @__PURE__ */ Object.freeze([0, 0] as const),
  sharpness: 4,
  shading: 'castle',
  antialias: true,
  samples: 1,
  anisotropy: 8,
  tileable: null,
  openings: null,
  parallax: null,
} as const satisfies { [K in keyof Required<WallMaterialOptions>]: WallMaterialOptions[K] });
type Option = keyof typeof WALL_PROP_DEFAULTS;
const OPTIONS = Object.keys(WALL_PROP_DEFAULTS) as Option[];

/**
 * The option whose name three.js reads on every material, whatever its class (the
 * physical model's anisotropy: a standard material with `anisotropy` above 0 is drawn
 * with anisotropic lighting): on an element it goes by another name.
 */
const RENAMED = { anisotropy: 'wallAnisotropy' } as const;
type Renamed = keyof typeof RENAMED;

/** The wall options as writable props (`<wallMaterial seed={7} />`); the wall's `anisotropy` is `wallAnisotropy`. */
export type WallProps = { -readonly [K in Exclude<Option, Renamed>]: WallMaterialOptions[K] } & { -readonly [K in Renamed as (typeof RENAMED)[K]]: WallMaterialOptions[K] };

/** A wall material class: setWall and wallOptions on its instances. */
type WallClass = abstract new (options?: never) => { setWall(changes: WallMaterialOptions): unknown; readonly wallOptions: Readonly<WallMaterialOptions> };

/** The element class of wall class `C`: the same class with every wall option a property. */
export type WallElementClass<C extends WallClass> = (new (options?: ConstructorParameters<C>[0]) => InstanceType<C> & WallProps) & Omit<C, 'prototype'>;

const elements = new WeakMap<WallClass, WallClass>();

/**
 * The element class of a wall material class (`WallMaterial` of stochastic-wall/three,
 * `WallNodeMaterial` of stochastic-wall/tsl, or `wallMaterialClass(Base)`'s), made once per
 * class, for react-three-fiber's `extend`. Every option of WallMaterialOptions is a
 * property whose assignment calls setWall (`anisotropy` as `wallAnisotropy`: three reads
 * `anisotropy` on every material), except one the base already has, which stays the
 * base's. TypeError on another class.
 */
export function wallElementClass<C extends WallClass>(Wall: C): WallElementClass<C> {
  if (typeof Wall !== 'function' || !('setWall' in Wall.prototype)) {
    const got = typeof Wall === 'function' ? `the class ${(Wall as { name: string }).name || '(anonymous)'}` : Wall === null ? 'null' : `a value of type ${typeof Wall}`;
    throw new TypeError(`wallElementClass takes a wall material class (WallMaterial, WallNodeMaterial, wallMaterialClass(Base)), got ${got}`);
  }
  let Element = elements.get(Wall);
  if (!Element) {
    // The base's own names, from an instance (three makes most fields in its constructors).
    const probe = new (Wall as unknown as new () => object)() as { dispose?: () => void };
    const prop = (name: Option): string => (name in RENAMED ? RENAMED[name as Renamed] : name);
    const theirs = new Set(OPTIONS.filter((name) => prop(name) in probe));
    probe.dispose?.();
    Element = class extends (Wall as unknown as new (...args: unknown[]) => object) {
      constructor(...args: unknown[]) {
        super(...args);
      }
    } as unknown as WallClass;
    Object.defineProperty(Element, 'name', { value: Wall.name });
    for (const name of OPTIONS) {
      if (theirs.has(name)) continue;
      Object.defineProperty(Element.prototype, prop(name), {
        configurable: true,
        enumerable: false,
        get(this: InstanceType<C>) {
          const o = this.wallOptions;
          return Object.hasOwn(o, name) ? o[name] : WALL_PROP_DEFAULTS[name];
        },
        set(this: InstanceType<C>, value: unknown) {
          this.setWall({ [name]: value } as WallMaterialOptions);
        },
      });
    }
    elements.set(Wall, Element);
    elements.set(Element, Element);
  }
  return Element as unknown as WallElementClass<C>;
}
