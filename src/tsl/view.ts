// wallNodeViewMaterial: every view of stochastic-wall/three's wallShaderMaterial (the
// renderer's views: the bricks, their uv and distance, the surface maps, the shaded look)
// as an unlit node material for WebGPURenderer, on both of its backends.
import { MeshBasicNodeMaterial, type Node } from 'three/webgpu';
import { sRGBTransferEOTF } from 'three/tsl';
import { checkOptions, formatValue } from '../core/check.js';
import { MATERIAL_KNOWN, materialSettings, type WallMaterialOptions } from '../materials/options.js';
import { VIEWS, type WallView } from '../library/views.js';
import { newUniforms, tslTileable, wallViewNodes, type WallNodeUniforms } from './material.js';

/** A wall view node material: three's MeshBasicNodeMaterial, its uniforms in `wall` (set `.value` to change the wall live). */
export type WallNodeViewMaterial = MeshBasicNodeMaterial & { readonly wall: WallNodeUniforms };

/**
 * An unlit node material drawing one of VIEWS (`view`, default 'shaded') of the wall, as
 * stochastic-wall/three's wallShaderMaterial does on WebGLRenderer: the options of
 * wallNodeMaterial, every mapping, openings discarded. The view's display values are
 * taken to three's working (linear) colours, so a canvas or an sRGB render target shows
 * what wallShaderMaterial shows; a linear target holds them linear. RangeError naming the
 * field on bad options.
 */
export function wallNodeViewMaterial(options?: WallMaterialOptions & { view?: WallView }): WallNodeViewMaterial {
  const { view = 'shaded', ...wall } = checkOptions('wallNodeViewMaterial', options, [...MATERIAL_KNOWN, 'view']);
  if (!VIEWS.includes(view)) throw new RangeError(`view must be one of ${VIEWS.join(', ')}, got ${formatValue(view)}`);
  const m = materialSettings('wallNodeViewMaterial', wall, (input, w, what) => tslTileable(input, null, w, what));
  const u = newUniforms(m);
  const material = new MeshBasicNodeMaterial();
  const { colour, hole } = wallViewNodes(u, m, view);
  material.colorNode = sRGBTransferEOTF(colour) as Node<'vec3'>;
  // Holes discarded, by three's own mask (kept where true).
  if (hole) material.maskNode = hole.not();
  material.toneMapped = false;
  material.fog = false;
  Object.defineProperty(material, 'wall', { value: u });
  return material as WallNodeViewMaterial;
}
