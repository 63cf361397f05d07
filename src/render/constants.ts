/**
 * What the GLSL shares with the TypeScript, written once: the view ids (views.ts), the
 * dapping kinds and their maxLine threshold (core/dapping.ts), and how maxLine reaches
 * the shader. The `constants` chunk is generated from these definitions, never kept in
 * step by hand; every GLSL chunk that needs one of them includes <constants>.
 */
import { DAPPING_KINDS, PAIRS_MAX_LINE } from '../core/dapping.js';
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
    '#endif',
    '',
  ].join('\n');
}

/** GLSL chunks by name from shaders/, with the generated ones added; throws if a file would shadow one. */
export function withGenerated(files: Readonly<Record<string, string>>): Readonly<Record<string, string>> {
  if ('constants' in files) throw new Error('shaders/constants.glsl would shadow the generated chunk <constants>: remove it');
  return { ...files, constants: constantsChunk() };
}
