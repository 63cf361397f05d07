/**
 * What the GLSL shares with the TypeScript, written once: the view ids (views.ts), the
 * dapping kinds and their maxLine threshold (core/dapping.ts), and how maxLine reaches
 * the shader. The `constants` chunk is generated from these definitions, never kept in
 * step by hand; every GLSL chunk that needs one of them includes <constants>.
 */
import { DAPPING_KINDS, PAIRS_MAX_LINE } from '../core/dapping.js';
import { P, Q } from '../core/hash.js';
import { ALTERNATIVES, CHECKERBOARD_VERTICAL } from '../core/solver.js';
import { PALETTE_MAX, presets, SHADING_DERIVED, SHADING_FEATURES, SHADING_FIELDS, packShading, type Shading } from '../core/shading.js';
import { VIEWS } from './views.js';
import { SURFACE_CONSTANTS } from './surface-constants.js';
import { stripComments } from './include.js';

/** maxLine as WallParams.maxLine holds it: 0.0 stands for Infinity (no limit). */
export function glslMaxLine(maxLine: number): number {
  return maxLine === Infinity ? 0 : maxLine;
}

/** Most alternatives of one case in Appendix B's table (2 bits a count), and bits of a pattern. */
const ALT_WIDTH = 3;
const PATTERN_BITS = 4;

/**
 * Appendix B's table (core/solver.ts ALTERNATIVES) packed into words for the shaders:
 * `counts` holds case k's count at bits 2k; `words` (8) hold two cases each, case k at
 * bits 12 (k & 1) of word k >> 1, its patterns 4 bits each. No array: a constant array
 * indexed at run time costs the WGSL a copy into memory on every call (docs/WGSL.md,
 * "What the WGSL costs"); a vector's component is picked in registers.
 */
function packedAlternatives(): { counts: number; words: number[] } {
  const words = new Array<number>(8).fill(0);
  let counts = 0;
  ALTERNATIVES.forEach((alts, k) => {
    if (alts.length > ALT_WIDTH || alts.some((a) => a >= 1 << PATTERN_BITS)) throw new Error(`Appendix B case ${k} does not fit the packed table`);
    counts |= alts.length << (2 * k);
    alts.forEach((a, j) => (words[k >> 1]! |= a << (ALT_WIDTH * PATTERN_BITS * (k & 1) + PATTERN_BITS * j)));
  });
  return { counts: counts >>> 0, words: words.map((w) => w >>> 0) };
}

const hex = (v: number) => `0x${v.toString(16)}u`;

/**
 * The hash's moduli (core/hash.ts) and the packed tables of Appendix B (core/solver.ts),
 * in either language: `constant(type, name, value)` spells a scalar, `vector(name,
 * values)` a constant uvec4 (vec4u).
 */
function hashAndSolverLines(constant: (type: 'float' | 'int' | 'uint', name: string, value: string) => string, vector: (name: string, values: string[]) => string): string[] {
  const { counts, words } = packedAlternatives();
  return [
    '// The hash\'s moduli (core/hash.ts P, Q): its period, in blocks, along each axis.',
    constant('float', 'WALL_P', P.toFixed(1)),
    constant('float', 'WALL_Q', Q.toFixed(1)),
    '// Appendix B (core/solver.ts ALTERNATIVES), packed as library/constants.ts packedAlternatives says.',
    constant('uint', 'WALL_ALT_COUNTS', hex(counts)),
    vector('WALL_ALT_LOW', words.slice(0, 4).map(hex)),
    vector('WALL_ALT_HIGH', words.slice(4).map(hex)),
    constant('int', 'WALL_CHECKERBOARD_VERTICAL', String(CHECKERBOARD_VERTICAL)),
  ];
}

