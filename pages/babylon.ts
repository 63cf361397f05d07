// Babylon.js harness: the wall plugin on a plane that fills an orthographic view, so that
// pixel (px, py) shows uv ((px + 0.5) / size, (py + 0.5) / size) and the world point twice
// that less 1, compared with the core;
// on StandardMaterial and PBRMaterial, left- and right-handed.
import { Engine } from '@babylonjs/core/Engines/engine.js';
import { Scene } from '@babylonjs/core/scene.js';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera.js';
import { Camera } from '@babylonjs/core/Cameras/camera.js';
import { Vector3, Color4 } from '@babylonjs/core/Maths/math.js';
import { MeshBuilder } from '@babylonjs/core/Meshes/meshBuilder.js';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial.js';
import { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
// Scene.pick needs the ray module (a side effect).
import '@babylonjs/core/Culling/ray.js';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight.js';
import { Color3 } from '@babylonjs/core/Maths/math.color.js';
import * as THREE from 'three';
import { createTileableWall, createWall, door, windowOpening } from 'stochastic-wall';
import { bakeWallTextures as bakeThree, wallMaterial, wallPoint, wallShaderMaterial, wallWorldPoint, type BakeOptions } from 'stochastic-wall/three';
import { toBoxFrame } from '../src/materials/box.js';
import { marchedBrick, parallaxTally, type ParallaxTally } from './march.js';
import { bakeWallTextures, wallMaterialPlugin, wallPickPoint, type WallMaterialPlugin, type WallPluginOptions, type WallView } from 'stochastic-wall/babylon';

const SIZE = 64;
const canvas = document.createElement('canvas');
canvas.width = canvas.height = SIZE;
document.body.append(canvas);
const engine = new Engine(canvas, false, { preserveDrawingBuffer: true, stencil: false, antialias: false });

/** The plane's picture with the wall of `options` on a `kind` material (lit by a white light shining along `light`, or unlit), its RGBA rows from the bottom. */
async function draw(kind: 'standard' | 'pbr', options: WallPluginOptions, rightHanded: boolean, light: readonly [number, number, number] | null = null, before?: (scene: Scene, plugin: WallMaterialPlugin) => Promise<void> | void): Promise<Uint8Array> {
  const scene = new Scene(engine);
  scene.useRightHandedSystem = rightHanded;
  scene.clearColor = new Color4(0, 0, 0, 0);
  const camera = new FreeCamera('camera', new Vector3(0, 0, rightHanded ? 2 : -2), scene);
  if (drawTilt !== null) camera.position.z *= 1.1;
  camera.setTarget(Vector3.Zero());
  // Perspective for a tilted plane (parallaxView), orthographic otherwise.
  if (drawTilt === null) camera.mode = Camera.ORTHOGRAPHIC_CAMERA;
  camera.orthoLeft = -1; camera.orthoRight = 1; camera.orthoTop = 1; camera.orthoBottom = -1;
  camera.minZ = 0.1; camera.maxZ = 10;
  // A plane facing the camera: uv (0, 0) at the bottom left of the view.
  const plane = drawColumn ? MeshBuilder.CreateCylinder('wall', { height: 2.2, diameter: 1.6, tessellation: 96, cap: 0 }, scene) : MeshBuilder.CreatePlane('wall', { size: planeFrame ? 8 : 2 }, scene);
  // A column turned about half round (its period's ends meet near mid-view) and moved, so
  // that its frame is not its own mirror image.
  if (drawColumn) {
    plane.rotation.y = Math.PI - 0.3;
    plane.position.x = 0.05;
  }
  // Right-handed, the camera looks down -z: the plane turned to face it, and mirrored back so that uv (0, 0) stays at the bottom left.
  if (rightHanded) plane.scaling.z = -1;
  if (drawTilt !== null) plane.rotation.x = drawTilt;
  if (planeFrame) {
    plane.rotation.z = planeFrame.turn;
    plane.scaling.x = planeFrame.scaling[0];
    plane.scaling.y = planeFrame.scaling[1];
    plane.position.set(planeFrame.position[0], planeFrame.position[1], 0);
    plane.computeWorldMatrix(true);
    planeMatrix = Array.from(plane.getWorldMatrix().m);
  }
  const material = kind === 'pbr' ? new PBRMaterial('m', scene) : new StandardMaterial('m', scene);
  if (light) {
    // A white light shining along `light`; no specular (three's Lambert has none).
    new DirectionalLight('sun', new Vector3(...light), scene);
    if (material instanceof StandardMaterial) material.specularColor = Color3.Black();
  }
  const plugin = wallMaterialPlugin(material, options);
  plane.material = material;
  // A shader that does not compile fails the draw with Babylon's message, rather than waiting for ever.
  const failed = new Promise<never>((_, reject) => (material.onError = (_effect, errors) => reject(new Error(errors))));
  await Promise.race([scene.whenReadyAsync(), failed]);
  scene.render();
  const gl = (engine as unknown as { _gl: WebGL2RenderingContext })._gl;
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  await before?.(scene, plugin);
  scene.dispose();
  return px;
}

const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);

