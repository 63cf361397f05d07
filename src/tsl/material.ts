// wallNodeMaterial: the wall materials of stochastic-wall/three for WebGPURenderer, with
// the same options (mapping, scale per axis, base material, live changes), built from
// the node functions. A wall node material is a class extending a three.js node
// material that owns its uniforms: clone() and copy() give a material with uniforms and
// nodes of its own (three's copy would share the source's nodes, and so its uniforms).
import {
  MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshPhysicalNodeMaterial, MeshStandardNodeMaterial, MeshToonNodeMaterial,
  NodeMaterial, Vector2, Vector3, Vector4, type Node, type UniformNode,
} from 'three/webgpu';
import * as TSL from 'three/tsl';
import { abs, atan, attribute, dFdx, dFdy, float, Fn, frontFacing, int, Loop, mat4, materialColor, materialEmissive, materialRoughness, modelWorldMatrix, normalView, normalWorld, positionView, positionViewDirection, positionWorld, pow, select, sign, step, uniform, uv, vec2, vec3, vec4 } from 'three/tsl';
import { PARALLAX_MIN_COS } from '../materials/parallax.js';
import { CYLINDER, type MaterialSettings, type WallMaterialOptions } from '../materials/options.js';
import { wallClasses, type BaseClass, type WallFields } from '../materials/class.js';
import { column, SLOTS, tiltAlong, wallBrick, wallParallaxPoint, wallSurface, wallSurfaceTilted, wallView, type Compile } from './nodes.js';
import type { WallView } from '../library/views.js';
import { constantPeriod, tileableOption } from '../tileable/option.js';
import type { OpeningsTable } from '../core/table.js';
import type { Period } from '../tileable/period.js';

/** The uniforms of a wall node material (`material.wall`): set `.value` to change the wall live, with no new program, or call `setWall`. */
export interface WallNodeUniforms {
  /** (seed, colors, maxLine; 0: no limit); a maxLine of another dapping kind needs setWall (a rebuild). */
  params: UniformNode<'vec3', Vector3>;
  /** The integer cell at the mapping's (0, 0). */
  origin: UniformNode<'vec2', Vector2>;
  /** Cell heights per unit along u and v. */
  scale: UniformNode<'vec2', Vector2>;
  /** The triplanar blend's power. */
  sharpness: UniformNode<'float', number>;
  /** Parallax: the mortar's depth below the faces, cell heights (a change of steps needs setWall). */
  parallaxDepth: UniformNode<'float', number>;
  /** packShading's slots; a shading that turns a feature on or off needs setWall (a rebuild). */
  shading: UniformNode<'vec4', Vector4>[];
}

/** What every wall node material adds to its three.js class: `setWall` changes uniforms when they carry the change, and builds new nodes when the dapping kind, the features or the mapping change. */
export type WallNodeMaterialFields = WallFields<WallNodeUniforms>;

/** New uniforms holding `m`. */
export function newUniforms(m: MaterialSettings): WallNodeUniforms {
  const u: WallNodeUniforms = {
    params: uniform(new Vector3()), origin: uniform(new Vector2()), scale: uniform(new Vector2()), sharpness: uniform(0), parallaxDepth: uniform(0),
    shading: Array.from({ length: SLOTS }, () => uniform(new Vector4())),
  };
  writeUniforms(u, m);
  return u;
}

/** Writes `m` into the uniforms `u`. */
export function writeUniforms(u: WallNodeUniforms, m: MaterialSettings): void {
  u.params.value.set(...m.params);
  u.origin.value.set(...m.origin);
  u.scale.value.set(...m.scale);
  u.sharpness.value = m.sharpness;
  u.parallaxDepth.value = m.parallax;
  u.shading.forEach((s, k) => s.value.fromArray(m.shading, 4 * k));
}

/** Projection k (along x, y, z) of a world vector p, signed by the normal n as stochastic-wall/three's wallProject. */
function project(k: number, p: Node<'vec3'>, n: Node<'vec3'>): Node<'vec2'> {
  if (k === 0) return vec2(select(n.x.lessThan(0), p.z, p.z.negate()), p.y);
  if (k === 1) return vec2(p.x, select(n.y.lessThan(0), p.z, p.z.negate()));
  return vec2(select(n.z.lessThan(0), p.x.negate(), p.x), p.y);
}

