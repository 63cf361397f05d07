// stochastic-wall/r3f: the wall materials as react-three-fiber elements (docs/R3F.md).
// React, react-dom and @react-three/fiber are optional peers, imported by nothing here
// but types: `extend({ WallMaterial })` once, then `<wallMaterial seed={7} />` in JSX.
import type { ThreeElement } from '@react-three/fiber';
// By the package's own name (external in dist/): dist/r3f.js shares stochastic-wall/three's
// module as a user's bundler sees it, one WallMaterial class for both, and the split of
// /three's chunks stays as it was (docs/R3F.md).
import { WallMaterial as ThreeWallMaterial } from 'stochastic-wall/three';
import type { WallNodeMaterial } from 'stochastic-wall/tsl';
import { wallElementClass, type WallElementClass } from './r3f/element.js';

// Elements
export { wallElementClass } from './r3f/element.js';
export type { WallElementClass, WallProps } from './r3f/element.js';
/** stochastic-wall/three's WallMaterial (a MeshStandardMaterial) with every wall option a prop: `extend({ WallMaterial })`. */
export const WallMaterial = /* @__PURE__ */ wallElementClass(ThreeWallMaterial);
/** An instance of the WallMaterial element. */
export type WallMaterial = InstanceType<typeof WallMaterial>;

declare module '@react-three/fiber' {
  interface ThreeElements {
    /** stochastic-wall's wall material on WebGLRenderer, after `extend({ WallMaterial })` (stochastic-wall/r3f). */
    wallMaterial: ThreeElement<typeof WallMaterial>;
    /** stochastic-wall's node material on WebGPURenderer, after `extend({ WallNodeMaterial: wallElementClass(WallNodeMaterial) })`. */
    wallNodeMaterial: ThreeElement<WallElementClass<typeof WallNodeMaterial>>;
  }
}
