/**
 * The numbers of the surface (shaders/surface.glsl and its WGSL twin; docs/SHADING.md),
 * named once here and generated into <constants> for both languages (constants.ts), so
 * that the twins cannot drift apart. What each one is, is said here only: the shipped
 * strings carry no comments. Lengths are in cell heights, heights in the
 * relief's units (a stone's top about 0.85), unless a comment says otherwise.
 */

/** The grain's first lattice, in steps per cell height: a power of two, so that its octaves stay exact. */
const GRAIN_FREQ = 16;
/** The chips' numbers that others are made from (WALL_CHIP_FINE_SLOPE, WALL_CHIP_SCAR_SWEEP), so that a change to one moves those too. */
const CHIP_REACH = 0.12, CHIP_TAPER = 0.45, CHIP_SCAR_SOFT = 0.04, CHIP_FREQ = 7, CHIP_FINE_FREQ = 19, CHIP_FINE = 0.35, NOISE_SLOPE = 0.6;

/** The surface's named numbers, by their GLSL and WGSL name, in the order <constants> declares them. */
export const SURFACE_CONSTANTS: Readonly<Record<string, number>> = /* @__PURE__ */ Object.freeze({
  /** The value-noise lattice is the permutation polynomial (34 x + 1) x mod WALL_PERM: exact in float32 for x < 2 WALL_PERM (docs/PRECISION.md). */
  WALL_PERM: 289,
  /** The normal is normalize(-WALL_RELIEF_SLOPE x relief x the height gradient, 1). */
  WALL_RELIEF_SLOPE: 0.1,
  /** Parallax: how many times the step where the view ray crosses the shape is halved before the crossing is interpolated (a stone's side is a cliff, which interpolation alone would put anywhere in the step). */
  WALL_PARALLAX_HALVINGS: 5,
  /** A stone's rise or fall per unit of tilt. */
  WALL_TILT_RISE: 0.08,
  /** A stone's lean per unit of tilt, over its smaller side. */
  WALL_TILT_LEAN: 0.2,
  /** Lattice steps per cell height of the noise that varies the gap. */
  WALL_MORTAR_NOISE_FREQ: 3,
  /** How far a chip widens the gap. */
  WALL_CHIP_GAP: 0.04,
  /** How far in from the stone's edge a chip breaks its top off. */
  WALL_CHIP_REACH: CHIP_REACH,
  /** How deep a chip breaks the top off. */
  WALL_CHIP_DEPTH: 0.22,
  /** How far the chips' noise must rise above its level, per WALL_CHIP_REACH into the stone, for the scar to reach there: its flank is the noise's contour. */
  WALL_CHIP_TAPER: CHIP_TAPER,
  /** The width, in noise units, of the scar flank's smoothstep. */
  WALL_CHIP_SCAR_SOFT: CHIP_SCAR_SOFT,
  /** How fast the scar's flank variable sweeps per cell height, at the noise's mean slope (both octaves) and the taper: what a footprint filters it over, a constant over the brick. */
  WALL_CHIP_SCAR_SWEEP: (NOISE_SLOPE * (CHIP_FREQ + CHIP_FINE * CHIP_FINE_FREQ) + CHIP_TAPER / CHIP_REACH) / CHIP_SCAR_SOFT,
  /** How much a chip's scar rises over WALL_CHIP_REACH into the stone, over its depth: a conchoidal break is a shallow bowl, deepest where the flake left. */
  WALL_CHIP_SHELL: 0.6,
  /** The ripples of a chip's scar per WALL_CHIP_REACH, along its flank (a conchoidal break's). */
  WALL_CHIP_RIPPLES: 3,
  /** The ripples' height, over the scar's depth. */
  WALL_CHIP_RIPPLE: 0.15,
  /** The width of the chip's steep flank (a sharp broken edge, not a melted one). */
  WALL_CHIP_WALL: 0.015,
  /** Lattice steps per cell height of the chips' coarse octave. */
  WALL_CHIP_FREQ: CHIP_FREQ,
  /** Lattice steps per cell height of the chips' fine octave. */
  WALL_CHIP_FINE_FREQ: CHIP_FINE_FREQ,
  /** The chips' fine octave's amplitude. */
  WALL_CHIP_FINE: CHIP_FINE,
  /** The chips' fine octave's slope scale: WALL_CHIP_FINE x WALL_CHIP_FINE_FREQ. */
  WALL_CHIP_FINE_SLOPE: CHIP_FINE * CHIP_FINE_FREQ,
  /** The noise level at the middle of the bite. */
  WALL_CHIP_LEVEL: 0.62,
  /** The width, in noise units, of the bite's smoothstep. */
  WALL_CHIP_SOFTNESS: 0.12,
  /** The mean bite over the noise (by simulation; docs/SHADING.md): what a far wall keeps. */
  WALL_CHIP_MEAN: 0.25,
  /** The value noise's mean slope per lattice step. */
  WALL_NOISE_SLOPE: NOISE_SLOPE,
  /** A dab's height at stamps 1. */
  WALL_STAMP_RELIEF: 0.12,
  /** A dab's albedo factor at stamps 1. */
  WALL_STAMP_SHADE: 0.22,
  /** A dab's length over its width. */
  WALL_STAMP_ELONGATION: 2,
  /** A dab's smallest size, in units of stampSize. */
  WALL_STAMP_SIZE_MIN: 0.6,
  /** How much larger a dab may be, in units of stampSize. */
  WALL_STAMP_SIZE_RANGE: 0.8,
  /** The fine grain's octaves, each half as strong in height as the one before (so each adds the same slope). */
  WALL_GRAIN_OCTAVES: 5,
  /** Lattice steps per cell height of the grain's first octave (the last: WALL_GRAIN_FREQ x 2^(octaves - 1), about 1/200 of a cell). */
  WALL_GRAIN_FREQ: GRAIN_FREQ,
  /** Log2 of WALL_GRAIN_FREQ: the first octave's lattice is 2^-WALL_GRAIN_FREQ_LOG2 cell heights. */
  WALL_GRAIN_FREQ_LOG2: Math.log2(GRAIN_FREQ),
  /** The offset of each octave's lattice. */
  WALL_GRAIN_SEED_STEP: 61,
  /** The first octave's height at grain 1. */
  WALL_GRAIN_RELIEF: 0.05,
  /** The first octave's albedo factor at grain 1. */
  WALL_GRAIN_SHADE: 0.3,
  /** Each octave's mortar albedo factor at grain 1. */
  WALL_GRAIN_MORTAR: 0.4,
  /** The second octave's mortar albedo factor at grain 1 (the mortar's own texture). */
  WALL_GRAIN_MORTAR_SECOND: 1.2,
  /** A scratch's smallest half length, over the stone's smaller side. */
  WALL_SCRATCH_LENGTH_MIN: 0.12,
  /** How much longer a half length may be, over the smaller side. */
  WALL_SCRATCH_LENGTH_RANGE: 0.3,
  /** The largest bend of a scratch (a parabola along it), over its half length. */
  WALL_SCRATCH_BEND: 0.3,
  /** A scratch's smallest half width. */
  WALL_SCRATCH_WIDTH_MIN: 0.004,
  /** How much wider a half width may be. */
  WALL_SCRATCH_WIDTH_RANGE: 0.005,
  /** A scratch's depth where it covers the footprint: a groove up close. */
  WALL_SCRATCH_DEPTH: 0.03,
});