/** Three's nodes of the geometry's normal, unperturbed by the material (in recent releases; before them, the shading normal, which costs a second surface). */
const geometry = TSL as unknown as { normalWorldGeometry?: Node<'vec3'>; normalViewGeometry?: Node<'vec3'> };
/** The world normal of the geometry. */
const geometryNormal = (): Node<'vec3'> => (geometry.normalWorldGeometry ?? normalWorld).normalize();

/**
 * The world normal, point and point derivatives in the mesh's frame (mapping 'box'):
 * S^-1 A^T (v - t) of its world matrix [A | t], as materials/box.ts and three/chunks.ts.
 */
function inBoxFrame(w: { n: Node<'vec3'>; q: Node<'vec3'>; qx: Node<'vec3'>; qy: Node<'vec3'> }): { n: Node<'vec3'>; q: Node<'vec3'>; qx: Node<'vec3'>; qy: Node<'vec3'> } {
  const m = modelWorldMatrix as unknown as { element(k: number): { xyz: Node<'vec3'> } };
  const a = [0, 1, 2].map((k) => m.element(k).xyz);
  const s = a.map((c) => c.length());
  const into = (v: Node<'vec3'>) => vec3(v.dot(a[0]!).div(s[0]!), v.dot(a[1]!).div(s[1]!), v.dot(a[2]!).div(s[2]!));
  return { n: into(w.n), q: into(w.q.sub(m.element(3).xyz)), qx: into(w.qx), qy: into(w.qy) };
}

/** Where the wall lies at a fragment: each projection's wall point (cell heights), its screen derivatives and its weight. */
interface Projection {
  st: Node<'vec2'>;
  dx: Node<'vec2'>;
  dy: Node<'vec2'>;
  weight: Node<'float'> | null;
}

/**
 * The projections of `mapping` (MAPPINGS' index): the UVs; the world position along the
 * axis nearest the normal (0/1 masks, so the sum is exact); or all three, weighted by
 * the normal's components to the power sharpness. World derivatives are projected, not
 * taken of the projection: no seam where it changes.
 */
function projections(mapping: number, u: WallNodeUniforms, period: Period | null): Projection[] {
  if (mapping === 0) {
    const st = uv().mul(u.scale);
    return [{ st, dx: dFdx(st), dy: dFdy(st), weight: null }];
  }
  // The geometry's normal, as stochastic-wall/three's vWallNormal: three's normalWorld is
  // built from the material's own normal (ours, made from this surface), so the surface
  // was built twice, once for the normal and once for the colour (docs/THREE.md, "What the node material costs").
  const world = { n: geometryNormal(), q: positionWorld as Node<'vec3'>, qx: dFdx(positionWorld), qy: dFdy(positionWorld) };
  const { n, q, qx, qy } = mapping >= 3 ? inBoxFrame(world) : world;
  if (mapping === CYLINDER) {
    // Round the frame's y axis, the period once round, as stochastic-wall/three's GLSL (materials/fragment.ts).
    const round = u.shading[4]!.w.mul(period!.width / (2 * Math.PI));
    const inv = round.div(q.x.mul(q.x).add(q.z.mul(q.z)).max(1e-20));
    const along = (d: Node<'vec3'>) => vec2(q.z.mul(d.x).sub(q.x.mul(d.z)).mul(inv), d.y.mul(u.scale.y));
    return [{ st: vec2(atan(q.x, q.z).mul(round), q.y.mul(u.scale.y)), dx: along(qx), dy: along(qy), weight: null }];
  }
  const along = (k: number, weight: Node<'float'> | null): Projection => ({ st: project(k, q, n).mul(u.scale), dx: project(k, qx, n).mul(u.scale), dy: project(k, qy, n).mul(u.scale), weight });
  if (mapping === 1 || mapping === 3) {
    const a = abs(n);
    const wx = step(a.y, a.x).mul(step(a.z, a.x)), wy = float(1).sub(wx).mul(step(a.z, a.y)), wz = float(1).sub(wx).sub(wy);
    // The chosen projection's axes (project's, one of them each time): a point's wall
    // coordinates are two dot products with them, each one component exactly (the others
    // times 0), rather than all three projections computed and two of them dropped.
    const u0 = vec3(wy.add(wz.mul(select(n.z.lessThan(0), -1, 1))), 0, wx.mul(select(n.x.lessThan(0), 1, -1))).toVar();
    const u1 = vec3(0, wx.add(wz), wy.mul(select(n.y.lessThan(0), 1, -1))).toVar();
    const on = (p: Node<'vec3'>) => vec2(p.dot(u0), p.dot(u1)).mul(u.scale);
    return [{ st: on(q), dx: on(qx), dy: on(qy), weight: null }];
  }
  const w0 = pow(abs(n), vec3(u.sharpness));
  const w1 = w0.mul(step(w0.x.add(w0.y).add(w0.z).mul(0.02), w0));
  const w = w1.div(w1.x.add(w1.y).add(w1.z)).toVar();
  return [along(0, w.x), along(1, w.y), along(2, w.z)];
}