/** The surface's named numbers (surface-constants.ts), as `declare` spells a float constant. */
function surfaceLines(declare: (name: string, value: string) => string): string[] {
  return ['// The surface\'s numbers, in cell heights and height units: what each is, library/surface-constants.ts says.', ...Object.entries(SURFACE_CONSTANTS).map(([name, value]) => declare(name, literal(value)))];
}

/** The text of the generated chunk `constants`. */
export function constantsChunk(): string {
  const name = (s: string) => s.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase();
  return [
    '// Generated from the TypeScript (src/library/constants.ts): the one definition of what both languages share.',
    '#ifndef WALL_CONSTANTS_GLSL',
    '#define WALL_CONSTANTS_GLSL',
    '// Dapping kinds (core/dapping.ts): WallTiling.kind and WALL_DAPPING_KIND take these ids.',
    ...DAPPING_KINDS.map((k, id) => `#define WALL_KIND_${name(k)} ${id}`),
    `// The largest maxLine dapped by pairs; WallParams.maxLine ${glslMaxLine(Infinity).toFixed(1)} means no limit.`,
    `#define WALL_PAIRS_MAX_LINE ${PAIRS_MAX_LINE.toFixed(1)}`,
    `#define WALL_NO_LIMIT ${glslMaxLine(Infinity).toFixed(1)}`,
    '// Views (library/views.ts): the mode argument of wallView.',
    ...VIEWS.map((v, id) => `const int WALL_VIEW_${name(v)} = ${id};`),
    ...hashAndSolverLines((type, n, v) => `const ${type} ${n} = ${v};`, (n, v) => `const uvec4 ${n} = uvec4(${v.join(', ')});`),
    ...surfaceLines((n, v) => `const float ${n} = ${v};`),
    ...shadingGlsl(name),
    '#endif',
    '',
  ].join('\n');
}

/** A float32 value as a GLSL literal that parses to exactly the float packShading uploads. */
export function literal(v: number): string {
  const f = Math.fround(v);
  let s = String(f);
  // The shortest decimal that still reads back as the same float32 (at most 9 digits).
  for (let digits = 1; digits <= 9; digits++) {
    const t = String(Number(f.toPrecision(digits)));
    if (Math.fround(Number(t)) === f) {
      s = t;
      break;
    }
  }
  return /[.e]/.test(s) ? s : `${s}.0`;
}

/** One member of WallShading and the uniform slot floats it reads, in packShading's order. */
interface ShadingMember { name: string; floats: 1 | 3 | 16; at: number }

/** WallShading's members with the float index each starts at (SHADING_FIELDS, then SHADING_DERIVED). */
function shadingMembers(): ShadingMember[] {
  let at = 0;
  return [...SHADING_FIELDS, ...SHADING_DERIVED].map((f) => {
    const m = { name: f.name, floats: f.floats, at };
    at += f.floats;
    return m;
  });
}

/** Float k of the slots as `s[k / 4].x` (GLSL and WGSL alike). */
const slot = (k: number) => `s[${k >> 2}].${'xyzw'[k & 3]}`;

/**
 * The shading part of <constants> (core/shading.ts): the feature bits, the struct
 * WallShading with one member per field, its reader from the uniform slots the renderer
 * fills with packShading, and one constructor per preset (wallPresetCastle() ...).
 */
