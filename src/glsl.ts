// stochastic-wall/glsl: the GLSL ES 3.00 library as strings (src/library/glsl.ts builds
// them from shaders/). The commented files are stochastic-wall/shaders/*.glsl.

// The whole library and its chunks by name
export { library, chunks, libraryChunks, constants } from './library/glsl.js';
// Each chunk by name
export { brick, colour, dapping, hash, params, shadertoy, shading, solver, surface, tiling, view } from './library/glsl.js';