/** An instance's wallInstanceOrigin (cells, rounded: interpolated), where the geometry has one; else 0. */
const instanceOrigin = () => (Fn((builder: { geometry: { hasAttribute(name: string): boolean } | null }) =>
  builder.geometry?.hasAttribute('wallInstanceOrigin') ? attribute('wallInstanceOrigin', 'vec2').add(0.5).floor() : vec2(0, 0)) as unknown as () => Node<'vec2'>)();

/** Sum of `terms` weighted (a single unweighted term as is). */
function blend<T extends 'vec3' | 'vec4'>(terms: { value: Node<T>; weight: Node<'float'> | null }[]): Node<T> {
  if (terms.length === 1 && terms[0]!.weight === null) return terms[0]!.value;
  const weighted = terms.map((t) => (t.value as unknown as Node<'vec4'>).mul(t.weight!));
  return weighted.reduce((a, b) => a.add(b)) as unknown as Node<T>;
}

/** The wall's surface at a fragment as nodes: its packed columns blended over the projections (wallSurface's mat4, column by column; for triplanar, column 1's xyz is the tilted view normal), each projection's tilt of the view normal, and whether the fragment lies in a hole of the openings (null: the wall has none). */
export interface WallSurfaceNodes {
  columns: [Node<'vec4'>, Node<'vec4'>, Node<'vec4'>, Node<'vec4'>];
  normal: Node<'vec3'>;
  hole: Node<'bool'> | null;
}

/** A number for each openings' table and tileable wall a material drew, for its compile key. */
const drawnIds = new WeakMap<OpeningsTable | Period, number>();
let drawnSeen = 0;
const idOf = (d: OpeningsTable | Period | null | undefined) => {
  if (d && !drawnIds.has(d)) drawnIds.set(d, ++drawnSeen);
  return d ? drawnIds.get(d) : 0;
};
/** The compile key of `m`: what its nodes are built for. */
export function compileKey(m: MaterialSettings): string {
  return JSON.stringify([m.defines, m.mapping, idOf(m.openings?.table), idOf(m.period)]);
}

/**
 * The projections with parallax: each point moved where the view ray meets the bricks'
 * shape, as stochastic-wall/three's wallRelieve (materials/fragment.ts), in view space:
 * the ray's step across the surface per unit depth into wall coordinates by their
 * gradients on the surface, a cell height 1 / the larger gradient.
 */
function relieved(all: Projection[], u: WallNodeUniforms, origin: Node<'vec2'>, cells: Node<'vec2'>, compile: Compile): Projection[] {
  const q0 = dFdx(positionView).toVar(), q1 = dFdy(positionView).toVar(), v = positionViewDirection;
  const face0 = q0.cross(q1), face = select(face0.dot(v).lessThan(0), face0.negate(), face0);
  const n0 = (geometry.normalViewGeometry ?? normalView).normalize(), n = select(n0.dot(face).lessThan(0), n0.negate(), n0).toVar();
  const vn = v.dot(n);
  const away = n.mul(vn).sub(v).div(vn.max(PARALLAX_MIN_COS)).toVar();
  const c1 = q1.cross(n).toVar(), c0 = n.cross(q0).toVar();
  const d = sign(q0.dot(c1)).mul(u.parallaxDepth);
  return all.map((p) => {
    const gs = c1.mul(p.dx.x).add(c0.mul(p.dy.x)), gt = c1.mul(p.dx.y).add(c0.mul(p.dy.y));
    const g = gs.length().max(gt.length());
    const shift = select(g.greaterThan(0), vec2(gs.dot(away), gt.dot(away)).mul(d.div(g)), vec2(0, 0));
    const st = wallParallaxPoint({ origin, local: p.st.mul(cells), shift: shift.mul(cells), params: u.params, shading: u.shading, ...compile }).div(cells);
    return { ...p, st };
  });
}