function shadingGlsl(name: (s: string) => string): string[] {
  const members: string[] = [];
  const reads: string[] = [];
  for (const m of shadingMembers()) {
    if (m.floats === 16) {
      members.push(`  vec4 ${m.name}[${PALETTE_MAX}];`);
      for (let e = 0; e < PALETTE_MAX; e++) reads.push(`  h.${m.name}[${e}] = s[${(m.at >> 2) + e}];`);
    } else if (m.floats === 3) {
      members.push(`  vec3 ${m.name};`);
      reads.push(`  h.${m.name} = vec3(${slot(m.at)}, ${slot(m.at + 1)}, ${slot(m.at + 2)});`);
    } else {
      members.push(`  float ${m.name};`);
      reads.push(`  h.${m.name} = ${slot(m.at)};`);
    }
  }
  const preset = ([n, s]: [string, Shading]) => shadingConstructor(presetName(n), s);
  return [
    '// Shading features (core/shading.ts SHADING_FEATURES): bits of WALL_FEATURES; a 0 bit compiles the feature out.',
    ...SHADING_FEATURES.map((f, bit) => `#define WALL_FEATURE_${name(f)} ${1 << bit}`),
    `#define WALL_FEATURES_ALL ${(1 << SHADING_FEATURES.length) - 1}`,
    SHADING_COMMENT[0]!,
    SHADING_COMMENT[1]!,
    `#define WALL_SHADING_SLOTS ${shadingSlots()}`,
    'struct WallShading {',
    ...members,
    '};',
    '// WallShading from the uniform slots the renderer fills (packShading in core/shading.ts).',
    'WallShading wallShadingFromSlots(vec4 s[WALL_SHADING_SLOTS]) {',
    '  WallShading h;',
    ...reads,
    '  return h;',
    '}',
    '// The presets (core/shading.ts presets).',
    ...Object.entries(presets).map(preset),
  ];
}

const SHADING_COMMENT = [
  '// The shading parameters (core/shading.ts SHADING_FIELDS), in cell heights; palette[i] = (rgb, weight);',
  '// then SHADING_DERIVED: light (unit, towards the light), halfway (between it and the viewer), invBevel, invStampSize, meanTone, invFlat.',
];

/** vec4 slots of packShading's output. */
const shadingSlots = () => packShading(presets.castle).length / 4;

/** The constructor name of preset `n`: wallPresetCastle, wallPresetStainedGlass ... */
const presetName = (n: string) => `wallPreset${n[0]!.toUpperCase()}${n.slice(1)}`;

/**
 * The text of the generated WGSL chunk `constants` (stochastic-wall/wgsl): the same
 * definitions as the GLSL's, as typed WGSL constants (kinds and maxLine f32, views i32,
 * feature bits u32), WallShading, wallShadingFromSlots and the presets.
 */
export function constantsWgsl(): string {
  const name = (s: string) => s.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase();
  const members: string[] = [];
  const reads: string[] = [];
  for (const m of shadingMembers()) {
    if (m.floats === 16) {
      members.push(`  ${m.name}: array<vec4f, ${PALETTE_MAX}>,`);
      reads.push(`  h.${m.name} = array<vec4f, ${PALETTE_MAX}>(${Array.from({ length: PALETTE_MAX }, (_, e) => `s[${(m.at >> 2) + e}]`).join(', ')});`);
    } else if (m.floats === 3) {
      members.push(`  ${m.name}: vec3f,`);
      reads.push(`  h.${m.name} = vec3f(${slot(m.at)}, ${slot(m.at + 1)}, ${slot(m.at + 2)});`);
    } else {
      members.push(`  ${m.name}: f32,`);
      reads.push(`  h.${m.name} = ${slot(m.at)};`);
    }
  }
  return [
    '// Generated from the TypeScript (src/library/constants.ts): the one definition of what both languages share.',
    '// Dapping kinds (core/dapping.ts): WallTiling.kind and the override WALL_DAPPING_KIND take these ids.',
    ...DAPPING_KINDS.map((k, id) => `const WALL_KIND_${name(k)}: f32 = ${id}.0;`),
    `// The largest maxLine dapped by pairs; WallParams.maxLine ${glslMaxLine(Infinity).toFixed(1)} means no limit.`,
    `const WALL_PAIRS_MAX_LINE: f32 = ${PAIRS_MAX_LINE.toFixed(1)};`,
    `const WALL_NO_LIMIT: f32 = ${glslMaxLine(Infinity).toFixed(1)};`,
    '// Views (library/views.ts): the mode argument of wallView.',
    ...VIEWS.map((v, id) => `const WALL_VIEW_${name(v)}: i32 = ${id};`),
    ...hashAndSolverLines((_type, n, v) => `const ${n} = ${v};`, (n, v) => `const ${n} = vec4u(${v.join(', ')});`),
    // Abstract floats, as the hand-written constants were: WGSL folds them with the literals they meet.
    ...surfaceLines((n, v) => `const ${n} = ${v};`),
    '// Shading features (core/shading.ts SHADING_FEATURES): bits of the override WALL_FEATURES; a 0 bit folds the feature away.',
    ...SHADING_FEATURES.map((f, bit) => `const WALL_FEATURE_${name(f)}: u32 = ${1 << bit}u;`),
    `const WALL_FEATURES_ALL: u32 = ${(1 << SHADING_FEATURES.length) - 1}u;`,
    SHADING_COMMENT[0]!,
    SHADING_COMMENT[1]!,
    `const WALL_SHADING_SLOTS: u32 = ${shadingSlots()}u;`,
    'struct WallShading {',
    ...members,
    '}',
    '// WallShading from the uniform slots the renderer fills (packShading in core/shading.ts).',
    'fn wallShadingFromSlots(s: array<vec4f, WALL_SHADING_SLOTS>) -> WallShading {',
    '  var h: WallShading;',
    ...reads,
    '  return h;',
    '}',
    '// The presets (core/shading.ts presets).',
    ...Object.entries(presets).map(([n, s]) => shadingConstructorWgsl(presetName(n), s)),
    '',
  ].join('\n');
}

