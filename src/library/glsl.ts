// stochastic-wall/glsl: the GLSL ES 3.00 library as strings, built from shaders/ (the one
// source: a bundler inlines the files, without their comments, and nothing is copied by
// hand) and from the chunk <constants>, generated from the TypeScript definitions it
// shares with the core. The commented files are stochastic-wall/shaders/*.glsl.
import brickText from '../../shaders/brick.glsl?raw';
import colourText from '../../shaders/colour.glsl?raw';
import dappingText from '../../shaders/dapping.glsl?raw';
import hashText from '../../shaders/hash.glsl?raw';
import paramsText from '../../shaders/params.glsl?raw';
import shadertoyText from '../../shaders/shadertoy.glsl?raw';
import shadingText from '../../shaders/shading.glsl?raw';
import solverText from '../../shaders/solver.glsl?raw';
import surfaceText from '../../shaders/surface.glsl?raw';
import tilingText from '../../shaders/tiling.glsl?raw';
import viewText from '../../shaders/view.glsl?raw';
import { withGenerated } from './constants.js';
import { buildLibrary } from './shadertoy.js';

const LIBRARY = { brick: brickText, colour: colourText, dapping: dappingText, hash: hashText, params: paramsText, shading: shadingText, solver: solverText, surface: surfaceText, tiling: tilingText, view: viewText };

/** The chunks a program of the library includes (all but the ShaderToy main), by name, the generated <constants> included. */
export const libraryChunks: Readonly<Record<string, string>> = /* @__PURE__ */ withGenerated(LIBRARY, { comments: false });

/** Every chunk by name (`#include <name>`), the generated <constants> and the ShaderToy main included. */
export const chunks: Readonly<Record<string, string>> = /* @__PURE__ */ withGenerated({ ...LIBRARY, shadertoy: shadertoyText }, { comments: false });

/** The whole library, includes resolved: WallParams, wallTile, wallBrick, wallBrickAt, WallShading and the presets, the surface, the views and wallPixel, to paste in front of a `main`. */
export const library: string = /* @__PURE__ */ buildLibrary(libraryChunks);

/** The generated chunk <constants>: view ids, dapping kinds, WALL_NO_LIMIT, WallShading, its layout and the presets. */
export const constants: string = libraryChunks.constants!;
/** The chunk <brick> (shaders/brick.glsl). */
export const brick: string = brickText;
/** The chunk <colour> (shaders/colour.glsl). */
export const colour: string = colourText;
/** The chunk <dapping> (shaders/dapping.glsl). */
export const dapping: string = dappingText;
/** The chunk <hash> (shaders/hash.glsl). */
export const hash: string = hashText;
/** The chunk <params> (shaders/params.glsl). */
export const params: string = paramsText;
/** The chunk <shadertoy> (shaders/shadertoy.glsl). */
export const shadertoy: string = shadertoyText;
/** The chunk <shading> (shaders/shading.glsl). */
export const shading: string = shadingText;
/** The chunk <solver> (shaders/solver.glsl). */
export const solver: string = solverText;
/** The chunk <surface> (shaders/surface.glsl). */
export const surface: string = surfaceText;
/** The chunk <tiling> (shaders/tiling.glsl). */
export const tiling: string = tilingText;
/** The chunk <view> (shaders/view.glsl). */
export const view: string = viewText;