/** Where the wall lies at a fragment of a material with uniforms `u` and settings `m`: what it compiles, cells per cell height, the origin, the projections, and whether the fragment lies in a hole (null: no openings). */
function wallAt(u: WallNodeUniforms, m: MaterialSettings) {
  const compile: Compile = { defines: m.defines, openings: m.openings?.table ?? null, tileable: m.period };
  const cells = vec2(u.shading[4]!.w.reciprocal(), 1);
  const origin = u.origin.add(instanceOrigin());
  const all = m.defines.WALL_PARALLAX ? relieved(projections(m.mapping, u, m.period), u, origin, cells, compile) : projections(m.mapping, u, m.period);
  // In a hole where the projection that weighs most (the first of equals) puts the fragment's centre, as stochastic-wall/three's wallInHole.
  const holes = compile.openings ? all.map((p) => column(wallBrick({ origin, local: p.st.mul(cells), params: u.params, ...compile }), 3).x.equal(1)) : null;
  const hole = !holes ? null : holes.length === 1 ? holes[0]! : select(all[0]!.weight!.greaterThanEqual(all[1]!.weight!).and(all[0]!.weight!.greaterThanEqual(all[2]!.weight!)), holes[0]!, select(all[1]!.weight!.greaterThanEqual(all[2]!.weight!), holes[1]!, holes[2]!));
  return { compile, cells, origin, all, hole: hole as Node<'bool'> | null };
}

/**
 * The triplanar surface as one loop over the projections that weigh, as wallMaterial's
 * GLSL loops (a trip count that varies: a projection of no weight costs nothing, and the
 * surface's code is there once, not three times). Each turn adds its weighted surface
 * with its normal already tilted (wallSurfaceTilted), from the geometry's view normal
 * facing the viewer, which three's normal and colour passes both see the same: the loop
 * is built once for both. Column 1 holds the tilted normal, not the wall's.
 */
function triplanarSurface(u: WallNodeUniforms, at: ReturnType<typeof wallAt>): WallSurfaceNodes {
  const { compile, cells, origin, all, hole } = at;
  const sum = Fn(() => {
    // Derivatives first, in uniform control flow (an error in WGSL inside the loop).
    const q0 = dFdx(positionView).toVar(), q1 = dFdy(positionView).toVar();
    const p = all.map((a) => ({ st: a.st.toVar(), dx: a.dx.toVar(), dy: a.dy.toVar(), weight: a.weight! }));
    const n = geometry.normalViewGeometry ?? normalView, facing = (geometry.normalViewGeometry ? select(frontFacing, n, n.negate()) : n).toVar();
    const sums = [0, 1, 2, 3].map(() => vec4(0).toVar());
    const weighs = p.map((a) => a.weight.greaterThan(0));
    const first = select(weighs[0]!, int(0), select(weighs[1]!, int(1), int(2))).toVar();
    const second = select(first.equal(0).and(weighs[1]!), int(1), int(2)).toVar();
    const count = weighs.map((w) => select(w, int(1), int(0))).reduce((a, b) => a.add(b));
    Loop(count, ({ i }: { i: Node<'int'> }) => {
      const k = select(i.equal(0), first, select(i.equal(1), second, int(2)));
      const pick = <T extends 'vec2' | 'float'>(f: (a: (typeof p)[number]) => Node<T>) => select(k.equal(0), f(p[0]!), select(k.equal(1), f(p[1]!), f(p[2]!))) as Node<T>;
      const dx = pick((a) => a.dx), dy = pick((a) => a.dy), weight = pick((a) => a.weight);
      const s = wallSurfaceTilted({ origin, local: pick((a) => a.st).mul(cells), dx: dx.mul(cells), dy: dy.mul(cells), params: u.params, shading: u.shading, normal: facing, q0, q1, st0: dx, st1: dy, ...compile }).toVar();
      sums.forEach((v, j) => v.addAssign(column(s, j).mul(weight)));
    });
    return mat4(sums[0]!, sums[1]!, sums[2]!, sums[3]!);
  }) as unknown as () => Node<'mat4'>;
  const s = sum().toVar();
  return { columns: [column(s, 0), column(s, 1), column(s, 2), column(s, 3)], normal: column(s, 1).xyz.normalize(), hole };
}

