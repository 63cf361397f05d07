/**
 * The numbers of the surface (shaders/surface.glsl and its WGSL twin; docs/SHADING.md),
 * named once here and generated into <constants> for both languages (constants.ts), so
 * that the twins cannot drift apart. Lengths are in cell heights, heights in the
 * relief's units (a stone's top about 0.85), unless a comment says otherwise.
 */

/** One named number of the surface: its GLSL and WGSL name, its value, and what it is. */
export interface SurfaceConstant {
  readonly name: string;
  readonly value: number;
  readonly doc: string;
}

/** The grain's first lattice, in steps per cell height: a power of two, so that its octaves stay exact. */
const GRAIN_FREQ = 16;

const constant = (name: string, value: number, doc: string): SurfaceConstant => Object.freeze({ name, value, doc });

/** The surface's named numbers, in the order <constants> declares them. */
export const SURFACE_CONSTANTS: readonly SurfaceConstant[] = /* @__PURE__ */ Object.freeze([
  constant('WALL_PERM', 289, 'the value-noise lattice is the permutation polynomial (34 x + 1) x mod WALL_PERM: exact in float32 for x < 2 WALL_PERM (docs/PRECISION.md)'),
  constant('WALL_RELIEF_SLOPE', 0.1, 'the normal is normalize(-WALL_RELIEF_SLOPE x relief x the height gradient, 1)'),
  constant('WALL_TILT_RISE', 0.08, "a stone's rise or fall per unit of tilt"),
  constant('WALL_TILT_LEAN', 0.2, "a stone's lean per unit of tilt, over its smaller side"),
  constant('WALL_MORTAR_NOISE_FREQ', 3, 'lattice steps per cell height of the noise that varies the gap'),
  constant('WALL_CHIP_GAP', 0.04, 'how far a chip widens the gap'),
  constant('WALL_CHIP_REACH', 0.12, "how far in from the stone's edge a chip breaks its top off"),
  constant('WALL_CHIP_DEPTH', 0.22, 'how deep a chip breaks the top off'),
  constant('WALL_CHIP_WALL', 0.015, "the width of the chip's steep flank (a sharp broken edge, not a melted one)"),
  constant('WALL_CHIP_FREQ', 7, "lattice steps per cell height of the chips' coarse octave"),
  constant('WALL_CHIP_FINE_FREQ', 19, "lattice steps per cell height of the chips' fine octave"),
  constant('WALL_CHIP_FINE', 0.35, "the chips' fine octave's amplitude"),
  constant('WALL_CHIP_FINE_SLOPE', 0.35 * 19, "the chips' fine octave's slope scale: WALL_CHIP_FINE x WALL_CHIP_FINE_FREQ"),
  constant('WALL_CHIP_LEVEL', 0.62, 'the noise level at the middle of the bite'),
  constant('WALL_CHIP_SOFTNESS', 0.12, "the width, in noise units, of the bite's smoothstep"),
  constant('WALL_CHIP_MEAN', 0.25, 'the mean bite over the noise (by simulation; docs/SHADING.md): what a far wall keeps'),
  constant('WALL_NOISE_SLOPE', 0.6, "the value noise's mean slope per lattice step"),
  constant('WALL_STAMP_RELIEF', 0.12, "a dab's height at stamps 1"),
  constant('WALL_STAMP_SHADE', 0.22, "a dab's albedo factor at stamps 1"),
  constant('WALL_STAMP_ELONGATION', 2, "a dab's length over its width"),
  constant('WALL_STAMP_SIZE_MIN', 0.6, "a dab's smallest size, in units of stampSize"),
  constant('WALL_STAMP_SIZE_RANGE', 0.8, "how much larger a dab may be, in units of stampSize"),
  constant('WALL_GRAIN_OCTAVES', 5, "the fine grain's octaves, each half as strong in height as the one before (so each adds the same slope)"),
  constant('WALL_GRAIN_FREQ', GRAIN_FREQ, "lattice steps per cell height of the grain's first octave (the last: WALL_GRAIN_FREQ x 2^(octaves - 1), about 1/200 of a cell)"),
  constant('WALL_GRAIN_FREQ_LOG2', Math.log2(GRAIN_FREQ), 'log2 of WALL_GRAIN_FREQ: the first octave\'s lattice is 2^-WALL_GRAIN_FREQ_LOG2 cell heights'),
  constant('WALL_GRAIN_SEED_STEP', 61, "the offset of each octave's lattice"),
  constant('WALL_GRAIN_RELIEF', 0.05, "the first octave's height at grain 1"),
  constant('WALL_GRAIN_SHADE', 0.3, "the first octave's albedo factor at grain 1"),
  constant('WALL_GRAIN_MORTAR', 0.4, "each octave's mortar albedo factor at grain 1"),
  constant('WALL_GRAIN_MORTAR_SECOND', 1.2, "the second octave's mortar albedo factor at grain 1 (the mortar's own texture)"),
  constant('WALL_SCRATCH_LENGTH_MIN', 0.12, "a scratch's smallest half length, over the stone's smaller side"),
  constant('WALL_SCRATCH_LENGTH_RANGE', 0.3, 'how much longer a half length may be, over the smaller side'),
  constant('WALL_SCRATCH_BEND', 0.3, 'the largest bend of a scratch (a parabola along it), over its half length'),
  constant('WALL_SCRATCH_WIDTH_MIN', 0.004, "a scratch's smallest half width"),
  constant('WALL_SCRATCH_WIDTH_RANGE', 0.005, 'how much wider a half width may be'),
]);
