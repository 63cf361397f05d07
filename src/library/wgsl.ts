// stochastic-wall/wgsl: the WGSL library as strings, built from shaders/*.wgsl (the WGSL
// twins of the GLSL chunks: the same functions, names and steps; docs/WGSL.md) and from
// the chunk <constants>, generated from the TypeScript definitions both languages share.
// The commented files are stochastic-wall/shaders/*.wgsl.
import brickText from '../../shaders/brick.wgsl?raw';
import colourText from '../../shaders/colour.wgsl?raw';
import dappingText from '../../shaders/dapping.wgsl?raw';
import hashText from '../../shaders/hash.wgsl?raw';
import paramsText from '../../shaders/params.wgsl?raw';
import shadingText from '../../shaders/shading.wgsl?raw';
import solverText from '../../shaders/solver.wgsl?raw';
import surfaceText from '../../shaders/surface.wgsl?raw';
import tilingText from '../../shaders/tiling.wgsl?raw';
import { withGeneratedWgsl } from './constants.js';
import { buildWgslLibrary, fixOverrides } from './include.js';

/** Every WGSL chunk by name (`#include <name>` in the raw files), the generated <constants> included. */
export const chunks: Readonly<Record<string, string>> = /* @__PURE__ */ withGeneratedWgsl({ brick: brickText, colour: colourText, dapping: dappingText, hash: hashText, params: paramsText, shading: shadingText, solver: solverText, surface: surfaceText, tiling: tilingText }, { comments: false });

/** The whole WGSL library, self-contained (no includes, no entry point, no bindings): WallParams, wallTile, wallBrick, wallBrickAt, WallShading and the presets, the surface, wallLit, the views, wallPixel and wallSurfaceOver; paste it in front of your own module. */
export const library: string = /* @__PURE__ */ buildWgslLibrary(chunks);

/**
 * WGSL text (the library) with some of its overrides (WALL_DAPPING_KIND, WALL_FEATURES,
 * WALL_ANTIALIAS, WALL_ANISOTROPY, WALL_STAMPS, WALL_SCRATCHES) fixed as constants, for a
 * host that sets no pipeline constants; throws naming an unknown override or a bad value.
 */
export const withConstants: (wgsl: string, values: Readonly<Record<string, number | boolean>>) => string = fixOverrides;

/** The generated chunk <constants>: view ids, dapping kinds, WALL_NO_LIMIT, WallShading, its layout and the presets. */
export const constants: string = chunks.constants!;
/** The chunk <brick> (shaders/brick.wgsl). */
export const brick: string = brickText;
/** The chunk <colour> (shaders/colour.wgsl). */
export const colour: string = colourText;
/** The chunk <dapping> (shaders/dapping.wgsl). */
export const dapping: string = dappingText;
/** The chunk <hash> (shaders/hash.wgsl). */
export const hash: string = hashText;
/** The chunk <params> (shaders/params.wgsl). */
export const params: string = paramsText;
/** The chunk <shading> (shaders/shading.wgsl). */
export const shading: string = shadingText;
/** The chunk <solver> (shaders/solver.wgsl). */
export const solver: string = solverText;
/** The chunk <surface> (shaders/surface.wgsl). */
export const surface: string = surfaceText;
/** The chunk <tiling> (shaders/tiling.wgsl). */
export const tiling: string = tilingText;