/** The surface of the wall with uniforms `u` and settings `m` (its mapping, its compile settings, its openings), as nodes. */
export function wallSurfaceNodes(u: WallNodeUniforms, m: MaterialSettings): WallSurfaceNodes {
  const at = wallAt(u, m);
  if (at.all.length > 1) return triplanarSurface(u, at);
  const { compile, cells, origin, all, hole } = at;
  const surfaces = all.map((p) => ({ p, s: wallSurface({ origin, local: p.st.mul(cells), dx: p.dx.mul(cells), dy: p.dy.mul(cells), params: u.params, shading: u.shading, ...compile }).toVar() }));
  const part = (k: number) => blend(surfaces.map(({ p, s }) => ({ value: column(s, k), weight: p.weight })));
  const normal = blend(surfaces.map(({ p, s }) => {
    const n = column(s, 1).xyz;
    return { value: tiltAlong(normalView, p.dx, p.dy, n.xy.negate().div(n.z), compile), weight: p.weight };
  })).normalize();
  return { columns: [part(0), part(1), part(2), part(3)], normal, hole };
}

/** View `view` of the wall with uniforms `u` and settings `m`, blended over the projections as stochastic-wall/three's wallShaderMaterial, in display values; and the hole test (null: no openings). */
export function wallViewNodes(u: WallNodeUniforms, m: MaterialSettings, view: WallView): { colour: Node<'vec3'>; hole: Node<'bool'> | null } {
  const { compile, cells, origin, all, hole } = wallAt(u, m);
  const colour = blend(all.map((p) => ({ value: wallView({ origin, local: p.st.mul(cells), dx: p.dx.mul(cells), dy: p.dy.mul(cells), params: u.params, shading: u.shading, view, ...compile }), weight: p.weight })));
  return { colour, hole };
}

/**
 * The material's nodes from the wall (as stochastic-wall/three's wallMaterial): the
 * albedo, a display (sRGB) colour, to linear for three's lighting, dimmed by the
 * occlusion and the shortened mean normal; the roughness scales the material's (where
 * the base has one); the relief tilts the mesh's normal; the emission adds to the
 * material's.
 */
function build(material: NodeMaterial & WallNodeMaterialFields, m: MaterialSettings): void {
  const { columns: [c0, c1, c2, c3], normal, hole } = wallSurfaceNodes(material.wall, m);
  const target = material as unknown as Record<string, Node | null>;
  target.colorNode = materialColor.mul(pow(c0.xyz.mul(c3.x), vec3(2.2)).mul(c3.y));
  if ('roughnessNode' in material) target.roughnessNode = materialRoughness.mul(c1.w);
  target.normalNode = normal;
  target.emissiveNode = materialEmissive.add(pow(c2.xyz, vec3(2.2)));
  // Holes discarded, by three's own mask (kept where true).
  if (hole && !('maskNode' in material)) throw new TypeError('openings need NodeMaterial.maskNode (three r171 or later) to discard the holes');
  if ('maskNode' in material) target.maskNode = hole ? hole.not() : null;
}

/** The tileable option as stochastic-wall/three reads it, of a period whose edge map fits in the shader (three binds no texture of ours). */
export const tslTileable = (input: unknown, kept: Period | null, wall: { seed: number; colors: number; maxLine: number }, what: string): Period | null => {
  const p = input === undefined ? null : tileableOption(input, kept, wall, what);
  return p && constantPeriod(p, 'stochastic-wall/tsl');
};

