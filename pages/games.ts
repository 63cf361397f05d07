// three.js as games use it: clones, world and triplanar mappings, instances, other base
// materials, a chained onBeforeCompile, live changes and baked maps, each drawn on
// WebGLRenderer and read back for e2e/games.spec.ts.
import * as THREE from 'three';
import { createWall, presets } from 'stochastic-wall';
import { blocks, channelDifference } from './pictures.js';
import { HOLED, holeScene, SIDE, type HoleShadow } from './shadows.js';
import { bakeWallTextures, bakeWallTexturesAsync, wallMaterial, WallMaterial, wallShaderMaterial, wallShadowMaterials, wallWorldPoint, type WallMaterialOptions } from 'stochastic-wall/three';

const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
document.body.append(renderer.domElement);

/** A scene around `objects` lit by a directional and an ambient light (or the ambient alone), drawn at w x h by `camera` and read back (rows bottom up). */
function draw(objects: THREE.Object3D[], camera: THREE.Camera, w: number, h: number, ambientOnly = false): Uint8Array {
  renderer.setSize(w, h);
  const scene = new THREE.Scene();
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1.5, 2);
  scene.add(...objects, new THREE.AmbientLight(0xffffff, ambientOnly ? 2 : 0.5));
  if (!ambientOnly) scene.add(light);
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

/** An orthographic camera looking along -dir at the origin, showing half-extents hw x hh. */
function ortho(hw: number, hh: number, dir: [number, number, number] = [0, 0, 1], up: [number, number, number] = [0, 1, 0]): THREE.OrthographicCamera {
  const c = new THREE.OrthographicCamera(-hw, hw, hh, -hh, 0.1, 20);
  c.position.set(...dir).multiplyScalar(5);
  c.up.set(...up);
  c.lookAt(0, 0, 0);
  return c;
}

/** A 2 x 2 plane filling the 64 x 64 view. */
const plane = (m: THREE.Material, geometry = new THREE.PlaneGeometry(2, 2), ambientOnly = false) => draw([new THREE.Mesh(geometry, m)], ortho(1, 1), 64, 64, ambientOnly);

/** Mean absolute channel difference (rgb, 0-255) and the share of pixels differing by more than `over` (0: any). */
const compare = (a: Uint8Array, b: Uint8Array, over = 0) => channelDifference(a, b, over);

const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);

