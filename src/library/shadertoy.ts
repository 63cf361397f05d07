/**
 * The ShaderToy snippet: shaders/shadertoy.glsl with its includes resolved into one
 * self-contained text, with a `mainImage` using iResolution, iTime and iMouse.
 */
import { resolveIncludes } from './include.js';
import { compiledDefines, compiledFor } from './settings.js';
import { literal, shadingConstructor } from './constants.js';
import { presets, type PresetName, type Shading } from '../core/shading.js';
import type { WallView } from './views.js';
import type { Wall } from '../core/wall.js';
import { constantTable, openingsGlsl, openingsOption } from './openings.js';

/** The snippet built from `chunks` (name to GLSL text, as in shaders/). */
export function buildShaderToy(chunks: Readonly<Record<string, string>>): string {
  const main = chunks.shadertoy;
  if (main === undefined) throw new Error('no shadertoy chunk in shaders/');
  return resolveIncludes(main, chunks, new Set(), 'shadertoy');
}

/**
 * The GLSL library alone, includes resolved, to paste in front of your own `main`:
 * WallParams, wallTile, wallBrick, wallBrickAt, the shading and the views.
 */
export function buildLibrary(chunks: Readonly<Record<string, string>>): string {
  return `// stochastic-wall: GLSL ES 3.00 library of procedural Wang-tile walls (Derouet-Jourdan, Salvati, Jonchier 2017)\n${resolveIncludes('#include <shading>', chunks, new Set(), 'library')}`;
}

/** What a ShaderToy snippet shows: the wall, its look and where its centre is. */
export interface ShaderToySettings {
  seed: number;
  colors: number;
  maxLine: number;
  view: WallView;
  samples: number;
  /** The look filtered over each pixel (WALL_ANTIALIAS); default true. */
  antialias?: boolean | undefined;
  /** The look; `preset` names it when it is that preset unchanged. */
  shading: Shading;
  preset?: PresetName | undefined;
  /** The cell coordinates at the centre and the pixels per cell height. */
  x: number;
  y: number;
  scale: number;
  /** The wall laid around openings (createWall's, of this seed, colors and maxLine), written in as a constant array; null or left out: none. */
  openings?: Wall | null | undefined;
  /** What a hole shows, [r, g, b] in [0, 1]; default black. */
  holeColor?: readonly [number, number, number] | undefined;
}

/** The line of shaders/shadertoy.glsl the openings' table goes before. */
const LIBRARY_LINE = '#include <shading>';

/** The openings' table of `o.openings` as GLSL constants (openingsGlsl), for a snippet that binds no texture; empty without openings. */
function tableConstants(o: ShaderToySettings): string {
  const laid = openingsOption(o.openings, null, o, null, 'the ShaderToy snippet');
  const table = constantTable(laid?.table ?? null, 'the ShaderToy snippet');
  return table ? `// The openings this wall is laid around (docs/OPENINGS.md), as stochastic-wall's table: ${table.texels} texels.\n${openingsGlsl(table)}` : '';
}

/**
 * The ShaderToy snippet showing `o` (the playground's "copy for ShaderToy"): its
 * #defines set, and a look that is no preset written as its own constructor, in the
 * float32 values the renderer uploads.
 */
export function shaderToySnippet(chunks: Readonly<Record<string, string>>, o: ShaderToySettings): string {
  const set = (text: string, name: string, value: string) => {
    const re = new RegExp(`^#define ${name} .*?(?= //|$)`, 'm');
    if (!re.test(text)) throw new Error(`the ShaderToy snippet has no #define ${name}`);
    return text.replace(re, `#define ${name} ${value}`);
  };
  const preset = o.preset !== undefined && presets[o.preset] === o.shading ? o.preset : undefined;
  const ctor = preset ? `wallPreset${preset[0]!.toUpperCase()}${preset.slice(1)}` : 'wallShadingCustom';
  const cx = Math.floor(o.x), cy = Math.floor(o.y);
  const main = chunks.shadertoy;
  if (main !== undefined && !main.includes(LIBRARY_LINE)) throw new Error(`the ShaderToy snippet has no ${LIBRARY_LINE}`);
  let text = buildShaderToy({ ...chunks, ...(main === undefined ? {} : { shadertoy: main.replace(LIBRARY_LINE, `${tableConstants(o)}\n${LIBRARY_LINE}`) }) });
  text = set(text, 'WALL_VIEW', `WALL_VIEW_${o.view.toUpperCase()}`);
  text = set(text, 'WALL_PRESET', ctor);
  text = set(text, 'WALL_SEED', literal(o.seed));
  text = set(text, 'WALL_COLORS', literal(o.colors));
  text = set(text, 'WALL_MAX_LINE', o.maxLine === Infinity ? 'WALL_NO_LIMIT' : literal(o.maxLine));
  text = set(text, 'WALL_PIXELS_PER_CELL', literal(o.scale));
  text = set(text, 'WALL_CELL', `vec2(${literal(cx)}, ${literal(cy)})`);
  text = set(text, 'WALL_IN_CELL', `vec2(${literal(o.x - cx)}, ${literal(o.y - cy)})`);
  // The library's own reading of samples and antialias (settings.ts); the dapping kind and
  // the features are left to the snippet's defaults, so that its #defines can change them.
  const defines = compiledDefines(compiledFor({ maxLine: o.maxLine, shading: o.shading, antialias: o.antialias !== false, samples: o.samples }));
  text = set(text, 'WALL_SAMPLES', String(defines.WALL_SAMPLES));
  text = set(text, 'WALL_ANTIALIAS', String(defines.WALL_ANTIALIAS));
  if (o.holeColor) text = set(text, 'WALL_HOLE_COLOR', `vec3(${o.holeColor.map(literal).join(', ')})`);
  if (!preset) {
    const at = text.indexOf('\nvoid mainImage');
    if (at < 0) throw new Error('the ShaderToy snippet has no mainImage');
    text = `${text.slice(0, at)}\n// This wall's look (stochastic-wall playground).\n${shadingConstructor(ctor, o.shading)}\n${text.slice(at)}`;
  }
  return text;
}
