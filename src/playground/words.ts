/**
 * The playground's controls in an artist's words (docs/PLAYGROUND.md): a label, and a
 * tooltip saying what the control does and in what unit, ending with the API name, so that
 * the URL, the snippets and the docs can be read against the panel. No label shows an API
 * name or one of the paper's symbols; one word keeps one meaning across the panel.
 */
import type { ShadingField } from '../core/shading.js';

/** What a control is called and what it does. */
export interface Words {
  label: string;
  tip: string;
}

type Named = 'seed' | 'colors' | 'maxLine' | 'view' | 'samples' | 'antialias' | 'tileable' | 'x' | 'y' | 'scale' | 'preset';

/** Every control of the panel by its API name (palette rows are numbered: see paletteWords). */
export const WORDS: Readonly<Record<Named | Exclude<ShadingField, 'palette'>, Words>> = {
  seed: { label: 'pattern', tip: 'which wall of the infinitely many: an integer in [0, 1048576]; the dice picks one at random' },
  colors: { label: 'brick-size variety', tip: 'how many kinds of edge the tiles the wall is built from have (the paper\'s edge "colours"): more gives more sizes of brick; a whole number from 3 to 64' },
  maxLine: { label: 'longest straight joint', tip: 'the longest a joint may run straight, in cells (1 to 16), or off for no limit' },
  view: { label: 'show', tip: 'the lit wall, one of its maps (albedo, height, normal, roughness), or a debug view of the tiling' },
  samples: { label: 'smoothing', tip: 'samples per pixel: more smooths the edges and costs time; an integer in [1, 32]' },
  antialias: { label: 'filtering', tip: 'on: each pixel shows the mean of the wall it covers (no sparkle far away); off: one point per sample, to compare' },
  tileable: { label: 'repeat every', tip: 'a period in cells, W x H (even sides, 4 to 4096), for a texture that tiles with no seam; empty for the endless wall' },
  x: { label: 'centre x', tip: 'the cell at the middle of the view, across; |x| < 2^23 cells' },
  y: { label: 'centre y', tip: 'the cell at the middle of the view, up; |y| < 2^23 cells' },
  scale: { label: 'zoom', tip: 'screen pixels per cell, 1 to 1024 (the wheel and a pinch zoom too)' },
  preset: { label: 'style', tip: 'a look to start from; the sliders below change it field by field' },
  aspect: { label: 'cell width', tip: "a cell's width over its height, 0.25 to 4: stretches every brick sideways" },
  jitter: { label: 'tone variety', tip: "each stone's brightness varied by up to ±40 % at 1; 0 to 1" },
  gradient: { label: 'shading to the sides', tip: "each stone's tone falling off from its middle to its sides; 0 to 1" },
  mortarWidth: { label: 'joint width', tip: 'the gap between two stones, in cells (0 to 0.5); each stone gives half of it' },
  mortarNoise: { label: 'joint wobble', tip: 'how much the gap varies along an edge; 0 to 1' },
  mortarColor: { label: 'joint colour', tip: 'the colour of the mortar' },
  mortarGlow: { label: 'joint glow', tip: 'light given off by the gap in its colour, brightest in its middle (lava); 0 to 8' },
  cornerRadius: { label: 'corner rounding', tip: "the stones' corner radius, in cells (0 to 0.5, at most half a stone's short side)" },
  bevel: { label: 'edge slope', tip: 'width of the sloped rim from the gap to the top of the stone, in cells (0.005 to 0.5)' },
  chips: { label: 'chipped edges', tip: 'bites out of the stones\' edges, up to 0.12 cells deep; 0 to 1' },
  highlight: { label: 'edge highlight', tip: 'a painted light rim along the edges; 0 to 1' },
  scratches: { label: 'scratches', tip: 'light strokes running in from the sides; 0 to 1 (how many)' },
  stamps: { label: 'blotches', tip: 'soft dabs on each stone, lighter or darker, raised or sunk; 0 to 1' },
  stampSize: { label: 'blotch size', tip: 'the dabs\' size, in cells (0.05 to 1)' },
  grain: { label: 'grain', tip: 'fine noise in the surface and its colour; 0 to 1' },
  tilt: { label: 'stone tilt', tip: 'how far each stone sits up or down and leans its own way; 0 to 1' },
  relief: { label: 'depth', tip: 'how steep the relief looks to the light; 0 (flat) to 4' },
  roughness: { label: 'roughness', tip: 'how matte the stone is: 0 polished, 1 matte (the mortar is always matte)' },
  glass: { label: 'glow of the stones', tip: 'light given off by the stones in their own colour (stained glass); 0 to 4' },
  lightAzimuth: { label: 'light direction', tip: 'where the light comes from, in degrees (-180 to 180): 0 from the right, 90 from above' },
  lightElevation: { label: 'light height', tip: 'the light\'s height above the wall, in degrees: 0 grazing, 90 straight on' },
};

/** The words of palette entry k (1-based): its colour and its share. */
export function paletteWords(k: number, part: 'color' | 'weight'): Words {
  return part === 'color'
    ? { label: `stone colour ${k}`, tip: `the colour of stone tone ${k}` }
    : { label: `share of colour ${k}`, tip: `how often tone ${k} is picked against the others' shares, 0.1 to 10` };
}

/** A style's name in words ("stained glass" for the preset stainedGlass). */
export const presetWords = (name: string): string => name.replace(/[A-Z]/g, (c) => ` ${c.toLowerCase()}`);

/** What each view of the list is called (its API name is the option's value). */
export const VIEW_WORDS: Readonly<Record<string, string>> = {
  shaded: 'shaded',
  albedo: 'albedo (colour, no light)',
  height: 'height',
  normal: 'normal map',
  roughness: 'roughness',
  orientation: 'tiles standing or lying',
  structure: 'tile edges',
  bricks: 'each stone a colour',
  uv: 'position in each stone',
  distance: 'distance to the edge',
};

/** The words of each choice of a list, by its value (the API's), where they differ from it. */
export const CHOICE_WORDS: Readonly<Record<string, Readonly<Record<string, string>>>> = {
  maxLine: { off: 'no limit' },
  view: VIEW_WORDS,
};

/** A message of the API about `name` (it starts with the name) in the panel's words. */
export const fieldMessage = (name: string, words: Words, message: string): string => (new RegExp(`^${name}[ :]`).test(message) ? `${words.label}${message.slice(name.length)}` : message);
