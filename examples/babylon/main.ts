// A small lit scene in Babylon.js (WebGL2 Engine): a paved ground on a PBRMaterial, two
// walls on StandardMaterials (world mapping: the walls meet at their corner with no seam),
// a box on a PBRMaterial in triplanar, a door cut through the back wall (a wall laid
// around openings: its hole discarded), a sun casting shadows. ?still draws one frame.
import { Engine } from '@babylonjs/core/Engines/engine.js';
import { Scene } from '@babylonjs/core/scene.js';
import { ArcRotateCamera } from '@babylonjs/core/Cameras/arcRotateCamera.js';
import { Color3, Color4, Vector3 } from '@babylonjs/core/Maths/math.js';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight.js';
import { HemisphericLight } from '@babylonjs/core/Lights/hemisphericLight.js';
import { ShadowGenerator } from '@babylonjs/core/Lights/Shadows/shadowGenerator.js';
import '@babylonjs/core/Lights/Shadows/shadowGeneratorSceneComponent.js';
import { MeshBuilder } from '@babylonjs/core/Meshes/meshBuilder.js';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial.js';
import { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
import { createWall, door } from 'stochastic-wall';
import { wallMaterialPlugin, type WallPluginOptions } from 'stochastic-wall/babylon';

const still = new URLSearchParams(location.search).has('still');
const canvas = document.createElement('canvas');
document.body.append(canvas);
const engine = new Engine(canvas, true, { preserveDrawingBuffer: true, stencil: true });
const scene = new Scene(engine);
scene.clearColor = new Color4(0.61, 0.71, 0.8, 1);
const camera = new ArcRotateCamera('camera', -2.1, 1.15, 11, new Vector3(0, 1, 0), scene);
camera.attachControl(canvas, true);
const sun = new DirectionalLight('sun', new Vector3(-0.45, -1, 0.6), scene);
sun.position = new Vector3(6, 12, -8);
sun.intensity = 2.2;
const sky = new HemisphericLight('sky', new Vector3(0, 1, 0), scene);
sky.intensity = 0.55;
sky.groundColor = new Color3(0.42, 0.35, 0.28);
const shadows = new ShadowGenerator(1024, sun);
shadows.usePercentageCloserFiltering = true;

/** A StandardMaterial or a PBRMaterial (no metal, no environment) with the wall of `options`. */
function wallOn(kind: 'standard' | 'pbr', options: WallPluginOptions): StandardMaterial | PBRMaterial {
  const material = kind === 'pbr' ? Object.assign(new PBRMaterial(`pbr ${options.seed}`, scene), { metallic: 0, roughness: 1 }) : new StandardMaterial(`standard ${options.seed}`, scene);
  if (material instanceof StandardMaterial) material.specularColor = new Color3(0.08, 0.08, 0.08);
  wallMaterialPlugin(material, options);
  return material;
}

// The back wall, laid around a door 1.2 m wide and 2 m high round x = 0 (in cells: 4 cell heights a metre, a cell 2 heights wide).
const walls = { seed: 7, maxLine: 3, mapping: 'world', scale: 4 } as const;
const laid = createWall({ seed: walls.seed, maxLine: walls.maxLine, openings: door({ x: -0.6 * 2, y: 0, width: 1.2 * 2, height: 2 * 4 }) });
const ground = MeshBuilder.CreateGround('ground', { width: 14, height: 14 }, scene);
ground.material = wallOn('pbr', { seed: 3, maxLine: 3, mapping: 'world', scale: 2.5, shading: 'cobblestone' });
ground.receiveShadows = true;
const back = MeshBuilder.CreateBox('back', { width: 6, height: 2.6, depth: 0.3 }, scene);
back.position.set(0, 1.3, 2);
back.material = wallOn('standard', { ...walls, openings: laid });
const side = MeshBuilder.CreateBox('side', { width: 0.3, height: 2.6, depth: 4 }, scene);
side.position.set(-3.15, 1.3, 0.15);
side.material = wallOn('standard', walls);
const box = MeshBuilder.CreateBox('box', { size: 0.9 }, scene);
box.position.set(1.2, 0.45, -1.2);
box.rotation.y = 0.5;
box.material = wallOn('pbr', { seed: 5, mapping: 'triplanar', scale: 5, shading: 'flagstone' });
for (const m of [back, side, box]) {
  shadows.addShadowCaster(m);
  m.receiveShadows = true;
}

await scene.whenReadyAsync();
if (still) scene.render();
else engine.runRenderLoop(() => scene.render());
addEventListener('resize', () => engine.resize());
document.querySelector('#info')!.textContent = 'drag to orbit';

/** The scene at `width` x `height` as a PNG data URL (for tests and the gallery). */
async function picture(width: number, height: number): Promise<string> {
  engine.setSize(width, height);
  scene.render();
  const url = canvas.toDataURL('image/png');
  engine.resize();
  return url;
}

// What the browser test and the gallery read (e2e/babylon.spec.ts).
Object.assign(window, { example: { ready: true, picture, scene } });