/** The wall classes over three's node materials: nodes built from the node functions (materials/class.ts). */
const walls = /* @__PURE__ */ wallClasses<WallNodeUniforms>({
  what: 'wallNodeMaterial',
  className: 'WallNodeMaterial',
  bases: [MeshStandardNodeMaterial, MeshPhysicalNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshToonNodeMaterial],
  root: NodeMaterial,
  // Not enumerable: NodeMaterial.copy copies every enumerable field, and would share the uniforms.
  enumerable: false,
  tileable: (input, kept, wall, what) => tslTileable(input, kept, wall, what),
  newUniforms,
  writeUniforms,
  copyUniforms(w, u) {
    w.params.value.copy(u.params.value);
    w.origin.value.copy(u.origin.value);
    w.scale.value.copy(u.scale.value);
    w.sharpness.value = u.sharpness.value;
    w.parallaxDepth.value = u.parallaxDepth.value;
    w.shading.forEach((s, k) => s.value.copy(u.shading[k]!.value));
  },
  compileKey,
  compile: (material, m) => build(material as unknown as NodeMaterial & WallNodeMaterialFields, m),
  made(cls) {
    // WebGLRenderer (not WebGPURenderer) calls a material's onBeforeRender before it builds
    // the program, which for a node material fails deep in three with an unnamed TypeError.
    Object.defineProperty(cls.prototype, 'onBeforeRender', {
      configurable: true,
      writable: true,
      value(this: NodeMaterial, renderer: { isWebGLRenderer?: boolean } | undefined) {
        if (renderer?.isWebGLRenderer) throw new TypeError(`stochastic-wall/tsl: ${this.constructor.name} is for three's WebGPURenderer (both of its backends); on WebGLRenderer draw the wall with wallMaterial from stochastic-wall/three (the same options)`);
      },
    });
  },
});

type WallNodeClass<B extends new () => NodeMaterial> = new (options?: WallMaterialOptions & { material?: object | undefined }) => InstanceType<B> & WallNodeMaterialFields;

/** The wall node material class extending `Base` (a three.js node material), made once per base. */
export function wallNodeMaterialClass<B extends new () => NodeMaterial>(Base: B): WallNodeClass<B> {
  return walls.classOf(Base as unknown as BaseClass) as unknown as WallNodeClass<B>;
}

/** A MeshStandardNodeMaterial whose colour, roughness, normal and emission come from the wall; `clone()` and `copy()` keep the wall (uniforms and nodes of their own). */
export const WallNodeMaterial = /* @__PURE__ */ wallNodeMaterialClass(MeshStandardNodeMaterial);
/** A WallNodeMaterial (an instance of the class). */
export type WallNodeMaterial = InstanceType<typeof WallNodeMaterial>;

/** Options of wallNodeMaterial: stochastic-wall/three's wallMaterial options, with node material classes for `baseMaterial`. */
export interface WallNodeMaterialParameters<M extends NodeMaterial = MeshStandardNodeMaterial> extends WallMaterialOptions {
  /** Any other parameters of the base material (three checks them). */
  material?: Record<string, unknown> | undefined;
  /** The node material the wall fills: MeshStandardNodeMaterial (default), MeshPhysicalNodeMaterial, MeshLambertNodeMaterial, MeshPhongNodeMaterial, MeshToonNodeMaterial, a subclass, or an instance whose parameters are copied. */
  baseMaterial?: (new () => M) | M | undefined;
}

/**
 * A wall node material for WebGPURenderer (both backends): `baseMaterial`'s class
 * (default MeshStandardNodeMaterial) with the wall's colour, normal, emission and, where
 * the base has it, roughness: the options of stochastic-wall/three's wallMaterial, the
 * same picture. The uniforms are in `material.wall`. Throws RangeError naming the field
 * on bad options, TypeError on a base it cannot fill.
 */
export function wallNodeMaterial<M extends NodeMaterial = MeshStandardNodeMaterial>(options?: WallNodeMaterialParameters<M>): M & WallNodeMaterialFields {
  return walls.create(options) as unknown as M & WallNodeMaterialFields;
}