/** Whether draw draws a column (mapping 'cylinder') instead of the plane. */
let drawColumn = false;

/**
 * Mapping 'cylinder' on a column (a left- or right-handed scene): the 'uv' view against the
 * core's tileable wall at every 2nd pixel centre the column covers within 70 degrees of the
 * view (beyond, the slant magnifies the rasteriser's subpixel error), the wall point from
 * scene.pick through wallPickPoint; u, v within 4 levels, a centre near a line either side.
 */
async function cylinderView(kind: 'standard' | 'pbr', options: WallPluginOptions & { tileable: { width: number; height: number } }, rightHanded: boolean): Promise<{ checked: number; bad: number; first: string }> {
  const wall = createTileableWall({ ...options.tileable, seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  const o = { ...options, mapping: 'cylinder' as const, antialias: false };
  let checked = 0, bad = 0, first = '';
  const want: ({ u: number; v: number; distance: number } | null)[] = [];
  drawColumn = true;
  const px = await draw(kind, { ...o, view: 'uv' }, rightHanded, null, (scene) => {
    for (let y = 0; y < SIZE; y += 2) for (let x = 0; x < SIZE; x += 2) {
      const pick = scene.pick(x + 0.5, SIZE - 1 - y + 0.5);
      const n = pick.hit ? pick.getNormal(true, true) : null;
      const at = n && Math.abs(n.z) > 0.34 ? wallPickPoint(pick, o) : null;
      want[y * SIZE + x] = at && wall.brickAt(...at);
    }
  });
  drawColumn = false;
  for (let y = 0; y < SIZE; y += 2) for (let x = 0; x < SIZE; x += 2) {
    const b = want[y * SIZE + x], k = 4 * (y * SIZE + x);
    if (!b) continue;
    checked++;
    if (b.distance >= 0.02 && (Math.abs(px[k]! - byte(b.u)) > 4 || Math.abs(px[k + 1]! - byte(b.v)) > 4) && !bad++) first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}`;
  }
  return { checked, bad, first };
}

/** How draw turns, scales and moves the plane (in its own plane; an 8 x 8 plane then), and the world matrix it had: for mapping 'box'. */
/** The tilt of the plane (radians about x) that draw draws under a perspective camera, or null: face on, orthographic. */
let drawTilt: number | null = null;

/**
 * Parallax on a plane tilted away under a perspective camera (a left- or right-handed
 * scene): the 'uv' view (point sampled) against the march done in float64 from the core's
 * bricks (pages/march.ts) at every pixel centre the plane covers, the ray and the uv from
 * scene.pick; tallied as on three.js.
 */
async function parallaxView(kind: 'standard' | 'pbr', options: WallPluginOptions & { tilt: number; depth: number; steps: number }, rightHanded: boolean): Promise<ParallaxTally> {
  const { tilt, depth, steps, ...o } = options;
  const place = { ...o, antialias: false };
  const wall = createWall({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  drawTilt = tilt;
  const px = await draw(kind, { ...place, view: 'uv', parallax: { depth, steps } }, rightHanded);
  let expected: Parameters<typeof parallaxTally>[3] = () => null;
  const flat = await draw(kind, { ...place, view: 'uv' }, rightHanded, null, (scene) => {
    const mesh = scene.getMeshByName('wall')!;
    const m = mesh.getWorldMatrix();
    const axis = (x: number, y: number) => Vector3.TransformNormal(new Vector3(x, y, 0), m).normalize();
    const ax = axis(1, 0), ay = axis(0, 1), n = Vector3.Cross(ax, ay).normalize();
    const found = new Map<number, ReturnType<typeof marchedBrick> | null>();
    for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
      const hit = scene.pick(x + 0.5, SIZE - 1 - y + 0.5);
      if (!hit.hit || !hit.ray) { found.set(y * SIZE + x, null); continue; }
      const toEye = hit.ray.direction.scale(-1).normalize();
      const facing = Vector3.Dot(n, toEye) < 0 ? n.scale(-1) : n;
      const uv = hit.getTextureCoordinates()!;
      found.set(y * SIZE + x, marchedBrick(wall, wallPoint({ x: uv.x, y: uv.y }, place), toEye.asArray() as [number, number, number], facing.asArray() as [number, number, number], [ax.asArray() as [number, number, number], ay.asArray() as [number, number, number]], { depth, steps }));
    }
    expected = (x, y) => found.get(y * SIZE + x) ?? null;
  });
  drawTilt = null;
  return parallaxTally(px, flat, SIZE, expected);
}

let planeFrame: { turn: number; scaling: readonly [number, number]; position: readonly [number, number] } | null = null;
let planeMatrix: number[] = [];

/** The 'uv' view against the core's u, v at every pixel centre (holes: alpha 0 where the core says hole); `frame` turns the plane (see planeFrame). */
async function uvView(kind: 'standard' | 'pbr', given: WallPluginOptions & { frame?: typeof planeFrame }, rightHanded: boolean, withOpenings: boolean): Promise<{ checked: number; bad: number; holes: number; first: string; picked: number; pickBad: string }> {
  const { frame, ...rest } = given;
  const plain = createWall({ seed: rest.seed, colors: rest.colors, maxLine: rest.maxLine });
  const wall = withOpenings ? laid(plain) : plain;
  const options = { ...rest, ...(withOpenings ? { openings: wall } : {}) };
  const m = rightHanded ? 1 : -1;
  /** The core's brick at pixel (x, y)'s centre: its uv, or its world point for the world mappings (the plane spans [-1, 1]^2, read unmirrored from its front), or for 'box' that point in the plane's frame, mirrored as the plugin mirrors it. */
  const expected = (x: number, y: number) => {
    const u = (x + 0.5) / SIZE, v = (y + 0.5) / SIZE, world = options.mapping === 'world' || options.mapping === 'triplanar';
    if (options.mapping === 'box') {
      const f = toBoxFrame(planeMatrix, 2 * u - 1, 2 * v - 1, 0, true), n = toBoxFrame(planeMatrix, 0, 0, m, false);
      return wall.brickAt(...wallWorldPoint({ x: m * f[0], y: f[1], z: f[2] }, { x: m * n[0], y: n[1], z: n[2] }, { ...options, mapping: 'world' }));
    }
    return wall.brickAt(...(world ? wallWorldPoint({ x: 2 * u - 1, y: 2 * v - 1, z: 0 }, { x: 0, y: 0, z: 1 }, options) : wallPoint({ x: u, y: v }, options)));
  };
  planeFrame = frame ?? null;
  // Picking too: the brick wallPickPoint names under every 4th pixel's centre (scene.pick counts rows from the top).
  let picked = 0, pickBad = '';
  const px = await draw(kind, { ...options, view: 'uv' }, rightHanded, null, (scene) => {
    for (let y = 1; y < SIZE; y += 4) for (let x = 2; x < SIZE; x += 4) {
      const at = wallPickPoint(scene.pick(x + 0.5, SIZE - 1 - y + 0.5), options);
      const want = expected(x, y), got = at && wall.brickAt(...at);
      picked++;
      // On a turned plane a centre this close to a line may fall either side (below).
      if (frame && want.distance < 0.02) continue;
      if (!pickBad && (!got || got.kind !== want.kind || (got.kind !== 'hole' && (got.i !== want.i || got.j !== want.j)))) pickBad = `pick at pixel (${x}, ${y}): got ${JSON.stringify(got && { i: got.i, j: got.j, kind: got.kind })}, want ${JSON.stringify({ i: want.i, j: want.j, kind: want.kind })}`;
    }
  });
  planeFrame = null;
  let bad = 0, holes = 0, first = '';
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const b = expected(x, y);
    const k = 4 * (y * SIZE + x);
    const hole = b.kind === 'hole';
    if (hole) holes++;
    // A turned plane's vertices are snapped to the rasteriser's subpixel grid, which moves
    // what it interpolates by a few hundredths of a pixel (as on three's, pages/three.ts):
    // there u, v within 4 levels, and a centre that close to a line may fall either side.
    const tolerance = frame ? 4 : 1;
    const ok = hole ? px[k + 3] === 0 : (frame && b.distance < 0.02) || (Math.abs(px[k]! - byte(b.u)) <= tolerance && Math.abs(px[k + 1]! - byte(b.v)) <= tolerance && px[k + 3] === 255);
    if (!ok) {
      if (!bad) first = `pixel (${x}, ${y}): got ${px.subarray(k, k + 4).join(', ')} want ${hole ? 'a hole' : `${byte(b.u)}, ${byte(b.v)}`}`;
      bad++;
    }
  }
  return { checked: SIZE * SIZE, bad, holes, first, picked, pickBad };
}

/** `w` laid around a door and a window in the plane's cells (its origin [0, 0], scale 8). */
function laid(w: { seed: number; colors: number; maxLine: number }) {
  return createWall({ seed: w.seed, colors: w.colors, maxLine: w.maxLine, openings: [...door({ x: 0.5, y: 0, width: 1, height: 5 }), ...windowOpening({ x: 2.25, y: 3, width: 1, height: 2 })] });
}

const three = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
three.setSize(SIZE, SIZE);
const threeCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
threeCamera.position.z = 2;

/** The picture of `material` (disposed after) on three's plane of the same view, lit by `light`, its rows from the bottom. */
function drawThree(material: THREE.Material, light?: THREE.Light): Uint8Array {
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
  if (light) scene.add(light);
  three.render(scene, threeCamera);
  const gl = three.getContext();
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  material.dispose();
  return px;
}

/** The largest channel difference of two pictures. */
function largest(a: Uint8Array, b: Uint8Array): number {
  let max = 0;
  for (let k = 0; k < a.length; k++) max = Math.max(max, Math.abs(a[k]! - b[k]!));
  return max;
}

/** View `view` of `options` drawn by the plugin (StandardMaterial and PBRMaterial) and by three's wallShaderMaterial: the largest channel difference of each. */
async function viewPair(options: WallPluginOptions, view: WallView): Promise<{ standard: number; pbr: number }> {
  const want = drawThree(wallShaderMaterial({ ...options, view }));
  return { standard: largest(await draw('standard', { ...options, view }, false), want), pbr: largest(await draw('pbr', { ...options, view }, true), want) };
}

/**
 * The lit wall of `options` on Babylon's StandardMaterial and on three's
 * MeshLambertMaterial (stochastic-wall/three), each under one white light from `from`
 * (three's frame, the plane facing +z; a left-handed Babylon scene has its z the other way).
 */
async function litPictures(options: WallPluginOptions, from: readonly [number, number, number], rightHanded: boolean): Promise<[Uint8Array, Uint8Array]> {
  const a = await draw('standard', options, rightHanded, rightHanded ? [-from[0], -from[1], -from[2]] : [-from[0], -from[1], from[2]]);
  // Lambert's diffuse is albedo / pi times the irradiance: a light of pi lights a face it meets head-on with its albedo, as Babylon's of 1 does.
  const light = new THREE.DirectionalLight(0xffffff, Math.PI);
  light.position.set(...from);
  return [a, drawThree(wallMaterial({ ...options, baseMaterial: THREE.MeshLambertMaterial }), light)];
}

/** The pictures' luminance, pixel by pixel. */
const luminance = (px: Uint8Array) => Float64Array.from({ length: px.length / 4 }, (_, i) => 0.2126 * px[4 * i]! + 0.7152 * px[4 * i + 1]! + 0.0722 * px[4 * i + 2]!);

/** The correlation of two series. */
function correlation(a: Float64Array, b: Float64Array): number {
  const mean = (v: Float64Array) => v.reduce((s, x) => s + x, 0) / v.length;
  const ma = mean(a), mb = mean(b);
  let ab = 0, aa = 0, bb = 0;
  for (let i = 0; i < a.length; i++) (ab += (a[i]! - ma) * (b[i]! - mb)), (aa += (a[i]! - ma) ** 2), (bb += (b[i]! - mb) ** 2);
  return ab / Math.sqrt(aa * bb);
}

/**
 * Babylon's lit wall against three's: under a light along the view, the largest and the
 * mean channel difference and the share of pixels over 8 levels; and the correlation of
 * what the relief does in each, the picture lit from the left less the picture lit from
 * the right (near 1 when the relief tilts the same way in both, near -1 were it inverted).
 */
async function litPair(options: WallPluginOptions, rightHanded: boolean): Promise<{ max: number; mean: number; over8: number; relief: number }> {
  const [a, b] = await litPictures(options, [0, 0, 1], rightHanded);
  let max = 0, sum = 0, over8 = 0;
  for (let k = 0; k < a.length; k += 4) {
    const d = Math.max(Math.abs(a[k]! - b[k]!), Math.abs(a[k + 1]! - b[k + 1]!), Math.abs(a[k + 2]! - b[k + 2]!));
    max = Math.max(max, d);
    sum += d;
    if (d > 8) over8++;
  }
  const [la, lb] = (await litPictures(options, [-1, 0.4, 1], rightHanded)).map(luminance);
  const [ra, rb] = (await litPictures(options, [1, -0.4, 1], rightHanded)).map(luminance);
  const relief = correlation(la!.map((v, i) => v - ra![i]!), lb!.map((v, i) => v - rb![i]!));
  return { max, mean: sum / (a.length / 4), over8: over8 / (a.length / 4), relief };
}

/**
 * setWall on a drawn plane: `changes` over `options`, drawn again. Whether the picture
 * equals a plane drawn with the merged options from the start, and whether the effect
 * (the compiled program) is the one drawn before.
 */
async function live(kind: 'standard' | 'pbr', options: WallPluginOptions, changes: WallPluginOptions): Promise<{ same: boolean; sameEffect: boolean }> {
  let after = new Uint8Array(0), sameEffect = false;
  await draw(kind, options, false, null, async (scene, plugin) => {
    const mesh = scene.meshes[0]!, effect = mesh.subMeshes[0]!.effect;
    plugin.setWall(changes);
    await scene.whenReadyAsync();
    scene.render();
    sameEffect = mesh.subMeshes[0]!.effect === effect;
    after = new Uint8Array(SIZE * SIZE * 4);
    const gl = (engine as unknown as { _gl: WebGL2RenderingContext })._gl;
    gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, after);
  });
  const want = await draw(kind, { ...options, ...changes }, false);
  return { same: largest(after, want) === 0, sameEffect };
}

/**
 * The maps bakeWallTextures bakes with `options` on Babylon and on three.js: the largest
 * channel difference of each 8-bit map (albedo, normal, occlusion-roughness), and of the
 * height (floats, as read back), with the maps' size and whether mipmaps were made.
 */
async function bakePair(options: BakeOptions): Promise<Record<string, number>> {
  const scene = new Scene(engine);
  const baked = await bakeWallTextures(scene, options);
  const theirs = bakeThree(three, options);
  const out: Record<string, number> = {};
  for (const map of ['albedo', 'normal', 'roughness'] as const) {
    const mine = new Uint8Array(((await baked[map].readPixels()) as Uint8Array).buffer);
    const target = theirs.targets[map];
    const want = new Uint8Array(target.width * target.height * 4);
    three.readRenderTargetPixels(target as THREE.WebGLRenderTarget, 0, 0, target.width, target.height, want);
    out[map] = mine.length === want.length ? largest(mine, want) : -1;
    let off = 0;
    for (let k = 0; k < mine.length; k++) if (Math.abs(mine[k]! - want[k]!) > 1) off++;
    out[`${map} off`] = off;
  }
  out.levels = baked.albedo.getInternalTexture()!.generateMipMaps ? 1 : 0;
  out.width = baked.albedo.getSize().width;
  baked.dispose();
  theirs.dispose();
  scene.dispose();
  return out;
}

declare global {
  interface Window {
    babylonTest: { ready: boolean; uvView: typeof uvView; parallaxView: typeof parallaxView; cylinderView: typeof cylinderView; viewPair: typeof viewPair; litPair: typeof litPair; live: typeof live; bakePair: typeof bakePair };
  }
}
window.babylonTest = { ready: true, uvView, parallaxView, cylinderView, viewPair, litPair, live, bakePair };