/** A WGSL function `name()` returning `s` as the renderer would upload it: f32 literals (suffix f) that parse to exactly packShading's floats. */
export function shadingConstructorWgsl(name: string, s: Shading): string {
  const v = [...packShading(s)].map((x) => `${literal(x)}f`);
  const vecs = Array.from({ length: v.length / 4 }, (_, j) => `vec4f(${v.slice(4 * j, 4 * j + 4).join(', ')})`);
  return `fn ${name}() -> WallShading {\n  return wallShadingFromSlots(array<vec4f, WALL_SHADING_SLOTS>(\n    ${vecs.join(',\n    ')}));\n}`;
}

/** A GLSL function `name()` returning `s` as the renderer would upload it (the presets' constructors, the playground's ShaderToy snippet). */
export function shadingConstructor(name: string, s: Shading): string {
  const v = [...packShading(s)].map(literal);
  const vecs = Array.from({ length: v.length / 4 }, (_, j) => `vec4(${v.slice(4 * j, 4 * j + 4).join(', ')})`);
  return `WallShading ${name}() {\n  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](\n    ${vecs.join(',\n    ')});\n  return wallShadingFromSlots(s);\n}`;
}

/** GLSL chunks by name from shaders/, with the generated ones added; throws if a file would shadow one. */
export function withGenerated(files: Readonly<Record<string, string>>, how: GeneratedText): Readonly<Record<string, string>> {
  return addConstants(files, 'glsl', how.comments ? constantsChunk() : stripComments(constantsChunk()));
}

/** WGSL chunks by name from shaders/, with the generated <constants> added; throws if a file would shadow it. */
export function withGeneratedWgsl(files: Readonly<Record<string, string>>, how: GeneratedText): Readonly<Record<string, string>> {
  return addConstants(files, 'wgsl', how.comments ? constantsWgsl() : stripComments(constantsWgsl()));
}

/** How the generated <constants> joins the files: with its comments (the commented files of dist/shaders/), or without (the package's strings, as the bundler strips the other chunks'). */
export interface GeneratedText {
  comments: boolean;
}

function addConstants(files: Readonly<Record<string, string>>, language: string, constants: string): Readonly<Record<string, string>> {
  if ('constants' in files) throw new Error(`shaders/constants.${language} would shadow the generated chunk <constants>: remove it`);
  return Object.freeze({ ...files, constants });
}
