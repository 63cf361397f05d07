// stochastic-wall/wgsl: the WGSL library as strings (src/library/wgsl.ts builds them from
// shaders/*.wgsl, the twins of the GLSL chunks; docs/WGSL.md). The commented files are
// stochastic-wall/shaders/*.wgsl.

// The whole library, its chunks by name, and its overrides fixed for a host without pipeline constants
export { library, chunks, constants, withConstants, withOpenings, withTileable } from './library/wgsl.js';
// Each chunk by name
export { brick, colour, dapping, hash, params, shading, solver, surface, tiling } from './library/wgsl.js';