/** Pixels whose 'uv' view differs from the core's brick u, v at `cell(px, py)` by more than 1/255. */
function uvAgainstCore(px: Uint8Array, w: number, h: number, options: WallMaterialOptions, cell: (x: number, y: number) => [number, number], slack = 0): { bad: number; first: string } {
  const wall = createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  let bad = 0, first = '';
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const k = 4 * (y * w + x);
    const near = (b: { u: number; v: number }) => Math.abs(px[k]! - byte(b.u)) <= 1 && Math.abs(px[k + 1]! - byte(b.v)) <= 1;
    const [cx, cy] = cell(x + 0.5, y + 0.5);
    const b = wall.brickAt(cx, cy);
    // Within `slack` cells of the point, for positions interpolated in float (world mappings).
    if (!near(b) && !(slack > 0 && [[slack, 0], [-slack, 0], [0, slack], [0, -slack]].some(([dx, dy]) => near(wall.brickAt(cx + dx!, cy + dy!))))) {
      if (!bad) first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}`;
      bad++;
    }
  }
  return { bad, first };
}

/** clone() and copy() draw what the original draws, with uniforms of their own; toJSON keeps the options. */
function clones() {
  const original = wallMaterial({ seed: 4, scale: 3, shading: 'flagstone' }).setWall({ seed: 9, origin: [12, -3] });
  original.wall.wallShading.value[0]! += 0; // touched by hand: clone copies live values
  const a = plane(original);
  const clone = original.clone();
  const b = plane(clone);
  const copied = new WallMaterial().copy(original);
  const c = plane(copied);
  const white = plane(new THREE.MeshStandardMaterial({ roughness: 1, metalness: 0 }));
  const fresh = plane(wallMaterial({ seed: 9, scale: 3, origin: [12, -3], shading: 'flagstone' }));
  clone.setWall({ seed: 1 });
  const cloneChanged = plane(clone), originalAfter = plane(original);
  const json = original.toJSON() as unknown as { type: string; userData: { stochasticWall: WallMaterialOptions } };
  return {
    clone: compare(a, b), copy: compare(a, c), againstWhite: compare(a, white), againstFresh: compare(a, fresh),
    cloneChanged: compare(a, cloneChanged), originalAfter: compare(a, originalAfter),
    ownUniforms: clone.wall !== original.wall && clone.wall.wallParams.value !== original.wall.wallParams.value,
    instance: clone instanceof WallMaterial && clone instanceof THREE.MeshStandardMaterial && clone.isWallMaterial === true,
    json: { type: json.type, seed: json.userData.stochasticWall.seed, origin: json.userData.stochasticWall.origin },
  };
}

/** The 'uv' view of a world-mapped plane facing `axis` (+x, +y, +z, or their negatives), point-sampled (the filter probes along a stretched footprint), against the core through wallWorldPoint. */
function worldView(axis: [number, number, number], options: WallMaterialOptions) {
  const size = 64, half = 1.5;
  const mesh = new THREE.Mesh(new THREE.PlaneGeometry(2 * half, 2 * half), wallShaderMaterial({ ...options, mapping: 'world', view: 'uv', antialias: false }));
  const normal = new THREE.Vector3(...axis);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal);
  mesh.position.copy(normal).multiplyScalar(0.25);
  mesh.updateMatrixWorld();
  const camera = ortho(half, half, axis, Math.abs(axis[1]) > 0.5 ? [0, 0, -1] : [0, 1, 0]);
  const px = draw([mesh], camera, size, size);
  // A pixel's world point: the camera's right and up through the plane.
  camera.updateMatrixWorld();
  const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0), up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
  return uvAgainstCore(px, size, size, options, (x, y) => {
    const p = mesh.position.clone().addScaledVector(right, (x / size) * 2 * half - half).addScaledVector(up, (y / size) * 2 * half - half);
    return wallWorldPoint(p, normal, options);
  }, 2e-3);
}

/** World mapping ignores the UVs (two meshes at one place, different UVs, the same picture); uv mapping does not. */
function worldIgnoresUvs() {
  const scrambled = () => {
    const g = new THREE.PlaneGeometry(2, 2);
    const uv = g.getAttribute('uv');
    for (let k = 0; k < uv.count; k++) uv.setXY(k, uv.getX(k) * 3 + 0.4, 1 - uv.getY(k));
    return g;
  };
  const o = { seed: 6, scale: 5, shading: 'castle' } as const;
  const world = compare(plane(wallMaterial({ ...o, mapping: 'world' })), plane(wallMaterial({ ...o, mapping: 'world' }), scrambled()));
  const uv = compare(plane(wallMaterial(o)), plane(wallMaterial(o), scrambled()));
  return { world, uv };
}

/** Two instances of an InstancedMesh side by side: left half against right half of the picture. */
function instances() {
  const halves = (material: THREE.Material, origins?: number[]) => {
    const geometry = new THREE.PlaneGeometry(1, 2);
    if (origins) geometry.setAttribute('wallInstanceOrigin', new THREE.InstancedBufferAttribute(new Float32Array(origins), 2));
    const mesh = new THREE.InstancedMesh(geometry, material, 2);
    mesh.setMatrixAt(0, new THREE.Matrix4().makeTranslation(-0.5, 0, 0));
    mesh.setMatrixAt(1, new THREE.Matrix4().makeTranslation(0.5, 0, 0));
    const px = draw([mesh], ortho(1, 1), 64, 64);
    const left = new Uint8Array(32 * 64 * 4), right = new Uint8Array(32 * 64 * 4);
    for (let y = 0; y < 64; y++) for (let x = 0; x < 32; x++) for (let c = 0; c < 4; c++) {
      left[4 * (y * 32 + x) + c] = px[4 * (y * 64 + x) + c]!;
      right[4 * (y * 32 + x) + c] = px[4 * (y * 64 + x + 32) + c]!;
    }
    return compare(left, right);
  };
  const o = { seed: 3, scale: 6 } as const;
  // A BatchedMesh (batchingMatrix) of a plane and a box, turned, against the same two as meshes.
  const places = [new THREE.Matrix4().makeTranslation(-0.5, 0.2, 0), new THREE.Matrix4().makeRotationY(0.6).setPosition(0.45, -0.3, -0.5)];
  const shapes = [new THREE.PlaneGeometry(0.9, 1.2), new THREE.BoxGeometry(0.6, 0.6, 0.6)];
  const camera = ortho(1, 1, [0.3, 0.4, 1]);
  const batchedAgainstMeshes = (material: THREE.Material) => {
    const batched = new THREE.BatchedMesh(2, 1000, 1000, material);
    // Before r166 (e2e/games.spec.ts also runs r160) a geometry added was its one instance.
    const add = (g: THREE.BufferGeometry) => (typeof batched.addInstance === 'function' ? batched.addInstance(batched.addGeometry(g)) : batched.addGeometry(g));
    shapes.forEach((g, k) => batched.setMatrixAt(add(g), places[k]!));
    const meshes = shapes.map((g, k) => {
      const mesh = new THREE.Mesh(g, material);
      mesh.applyMatrix4(places[k]!);
      return mesh;
    });
    return compare(draw([batched], camera, 64, 64), draw(meshes, camera, 64, 64));
  };
  return {
    world: halves(wallMaterial({ ...o, mapping: 'world' })), uv: halves(wallMaterial(o)), uvWithOrigins: halves(wallMaterial(o), [0, 0, 1000, -77]),
    batchedWorld: batchedAgainstMeshes(wallMaterial({ ...o, mapping: 'world' })), batchedTriplanar: batchedAgainstMeshes(wallMaterial({ ...o, mapping: 'triplanar' })),
  };
}

/** A box seen from (1, 1, 1): its three faces' pixels, with triplanar (and at sharpness 64, against world mapping). */
function triplanarBox() {
  const camera = ortho(1.2, 1.2, [1, 1, 1]);
  const box = (m: THREE.Material, yaw = 0) => {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(1.4, 1.4, 1.4), m);
    mesh.rotation.y = yaw;
    return draw([mesh], camera, 96, 96);
  };
  const o = { seed: 8, scale: 5 } as const;
  const tri = box(wallMaterial({ ...o, mapping: 'triplanar' }));
  // The three faces as the normals view tells them apart (a flat-shaded box: one normal per face).
  const normals = box(new THREE.MeshNormalMaterial());
  const faces: number[][] = [[], [], []];
  for (let k = 0; k < normals.length; k += 4) {
    const n = [normals[k]!, normals[k + 1]!, normals[k + 2]!];
    if (n[0] === 0 && n[1] === 0 && n[2] === 0) continue;
    const axis = n.indexOf(Math.max(...n));
    faces[axis]!.push(k);
  }
  // Each face's pattern: its pixels' luminance histogram over 16 bins, and the faces' distances apart.
  const histogram = (ks: number[]) => {
    const h = new Array(16).fill(0);
    for (const k of ks) h[Math.min(15, Math.floor((tri[k]! + tri[k + 1]! + tri[k + 2]!) / 48))]++;
    return h.map((v) => v / ks.length);
  };
  const sameFaces = (a: Uint8Array) => {
    let d = 0;
    for (let k = 0; k < tri.length; k += 4) if (faces.some((f) => f.includes(k))) d = Math.max(d, Math.abs(a[k]! - tri[k]!));
    return d;
  };
  // Faces differ when their pixels, face by face in screen order, differ (not one patch repeated).
  const differ = (i: number, j: number) => {
    const n = Math.min(faces[i]!.length, faces[j]!.length);
    let sum = 0;
    for (let k = 0; k < n; k++) sum += Math.abs(tri[faces[i]![k]!]! - tri[faces[j]![k]!]!);
    return sum / n;
  };
  const sharp = box(wallMaterial({ ...o, mapping: 'triplanar', sharpness: 64 })), world = box(wallMaterial({ ...o, mapping: 'world' }));
  // Turned 20 degrees, the side faces' second projection weighs tan(20)^4 = 1.7% of the sum at
  // sharpness 4: under the 2% cut, so each face still draws one projection.
  const yaw = (20 * Math.PI) / 180;
  const turned = compare(box(wallMaterial({ ...o, mapping: 'triplanar' }), yaw), box(wallMaterial({ ...o, mapping: 'world' }), yaw));
  return {
    pixels: faces.map((f) => f.length), histograms: faces.map(histogram),
    differ: [differ(0, 1), differ(1, 2), differ(0, 2)],
    sharpAgainstWorld: compare(sharp, world), blendedAgainstWorld: compare(tri, world), turnedAgainstWorld: turned,
    triplanarFacesMax: sameFaces(tri),
  };
}

/** A 6 x 1.5 plane with scale [24, 6] (4 cell heights per unit both ways): the 'uv' view against the core, pixels 1/64 unit square. */
function squareCells() {
  const o = { seed: 12, scale: [24, 6] as [number, number], shading: { aspect: 1 } };
  const px = draw([new THREE.Mesh(new THREE.PlaneGeometry(6, 1.5), wallShaderMaterial({ ...o, view: 'uv' }))], ortho(3, 0.75), 384, 96);
  return uvAgainstCore(px, 384, 96, o, (x, y) => [(x / 64) * 4, (y / 64) * 4]);
}

/** Mortar and stone luminance of a base class's wall on the plane (the core tells which pixel is which). */
function bases() {
  const o = { seed: 5, scale: 2, shading: { mortarWidth: 0.12 } };
  const wall = createWall({ seed: 5 });
  const contrast = (m: THREE.Material) => {
    const px = plane(m);
    let mo = 0, mn = 0, st = 0, sn = 0, red = 0, green = 0;
    for (let y = 0; y < 64; y++) for (let x = 0; x < 64; x++) {
      const b = wall.brickAt(((x + 0.5) / 64) * 2 / presets.castle.aspect, ((y + 0.5) / 64) * 2);
      const k = 4 * (y * 64 + x), l = px[k]! + px[k + 1]! + px[k + 2]!;
      red += px[k]!, green += px[k + 1]!;
      if (b.distance < 0.01) (mo += l), mn++;
      else if (b.distance > 0.25) (st += l), sn++;
    }
    return { mortar: mo / mn, stone: st / sn, red: red / 4096, green: green / 4096, type: m.type };
  };
  return {
    standard: contrast(wallMaterial(o)),
    lambert: contrast(wallMaterial({ ...o, baseMaterial: THREE.MeshLambertMaterial })),
    physical: contrast(wallMaterial({ ...o, baseMaterial: THREE.MeshPhysicalMaterial, material: { clearcoat: 0.5 } })),
    phong: contrast(wallMaterial({ ...o, baseMaterial: new THREE.MeshPhongMaterial({ color: 0xff6060 }) })),
    toon: contrast(wallMaterial({ ...o, baseMaterial: THREE.MeshToonMaterial })),
    errors: renderer.getContext().getError(),
  };
}

/** A user's onBeforeCompile, set after the material is made: it runs (green zeroed) and the wall still draws (red varies). */
function chained() {
  const m = wallMaterial({ seed: 5, scale: 2 });
  let ran = 0;
  m.onBeforeCompile = (shader) => {
    ran++;
    shader.fragmentShader = shader.fragmentShader.replace('#include <dithering_fragment>', '#include <dithering_fragment>\ngl_FragColor.g = 0.0;');
  };
  const px = plane(m);
  let green = 0, lo = 255, hi = 0;
  for (let k = 0; k < px.length; k += 4) (green = Math.max(green, px[k + 1]!)), (lo = Math.min(lo, px[k]!)), (hi = Math.max(hi, px[k]!));
  const clone = plane(m.clone());
  return { ran, green, redRange: hi - lo, clone: compare(px, clone) };
}

/** setWall: uniforms change with no new program and draw what a new material draws; a change of features recompiles. */
function live() {
  const m = wallMaterial({ seed: 2, scale: 4 });
  plane(m);
  const programs = () => renderer.info.programs!.length;
  const before = programs();
  m.setWall({ seed: 40, colors: 6, origin: [300, 5], scale: [5, 3], shading: { mortarWidth: 0.1 } });
  const changed = plane(m);
  const afterUniforms = programs() - before;
  const fresh = plane(wallMaterial({ seed: 40, colors: 6, origin: [300, 5], scale: [5, 3], shading: { mortarWidth: 0.1 } }));
  const p1 = programs();
  m.setWall({ shading: 'magma' });
  const magma = plane(m);
  const afterFeatures = programs() - p1;
  const freshMagma = plane(wallMaterial({ seed: 40, colors: 6, origin: [300, 5], scale: [5, 3], shading: 'magma' }));
  let refused = '';
  try {
    m.setWall({ scale: -1 });
  } catch (e) {
    refused = `${(e as Error).name}: ${(e as Error).message}`;
  }
  return { afterUniforms, changed: compare(changed, fresh), afterFeatures, magma: compare(magma, freshMagma), refused };
}

/** Pixels of a render target. */
function readTarget(target: THREE.RenderTarget, w: number, h: number): Uint8Array {
  const px = new Uint8Array(w * h * 4);
  renderer.readRenderTargetPixels(target as THREE.WebGLRenderTarget, 0, 0, w, h, px);
  return px;
}

/** A tileable wall's period baked with origin 0 and with origin half a period on: the second is the first rolled (no seam where it wraps). */
function bakedSeam() {
  const o = { seed: 7, colors: 4, maxLine: 3, tileable: { width: 8, height: 8 }, size: 64 } as const;
  const a = bakeWallTextures(renderer, o), b = bakeWallTextures(renderer, { ...o, origin: [4, 0] });
  const pa = readTarget(a.targets.albedo, 64, 64), pb = readTarget(b.targets.albedo, 64, 64);
  const rolled = new Uint8Array(pa.length);
  for (let y = 0; y < 64; y++) for (let x = 0; x < 64; x++) for (let c = 0; c < 4; c++) rolled[4 * (y * 64 + x) + c] = pa[4 * (y * 64 + ((x + 32) % 64)) + c]!;
  // Across the wrap (last column to first) against inside (column 31 to 32): mean steps.
  const step = (x0: number, x1: number) => {
    let s = 0;
    for (let y = 0; y < 64; y++) for (let c = 0; c < 3; c++) s += Math.abs(pa[4 * (y * 64 + x0) + c]! - pa[4 * (y * 64 + x1) + c]!);
    return s / 192;
  };
  const wrap = [a.albedo.wrapS, a.albedo.wrapT].every((w) => w === THREE.RepeatWrapping), mipmapped = a.albedo.generateMipmaps && a.albedo.minFilter === THREE.LinearMipmapLinearFilter;
  const targets = (Object.keys(a.targets) as (keyof typeof a.targets)[]).every((k) => a.targets[k].texture === a[k]);
  a.dispose(), b.dispose();
  return { rolled: compare(rolled, pb, 1), wrapStep: step(63, 0), insideStep: step(31, 32), wrap, mipmapped, targets };
}

/**
 * A plane dressed with the baked maps against wallMaterial on the same plane, one texel
 * per pixel, lit by both lights or by the ambient alone (three's aoMap dims only the
 * ambient light, wallMaterial's occlusion all of it).
 */
function bakedAgainstMaterial(shading: 'castle' | 'magma', ambientOnly: boolean) {
  const o = { seed: 11, colors: 5, maxLine: 4, shading, origin: [20, -6] as [number, number] };
  const baked = bakeWallTextures(renderer, { ...o, cells: [8 / presets[shading].aspect, 8], size: 64 });
  const a = plane(new THREE.MeshStandardMaterial(baked.parameters), undefined, ambientOnly);
  const b = plane(wallMaterial({ ...o, scale: 8 }), undefined, ambientOnly);
  baked.dispose();
  return compare(a, b, 8);
}

/**
 * The baked albedo (64 x 64 texels, castle at 8 texels per cell) drawn unlit onto 8 x 8
 * pixels: with mipmaps each pixel is about its 8 x 8 block's mean (in sRGB bytes: the
 * mean is taken of the stored bytes, the GPU's of linear values, near enough for this
 * check); point-sampling the base level would show single texels.
 */
function bakedMipmaps() {
  const baked = bakeWallTextures(renderer, { seed: 4, cells: [8, 8], size: 64 });
  const texels = readTarget(baked.targets.albedo, 64, 64);
  const small = draw([new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.MeshBasicMaterial({ map: baked.albedo }))], ortho(1, 1), 8, 8);
  const { means, centres } = blocks(texels, 64, 64, 8);
  baked.dispose();
  return { againstMeans: compare(small, means).mean, againstTexels: compare(centres, means).mean };
}

/**
 * Frame times (ms, each from the draw to a 1-pixel read-back) of one scene, a box and a
 * sphere filling a w x h view, in each mapping: `frames` frames each, interleaved, after
 * one to compile. The sphere weighs every projection mix of 'triplanar'; the box's faces
 * draw one.
 */
function mappingMs(w: number, h: number, frames: number): Record<string, number[]> {
  renderer.setSize(w, h);
  const scenes = (['uv', 'world', 'triplanar'] as const).map((mapping) => {
    const scene = new THREE.Scene();
    const material = wallMaterial({ seed: 3, scale: 6, mapping });
    const box = new THREE.Mesh(new THREE.BoxGeometry(1.2, 1.2, 1.2), material);
    box.position.set(-0.8, 0, 0);
    box.rotation.set(0.5, 0.7, 0);
    const sphere = new THREE.Mesh(new THREE.SphereGeometry(0.75, 48, 24), material);
    sphere.position.set(0.8, 0, 0);
    const light = new THREE.DirectionalLight(0xffffff, 2);
    light.position.set(-1, 1.5, 2);
    scene.add(box, sphere, light, new THREE.AmbientLight(0xffffff, 0.5));
    return { mapping, scene };
  });
  const camera = ortho((1.6 * w) / h, 1.6);
  return interleavedMs(scenes.map((s) => ({ name: s.mapping, scene: s.scene, camera })), frames);
}

/**
 * Frame times (ms, each from the draw to a 1-pixel read-back) of each named scene,
 * `frames` frames each, interleaved so that drift hits them alike, after one to compile.
 */
function interleavedMs(scenes: { name: string; scene: THREE.Scene; camera: THREE.Camera }[], frames: number): Record<string, number[]> {
  const gl = renderer.getContext();
  const one = new Uint8Array(4);
  const out: Record<string, number[]> = Object.fromEntries(scenes.map((s) => [s.name, []]));
  for (let f = -1; f < frames; f++) {
    for (const s of scenes) {
      const t = performance.now();
      renderer.render(s.scene, s.camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
      if (f >= 0) out[s.name]!.push(performance.now() - t);
    }
  }
  return out;
}

/**
 * The textures renderer.info counts while a game changes and bakes tileable walls: at
 * the start, after three bakes of a tileable period each disposed, and after 100
 * setWall changes of the period (each drawn), the material disposed.
 */
function textureCounts(): { start: number; afterBakes: number; during: number; afterChanges: number } {
  const textures = () => renderer.info.memory.textures;
  const camera = ortho(1, 1);
  // What the renderer makes once for itself (three's own lookup tables) is counted first.
  const warm = wallMaterial({ seed: 3 });
  draw([new THREE.Mesh(new THREE.PlaneGeometry(2, 2), warm)], camera, 8, 8);
  warm.dispose();
  const start = textures();
  for (let k = 0; k < 3; k++) bakeWallTextures(renderer, { seed: 3, tileable: { width: 8, height: 6 }, size: 16 }).dispose();
  const afterBakes = textures();
  const m = wallMaterial({ seed: 3, tileable: { width: 8, height: 8 } });
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), m);
  let during = 0;
  for (let k = 0; k < 100; k++) {
    m.setWall({ tileable: k % 3 === 2 ? null : { width: 8 + 2 * (k % 5), height: 8 } });
    draw([plane], camera, 8, 8);
    during = Math.max(during, textures());
  }
  m.dispose();
  plane.geometry.dispose();
  return { start, afterBakes, during, afterChanges: textures() };
}

/**
 * The programs a bake leaves compiled (their ids), after a first bake and after a second
 * of the same kind with another seed; then what a bake on a lost context says.
 */
async function bakePrograms(): Promise<{ before: string; first: string; second: string; lost: string; lostAsync: string }> {
  const ids = () => renderer.info.programs!.map((p) => p.id).join(',');
  const before = ids();
  bakeWallTextures(renderer, { seed: 3, size: 16 }).dispose();
  const first = ids();
  bakeWallTextures(renderer, { seed: 4, size: 16, origin: [8, 2] }).dispose();
  const second = ids();
  const lose = renderer.getContext().getExtension('WEBGL_lose_context')!;
  lose.loseContext();
  let lost = 'baked';
  try {
    bakeWallTextures(renderer, { seed: 3, size: 16 });
  } catch (e) {
    lost = String(e);
  }
  const lostAsync = await bakeWallTexturesAsync(renderer, { seed: 3, size: 16 }).then(() => 'baked', (e) => String(e));
  return { before, first, second, lost, lostAsync };
}

/** Bytes that differ between two read-backs. */
const differing = (a: Uint8Array, b: Uint8Array) => a.reduce((n, v, k) => n + (v !== b[k] ? 1 : 0), 0);

/**
 * bakeWallTexturesAsync against bakeWallTextures of the same options: the bytes of the
 * 8-bit maps that differ, and of the albedo minified (its mipmaps); the slices it took
 * (sliceMs so small every slice shrinks to the least), whether the game's own target was
 * back at each, and a game baking another seed of the same kind between slices (the
 * kept programs' uniforms written again). Then a bake aborted part way (what it rejects
 * with, the textures left), and a bad sliceMs.
 */
async function slicedBake() {
  const o = { seed: 5, colors: 5, maxLine: 3, cells: [9, 7], size: [80, 60] } as const;
  const maps = ['albedo', 'normal', 'roughness'] as const;
  const read = (b: { targets: Record<(typeof maps)[number], THREE.RenderTarget> }) => maps.map((m) => readTarget(b.targets[m], 80, 60));
  const minified = (t: THREE.Texture) => draw([new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.MeshBasicMaterial({ map: t }))], ortho(1, 1), 12, 10);
  const now = bakeWallTextures(renderer, o);
  const game = new THREE.WebGLRenderTarget(4, 4);
  renderer.setRenderTarget(game);
  const progress: number[] = [];
  let restored = true;
  const sliced = await bakeWallTexturesAsync(renderer, {
    ...o, sliceMs: 0.001,
    onProgress: (done) => {
      progress.push(done);
      restored &&= renderer.getRenderTarget() === game;
      if (progress.length % 7 === 0) bakeWallTextures(renderer, { ...o, seed: 100 + progress.length }).dispose();
    },
  });
  renderer.setRenderTarget(null);
  const texels = read(now).map((a, k) => differing(a, read(sliced)[k]!));
  const mipmaps = differing(minified(now.albedo), minified(sliced.albedo));
  now.dispose();
  sliced.dispose();
  const start = renderer.info.memory.textures;
  const stop = new AbortController();
  let aborted = 'finished';
  try {
    await bakeWallTexturesAsync(renderer, { ...o, sliceMs: 0.001, signal: stop.signal, onProgress: (done) => void (done > 0.3 && stop.abort(new Error('the player left'))) });
  } catch (e) {
    aborted = String(e);
  }
  const left = renderer.info.memory.textures - start;
  const bad = await bakeWallTexturesAsync(renderer, { ...o, sliceMs: 0 }).then(() => 'baked', (e) => String(e));
  game.dispose();
  return { texels, mipmaps, slices: progress.length, increasing: progress.every((d, k) => k === 0 || d > progress[k - 1]!), last: progress.at(-1), restored, aborted, left, bad };
}

/**
 * A game's frames while a bake of `size` x `size` texels draws: a small scene rendered
 * to the canvas and one pixel read back (so a frame waits for the GPU as a game's does)
 * at each animation frame. The longest frame (ms, from one frame's start to the next's),
 * the median, the frames, and the bake's whole time, for the bake drawn at once
 * (bakeWallTextures) or in slices (bakeWallTexturesAsync); a new seed each call, so its
 * programs are compiled before (a first bake of the kind).
 */
async function bakeFrames(size: number, sliced: boolean, seed: number) {
  const gl = renderer.getContext();
  const scene = new THREE.Scene().add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), new THREE.MeshBasicMaterial({ color: 0x808080 })));
  const camera = ortho(1, 1), px = new Uint8Array(4);
  renderer.setSize(64, 64);
  bakeWallTextures(renderer, { seed, size: 8 }).dispose();
  const starts: number[] = [];
  let running = true;
  const frame = () => {
    starts.push(performance.now());
    renderer.render(scene, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    if (running) requestAnimationFrame(frame);
  };
  const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  requestAnimationFrame(frame);
  await nextFrame();
  await nextFrame();
  const t0 = performance.now(), first = starts.length;
  const baked = sliced ? await bakeWallTexturesAsync(renderer, { seed, size }) : bakeWallTextures(renderer, { seed, size });
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  const total = performance.now() - t0;
  await nextFrame();
  await nextFrame();
  running = false;
  baked.dispose();
  const frames = starts.slice(first - 1).map((t, k, a) => (k + 1 < a.length ? a[k + 1]! - t : 0)).slice(0, -1);
  const sorted = [...frames].sort((a, b) => a - b);
  return { longest: sorted.at(-1)!, median: sorted[Math.floor(sorted.length / 2)]!, frames: frames.length, total };
}

/** How long each of `n` bakes of the same kind (other seeds) takes, ms, from the call to a finished GPU: the first compiles, the others should not. */
function bakeMs(n: number): number[] {
  const gl = renderer.getContext();
  return Array.from({ length: n }, (_, k) => {
    const t0 = performance.now();
    bakeWallTextures(renderer, { seed: 10 + k, size: 64 }).dispose();
    gl.finish();
    return performance.now() - t0;
  });
}

/**
 * The hole-shadow scene (pages/shadows.ts) on WebGLRenderer: the ground's red under a
 * directional and a point light, with three's own depth materials, with
 * wallShadowMaterials, and with them on a wall first drawn with no openings that setWall
 * then lays around the hole (other defines: the shadow materials compile again); uv and
 * world mappings.
 */
function holeShadows() {
  renderer.setSize(SIDE, SIDE);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.BasicShadowMap;
  const out: Record<string, HoleShadow> = {};
  for (const mapping of ['uv', 'world'] as const) {
    for (const kind of ['directional', 'point'] as const) {
      for (const how of ['three', 'wall', 'opened'] as const) {
        const openings = how === 'opened' ? null : HOLED;
        const material = wallMaterial(mapping === 'uv' ? { openings, seed: 5, scale: 4, origin: [-2, 0] } : { openings, seed: 5, mapping, scale: 1 });
        const { scene, wall, light, camera, read } = holeScene(material, new THREE.MeshLambertMaterial({ color: 0xffffff }), kind);
        if (how !== 'three') Object.assign(wall, wallShadowMaterials(material));
        renderer.render(scene, camera);
        if (how === 'opened') {
          material.setWall({ openings: HOLED });
          renderer.render(scene, camera);
        }
        const gl = renderer.getContext(), px = new Uint8Array(SIDE * SIDE * 4);
        gl.readPixels(0, 0, SIDE, SIDE, gl.RGBA, gl.UNSIGNED_BYTE, px);
        out[`${mapping} ${kind} ${how}`] = read(px);
        material.dispose();
        light.shadow.map?.dispose();
      }
    }
  }
  renderer.shadowMap.enabled = false;
  return out;
}

/**
 * The hole-shadow scene seen from in front, at w x h, as a PNG data URL: the wall's shadow
 * with three's own depth materials (left) and with wallShadowMaterials (right), castle,
 * the sun behind the wall, so that its shadow falls towards the viewer.
 */
function holeShadowPicture(w: number, h: number): string {
  const canvas = document.createElement('canvas');
  Object.assign(canvas, { width: 2 * w, height: h });
  const out = canvas.getContext('2d')!;
  renderer.setSize(w, h);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFSoftShadowMap;
  for (const [k, open] of [false, true].entries()) {
    const material = wallMaterial({ openings: HOLED, seed: 5, scale: 4, origin: [-2, 0] });
    const { scene, wall, light } = holeScene(material, new THREE.MeshStandardMaterial({ color: 0xd8d2c4, roughness: 0.9 }), 'directional');
    if (open) Object.assign(wall, wallShadowMaterials(material));
    light.position.set(2.5, 4, -5);
    scene.add(new THREE.HemisphereLight(0xdde6f0, 0x807060, 1.5));
    scene.background = new THREE.Color(0x9fb4c8);
    const camera = new THREE.PerspectiveCamera(45, w / h, 0.1, 50);
    camera.position.set(1.5, 3.2, 7.5);
    camera.lookAt(-0.4, 0.9, -1.5);
    renderer.render(scene, camera);
    out.drawImage(renderer.domElement, k * w, 0, w, h);
    material.dispose();
    light.shadow.map?.dispose();
  }
  renderer.shadowMap.enabled = false;
  return canvas.toDataURL('image/png');
}

/** Pictures side by side, each of `mesh` alone (its material disposed after) under a sun from `sun` and a sky, from `eye` towards the origin. */
function panels(w: number, h: number, shots: { mesh: THREE.Mesh; sun: [number, number, number]; eye: [number, number, number]; at?: [number, number, number] }[], columns = shots.length): string {
  const canvas = document.createElement('canvas');
  Object.assign(canvas, { width: columns * w, height: Math.ceil(shots.length / columns) * h });
  const out = canvas.getContext('2d')!;
  renderer.setSize(w, h);
  for (const [k, { mesh, sun, eye, at = [0, 0, 0] as [number, number, number] }] of shots.entries()) {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x9fb4c8);
    scene.add(mesh);
    const light = new THREE.DirectionalLight(0xffffff, 2.2);
    light.position.set(...sun);
    scene.add(light, new THREE.HemisphereLight(0xdde6f0, 0x807060, 1.2));
    const camera = new THREE.PerspectiveCamera(40, w / h, 0.1, 50);
    camera.position.set(...eye);
    camera.lookAt(...at);
    renderer.render(scene, camera);
    out.drawImage(renderer.domElement, (k % columns) * w, Math.floor(k / columns) * h, w, h);
    (mesh.material as THREE.Material).dispose();
  }
  return canvas.toDataURL('image/png');
}

/**
 * A box turned on three axes, drawn with 'triplanar', 'world' and 'box' side by side
 * (docs/gallery/box-mapping.png): a second projection's ghost lines, slanted bricks, and
 * the box's own courses.
 */
function boxMappingPicture(w: number, h: number): string {
  return panels(w, h, (['triplanar', 'world', 'box'] as const).map((mapping) => {
    const box = new THREE.Mesh(new THREE.BoxGeometry(2, 1.2, 1.2), wallMaterial({ seed: 6, scale: 5, mapping, shading: 'castle' }));
    box.rotation.set(0.3, 0.6, 0.12);
    return { mesh: box, sun: [-2, 4, 5], eye: [0.6, 0.9, 3.6] };
  }));
}

/**
 * A round tower (docs/gallery/cylinder-mapping.png), its period's ends turned towards the
 * camera, in 'cylinder' (the period of the circumference, 2 round(pi r scale / aspect)
 * cells, once round) and in 'world' beside it; then the cylinder from twice as far.
 */
function cylinderPicture(w: number, h: number): string {
  const radius = 1, scale = 4, round = 2 * Math.round((Math.PI * radius * scale) / presets.castle.aspect);
  return panels(w, h, ([['cylinder', 4.2], ['world', 4.2], ['cylinder', 8.4]] as const).map(([mapping, distance]) => {
    const material = wallMaterial({ seed: 11, scale, mapping, shading: 'castle', ...(mapping === 'cylinder' ? { tileable: { width: round, height: 16 } } : {}) });
    const tower = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 3, 96, 1, true), material);
    // The period's ends (the angle's +-pi) face the camera.
    tower.rotation.y = Math.PI;
    return { mesh: tower, sun: [-3, 3, 4], eye: [0, 0.3, distance] };
  }));
}

/** A long wall (world mapping, 4 cell heights a metre) and where the camera looks at it from, `distance` m off along a ray 72 degrees from its normal, for parallaxPicture and parallaxMs. */
function grazingWall(material: THREE.Material, distance: number): { mesh: THREE.Mesh; sun: [number, number, number]; eye: [number, number, number]; at: [number, number, number] } {
  const wall = new THREE.Mesh(new THREE.PlaneGeometry(80, 12), material);
  const a = (72 * Math.PI) / 180;
  return { mesh: wall, sun: [-4, 3, 2.5], eye: [distance * Math.sin(a), 0.25, distance * Math.cos(a)], at: [0, 0, 0] };
}

/**
 * A wall seen along its face from near (0.8 m), middle (2.5 m) and far (8 m), without
 * parallax (top row) and with it (depth 0.15, 12 steps; bottom row): docs/gallery/parallax.png.
 */
function parallaxPicture(w: number, h: number): string {
  const shots = ([null, { depth: 0.15, steps: 12 }] as const).flatMap((parallax) =>
    [0.8, 2.5, 8].map((d) => grazingWall(wallMaterial({ seed: 6, scale: 4, mapping: 'world', shading: 'castle', parallax }), d)));
  return panels(w, h, shots, 3);
}

/**
 * Frame times (ms, each from the draw to a 1-pixel read-back) of the grazing wall at
 * 2.5 m filling a w x h view, without parallax and with 4, 8 and 16 steps: `frames`
 * frames each, interleaved, after one to compile.
 */
function parallaxMs(w: number, h: number, frames: number): Record<string, number[]> {
  renderer.setSize(w, h);
  const scenes = ([0, 4, 8, 16] as const).map((steps) => {
    const shot = grazingWall(wallMaterial({ seed: 6, scale: 4, mapping: 'world', parallax: steps ? { depth: 0.15, steps } : null }), 2.5);
    const scene = new THREE.Scene();
    const light = new THREE.DirectionalLight(0xffffff, 2);
    light.position.set(...shot.sun);
    scene.add(shot.mesh, light, new THREE.AmbientLight(0xffffff, 0.5));
    const camera = new THREE.PerspectiveCamera(40, w / h, 0.1, 50);
    camera.position.set(...shot.eye);
    camera.lookAt(...shot.at);
    return { name: steps ? `${steps} steps` : 'no parallax', scene, camera };
  });
  return interleavedMs(scenes, frames);
}

Object.assign(window, { gamesTest: { bakeMs, bakeFrames, bakePrograms, slicedBake, textureCounts, revision: THREE.REVISION, mappingMs, bakedMipmaps, clones, worldView, worldIgnoresUvs, instances, triplanarBox, squareCells, bases, chained, live, bakedSeam, bakedAgainstMaterial, holeShadows, holeShadowPicture, boxMappingPicture, cylinderPicture, parallaxPicture, parallaxMs, ready: true } });
