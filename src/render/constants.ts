/**
 * What the GLSL shares with the TypeScript, written once: the view ids (views.ts), the
 * dapping kinds and their maxLine threshold (core/dapping.ts), and how maxLine reaches
 * the shader. The `constants` chunk is generated from these definitions, never kept in
 * step by hand; every GLSL chunk that needs one of them includes <constants>.
 */
import { DAPPING_KINDS, PAIRS_MAX_LINE } from '../core/dapping.js';
import { PALETTE_MAX, presets, SHADING_DERIVED, SHADING_FEATURES, SHADING_FIELDS, packShading, type Shading } from '../core/shading.js';
import { VIEWS } from './views.js';

/** maxLine as WallParams.maxLine holds it: 0.0 stands for Infinity (no limit). */
export function glslMaxLine(maxLine: number): number {
  return maxLine === Infinity ? 0 : maxLine;
}

/** The text of the generated chunk `constants`. */
export function constantsChunk(): string {
  const name = (s: string) => s.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase();
  return [
    '// Generated from the TypeScript (src/render/constants.ts): the one definition of what both languages share.',
    '#ifndef WALL_CONSTANTS_GLSL',
    '#define WALL_CONSTANTS_GLSL',
    '// Dapping kinds (core/dapping.ts): WallTiling.kind and WALL_DAPPING_KIND take these ids.',
    ...DAPPING_KINDS.map((k, id) => `#define WALL_KIND_${name(k)} ${id}`),
    `// The largest maxLine dapped by pairs; WallParams.maxLine ${glslMaxLine(Infinity).toFixed(1)} means no limit.`,
    `#define WALL_PAIRS_MAX_LINE ${PAIRS_MAX_LINE.toFixed(1)}`,
    `#define WALL_NO_LIMIT ${glslMaxLine(Infinity).toFixed(1)}`,
    '// Views (render/views.ts): the mode argument of wallView.',
    ...VIEWS.map((v, id) => `const int WALL_VIEW_${name(v)} = ${id};`),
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

/**
 * The shading part of <constants> (core/shading.ts): the feature bits, the struct
 * WallShading with one member per field, its reader from the uniform slots the renderer
 * fills with packShading, and one constructor per preset (wallPresetCastle() ...).
 */
function shadingGlsl(name: (s: string) => string): string[] {
  const slots = packShading(presets.castle).length / 4;
  const at = (k: number) => `s[${k >> 2}].${'xyzw'[k & 3]}`;
  const members: string[] = [];
  const reads: string[] = [];
  let k = 0;
  for (const f of [...SHADING_FIELDS, ...SHADING_DERIVED]) {
    if (f.floats === 16) {
      members.push(`  vec4 ${f.name}[${PALETTE_MAX}];`);
      for (let e = 0; e < PALETTE_MAX; e++, k += 4) reads.push(`  h.${f.name}[${e}] = s[${k >> 2}];`);
    } else if (f.floats === 3) {
      members.push(`  vec3 ${f.name};`);
      reads.push(`  h.${f.name} = vec3(${at(k)}, ${at(k + 1)}, ${at(k + 2)});`);
      k += 3;
    } else {
      members.push(`  float ${f.name};`);
      reads.push(`  h.${f.name} = ${at(k)};`);
      k += 1;
    }
  }
  const preset = ([n, s]: [string, Shading]) => shadingConstructor(`wallPreset${n[0]!.toUpperCase()}${n.slice(1)}`, s);
  return [
    '// Shading features (core/shading.ts SHADING_FEATURES): bits of WALL_FEATURES; a 0 bit compiles the feature out.',
    ...SHADING_FEATURES.map((f, bit) => `#define WALL_FEATURE_${name(f)} ${1 << bit}`),
    `#define WALL_FEATURES_ALL ${(1 << SHADING_FEATURES.length) - 1}`,
    '// The shading parameters (core/shading.ts SHADING_FIELDS), in cell heights; palette[i] = (rgb, weight);',
    '// then SHADING_DERIVED: light (unit, towards the light), halfway (between it and the viewer), invBevel, invStampSize, meanTone, invFlat.',
    `#define WALL_SHADING_SLOTS ${slots}`,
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

/** A GLSL function `name()` returning `s` as the renderer would upload it (the presets' constructors, the playground's ShaderToy snippet). */
export function shadingConstructor(name: string, s: Shading): string {
  const v = [...packShading(s)].map(literal);
  const vecs = Array.from({ length: v.length / 4 }, (_, j) => `vec4(${v.slice(4 * j, 4 * j + 4).join(', ')})`);
  return `WallShading ${name}() {\n  vec4 s[WALL_SHADING_SLOTS] = vec4[WALL_SHADING_SLOTS](\n    ${vecs.join(',\n    ')});\n  return wallShadingFromSlots(s);\n}`;
}

/** GLSL chunks by name from shaders/, with the generated ones added; throws if a file would shadow one. */
export function withGenerated(files: Readonly<Record<string, string>>): Readonly<Record<string, string>> {
  if ('constants' in files) throw new Error('shaders/constants.glsl would shadow the generated chunk <constants>: remove it');
  return Object.freeze({ ...files, constants: constantsChunk() });
}
