// stochastic-wall/internals: the building blocks the GLSL twins are tested against.
// Not API: these may change in any release.

// The exact float hash (docs/PRECISION.md).
export { hash, hashNext, hashKey, unitFloat, P, Q, MAX_SEED } from './core/hash.js';
// The tiling: block solves, dapping, the 2 x 2 solver's alternatives, the slot layout.
export { solveBlock, type TilingParams } from './core/tiling.js';
export { dappingFor, dappingKind, DAPPING_KINDS, PAIRS_MAX_LINE, type Dapping } from './core/dapping.js';
export { ALTERNATIVES } from './core/solver.js';
export { BLOCK_SLOTS, hSlot, vSlot } from './core/slots.js';
