// three.js harness: the wall materials on a plane that fills an orthographic view, so
// pixel (px, py) shows uv ((px + 0.5) / size, (py + 0.5) / size), compared with the core.
import * as THREE from 'three';
import { createTileableWall, createWall, door, windowOpening, type OpeningOptions } from 'stochastic-wall';
import { marchedBrick, parallaxTally, type ParallaxTally } from './march.js';
import { bakeWallTextures, wallMeshPoint, wallMaterial, wallShaderMaterial, wallPoint, wallWorldPoint, type WallMaterialOptions } from 'stochastic-wall/three';

const SIZE = 64;
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(SIZE, SIZE);
document.body.append(renderer.domElement);
const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
camera.position.z = 2;

function draw(material: THREE.Material): Uint8Array {
  return drawMesh(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
}

/** `mesh` (facing the camera, at z = 0) drawn lit through `view`, its pixels read back. */
function drawMesh(mesh: THREE.Mesh, view: THREE.Camera = camera): Uint8Array {
  const scene = new THREE.Scene();
  scene.add(mesh);
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(-1, 1, 2);
  scene.add(light, new THREE.AmbientLight(0xffffff, 0.5));
  renderer.render(scene, view);
  const gl = renderer.getContext();
  const px = new Uint8Array(SIZE * SIZE * 4);
  gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);

/** The 'uv' view of wallShaderMaterial against the core's u, v at every pixel centre. */
function uvView(options: WallMaterialOptions): { checked: number; bad: number; first: string } {
  const px = draw(wallShaderMaterial({ ...options, view: 'uv' }));
  const wall = createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  let bad = 0, first = '';
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const b = wall.brickAt(...wallPoint({ x: (x + 0.5) / SIZE, y: (y + 0.5) / SIZE }, options));
    const k = 4 * (y * SIZE + x);
    if (Math.abs(px[k]! - byte(b.u)) > 1 || Math.abs(px[k + 1]! - byte(b.v)) > 1) {
      if (!bad) first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}`;
      bad++;
    }
  }
  return { checked: SIZE * SIZE, bad, first };
}

/**
 * Mapping 'box' on a plane turned in its own plane, scaled and moved: the 'uv' view
 * against the core's u, v at every pixel centre's frame point (wallMeshPoint), those off
 * it on a line counted apart (online), and the
 * share of pixels that 'world' draws otherwise on the same mesh (its bricks do not turn).
 */
function boxView(options: WallMaterialOptions & { turn: number; scale3: [number, number, number] }): { checked: number; bad: number; first: string; online: number; differFromWorld: number } {
  const { turn, scale3, ...o } = options;
  const mesh = (material: THREE.Material) => {
    const m = new THREE.Mesh(new THREE.PlaneGeometry(8, 8), material);
    m.rotation.z = turn;
    m.scale.set(...scale3);
    m.position.set(0.3, -0.2, 0);
    m.updateMatrixWorld();
    return m;
  };
  const place = { ...o, mapping: 'box' as const };
  const frame = mesh(new THREE.MeshBasicMaterial()).matrixWorld;
  const px = drawMesh(mesh(wallShaderMaterial({ ...place, view: 'uv' })));
  const world = drawMesh(mesh(wallShaderMaterial({ ...place, mapping: 'world', view: 'uv' })));
  const wall = createWall({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  let bad = 0, first = '', differ = 0, online = 0;
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const at = { x: -1 + (2 * (x + 0.5)) / SIZE, y: -1 + (2 * (y + 0.5)) / SIZE, z: 0 };
    const b = wall.brickAt(...wallMeshPoint(at, { x: 0, y: 0, z: 1 }, frame, place));
    const k = 4 * (y * SIZE + x);
    if (Math.abs(px[k]! - world[k]!) > 1 || Math.abs(px[k + 1]! - world[k + 1]!) > 1) differ++;
    // The rasteriser snaps the turned plane's vertices to its subpixel grid, which moves
    // what it interpolates by up to a few hundredths of a pixel ('world' on the same mesh
    // moves alike; on the pixel grid, at rest, both are exact): u, v within 4 levels, and
    // a centre that close to a line may fall either side.
    if (Math.abs(px[k]! - byte(b.u)) > 4 || Math.abs(px[k + 1]! - byte(b.v)) > 4) {
      if (b.distance < 0.02) online++;
      else if (!bad++) first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}, ${b.distance} cells from a side`;
    }
  }
  return { checked: SIZE * SIZE, bad, first, online, differFromWorld: differ / (SIZE * SIZE) };
}

/**
 * Mapping 'cylinder' on a column turned half round, so that the period's ends meet in the
 * middle of the view: the 'uv' view against the core's tileable wall at every pixel
 * centre the column covers, the wall point from three's own raycast (the facet it hits)
 * through wallMeshPoint; those off it on a line counted apart (online), and the pixels
 * within a cell of where the ends meet (seam).
 */
function cylinderView(options: WallMaterialOptions & { tileable: { width: number; height: number } }): { checked: number; bad: number; first: string; online: number; seam: number } {
  const column = (material: THREE.Material) => {
    const m = new THREE.Mesh(new THREE.CylinderGeometry(0.8, 0.8, 2.2, 96, 1, true), material);
    m.rotation.y = Math.PI;
    m.position.set(0.05, 0, 0);
    m.updateMatrixWorld();
    return m;
  };
  // Point samples: filtered, the 'uv' view is the mean of the probes along a slanted
  // pixel's footprint, which straddles a joint up to a third of a cell from it.
  const place = { ...options, mapping: 'cylinder' as const, antialias: false };
  const probe = column(new THREE.MeshBasicMaterial({ side: THREE.DoubleSide }));
  renderer.setClearAlpha(0);
  const px = drawMesh(column(wallShaderMaterial({ ...place, view: 'uv' })));
  const wall = createTileableWall({ ...options.tileable, seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  const ray = new THREE.Raycaster();
  let bad = 0, first = '', online = 0, checked = 0, seam = 0;
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    ray.setFromCamera(new THREE.Vector2((2 * (x + 0.5)) / SIZE - 1, (2 * (y + 0.5)) / SIZE - 1), camera);
    const hit = ray.intersectObject(probe)[0];
    const k = 4 * (y * SIZE + x);
    const normal = hit?.face!.normal.clone().transformDirection(probe.matrixWorld);
    // Towards the silhouette the slant magnifies the rasteriser's subpixel error (as on
    // boxView's plane) past the tolerance: the facets within 70 degrees of the view only.
    if (!hit || Math.abs(normal!.z) < 0.34) continue;
    checked++;
    const at = wallMeshPoint(hit.point, normal!, probe.matrixWorld, place);
    // Pixels whose centre lies within a cell of where the period's ends meet (x = origin +- width / 2).
    if (Math.abs(Math.abs(at[0] - (place.origin?.[0] ?? 0)) - options.tileable.width / 2) < 1) seam++;
    const b = wall.brickAt(...at);
    if (Math.abs(px[k]! - byte(b.u)) > 4 || Math.abs(px[k + 1]! - byte(b.v)) > 4) {
      if (b.distance < 0.02) online++;
      else if (!bad++) first = `pixel (${x}, ${y}): got ${px[k]}, ${px[k + 1]} want ${byte(b.u)}, ${byte(b.v)}, ${b.distance} cells from a side`;
    }
  }
  renderer.setClearAlpha(1);
  return { checked, bad, first, online, seam };
}

/**
 * Parallax on a plane tilted away under a perspective camera: the 'uv' view (point
 * sampled) against the march done in float64 from the core's bricks (pages/march.ts) at
 * every pixel centre the plane covers, the ray from three's raycast, the wall point from wallPoint.
 */
function parallaxView(options: WallMaterialOptions & { tilt: number; depth: number; steps: number }): ParallaxTally {
  const { tilt, depth, steps, ...o } = options;
  const eye = new THREE.PerspectiveCamera(50, 1, 0.1, 20);
  eye.position.set(0, 0, 2.2);
  eye.updateMatrixWorld();
  const plane = (material: THREE.Material) => {
    const m = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
    m.rotation.x = tilt;
    m.updateMatrixWorld();
    return m;
  };
  const place = { ...o, antialias: false };
  const probe = plane(new THREE.MeshBasicMaterial());
  const px = drawMesh(plane(wallShaderMaterial({ ...place, view: 'uv', parallax: { depth, steps } })), eye);
  const flat = drawMesh(plane(wallShaderMaterial({ ...place, view: 'uv' })), eye);
  const wall = createWall({ seed: o.seed, colors: o.colors, maxLine: o.maxLine });
  const axis = (x: number, y: number, z: number) => new THREE.Vector3(x, y, z).transformDirection(probe.matrixWorld).toArray();
  // The plane's uv runs once across its 2 units: st's gradients are equal, along its x and y.
  const axes = [axis(1, 0, 0), axis(0, 1, 0)] as const, n = axis(0, 0, 1);
  const ray = new THREE.Raycaster();
  return parallaxTally(px, flat, SIZE, (x, y) => {
    ray.setFromCamera(new THREE.Vector2((2 * (x + 0.5)) / SIZE - 1, (2 * (y + 0.5)) / SIZE - 1), eye);
    const hit = ray.intersectObject(probe)[0];
    return hit ? marchedBrick(wall, wallPoint(hit.uv!, place), ray.ray.direction.clone().negate().toArray(), n, axes, { depth, steps }) : null;
  });
}

/**
 * The lit MeshStandardMaterial: mortar pixels (core distance under the mortar width) are
 * darker than stone pixels, and stone pixels of one brick share their hue.
 */
function lit(options: WallMaterialOptions): { mortar: number; stone: number; errors: string } {
  const px = draw(wallMaterial(options));
  const wall = createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine });
  let m = 0, mn = 0, s = 0, sn = 0;
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const b = wall.brickAt(...wallPoint({ x: (x + 0.5) / SIZE, y: (y + 0.5) / SIZE }, options));
    const k = 4 * (y * SIZE + x), l = px[k]! + px[k + 1]! + px[k + 2]!;
    if (b.distance < 0.01) (m += l), mn++;
    else if (b.distance > 0.25) (s += l), sn++;
  }
  const gl = renderer.getContext();
  return { mortar: m / mn, stone: s / sn, errors: String(gl.getError()) };
}

function badOptions(): string[] {
  return [{ scale: 0 }, { shading: { mortarWidth: 1 } }, { shading: 'marble' }, { origin: [0.5, 0] }, { colours: 4 }, { seed: null }, { antialias: 'no' }, { samples: 0 }, { anisotropy: 17 }, { samples: 2.5 }].map((o) => {
    try {
      wallMaterial(o as never);
      return 'no error';
    } catch (e) {
      return `${(e as Error).name}: ${(e as Error).message}`;
    }
  });
}

/**
 * A wall of many cells per pixel drawn filtered and point-sampled: the share of pixels
 * that differ, and the mean absolute difference between neighbouring pixels of each
 * (point samples alias: neighbours jump between stone and mortar).
 */
function antialiasing(): { differ: number; roughFiltered: number; roughPoint: number } {
  const a = draw(wallMaterial({ seed: 5, scale: 120 })), b = draw(wallMaterial({ seed: 5, scale: 120, antialias: false }));
  let differ = 0, ra = 0, rb = 0;
  for (let k = 0; k < a.length; k += 4) if (a[k] !== b[k]) differ++;
  for (let k = 4; k < a.length; k += 4) (ra += Math.abs(a[k]! - a[k - 4]!)), (rb += Math.abs(b[k]! - b[k - 4]!));
  return { differ: differ / (a.length / 4), roughFiltered: ra / (a.length / 4), roughPoint: rb / (a.length / 4) };
}

/** A facade in the w x 8 cells the plane shows from (x, y): a door with quoins, a window with its sill, a set plaque, small openings overlapping. */
function facade(x: number, y: number, w: number): OpeningOptions[] {
  return [
    ...door({ x: x + 0.15 * w, y: y + 0.1, width: 0.25 * w, height: 4.3, jambs: true }),
    ...windowOpening({ x: x + 0.6 * w, y: y + 3.1, width: 0.25 * w, height: 1.6 }),
    { x0: x + 0.2 * w, y0: y + 5.6, x1: x + 0.7 * w, y1: y + 6.5, kind: 'stone' },
    { x0: x + 0.55 * w, y0: y + 0.6, x1: x + 0.8 * w, y1: y + 1.9 },
    { x0: x + 0.7 * w, y0: y + 1.2, x1: x + 0.95 * w, y1: y + 2.4, kind: 'stone' },
    { x0: x + 0.08 * w, y0: y + 6.9, x1: x + 0.12 * w, y1: y + 7.05 },
  ];
}

/**
 * A wall laid around a facade drawn by each consumer, against the core at every pixel
 * (texel) centre: wallShaderMaterial's 'uv' and 'bricks' views and the lit wallMaterial
 * discard the holes (the clear colour, alpha 0, shows) and draw the pieces elsewhere;
 * the baked albedo's alpha is 0 in the holes, 1 elsewhere.
 */
function laid(options: WallMaterialOptions & { origin: [number, number] }): Record<string, { checked: number; bad: number; first: string; holes: number }> {
  const aspect = wallPoint({ x: 1, y: 0 }, { ...options, origin: [0, 0] })[0] / 8;
  const [ox, oy] = options.origin, w = 8 * aspect;
  const wall = createWall({ seed: options.seed, colors: options.colors, maxLine: options.maxLine, openings: facade(ox, oy, w) });
  const o = { ...options, scale: 8, openings: wall };
  // Cleared transparent: a discarded fragment shows alpha 0.
  renderer.setClearAlpha(0);
  const out: Record<string, { checked: number; bad: number; first: string; holes: number }> = {};
  const check = (name: string, px: Uint8Array, want: (b: ReturnType<typeof wall.brickAt>, k: number) => string | null, place: WallMaterialOptions = o) => {
    let bad = 0, first = '', holes = 0;
    for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
      // The plane spans world [-1, 1]^2 facing +z, its UVs [0, 1]^2.
      const at = (place.mapping ?? 'uv') === 'uv' ? wallPoint({ x: (x + 0.5) / SIZE, y: (y + 0.5) / SIZE }, place) : wallWorldPoint({ x: -1 + (2 * (x + 0.5)) / SIZE, y: -1 + (2 * (y + 0.5)) / SIZE, z: 0 }, { x: 0, y: 0, z: 1 }, place);
      const b = wall.brickAt(...at);
      const k = 4 * (y * SIZE + x);
      if (b.kind === 'hole') holes++;
      const wrong = b.kind === 'hole' ? (px[k + 3] === 0 ? null : `alpha ${px[k + 3]} in a hole`) : px[k + 3] !== 255 ? `alpha ${px[k + 3]} on stone` : want(b, k);
      if (wrong && !bad++) first = `pixel (${x}, ${y}): ${wrong}`;
    }
    out[name] = { checked: SIZE * SIZE, bad, first, holes };
  };
  const uv = draw(wallShaderMaterial({ ...o, view: 'uv' }));
  check('uv', uv, (b, k) => (Math.abs(uv[k]! - byte(b.u)) > 1 || Math.abs(uv[k + 1]! - byte(b.v)) > 1 ? `got ${uv[k]}, ${uv[k + 1]} want ${byte(b.u)}, ${byte(b.v)}` : null));
  const bricks = draw(wallShaderMaterial({ ...o, view: 'bricks' }));
  const colourOf = new Map<string, number>();
  check('bricks', bricks, (b, k) => {
    const rgb = (bricks[k]! << 16) | (bricks[k + 1]! << 8) | bricks[k + 2]!, key = `${b.id}/${b.piece}`;
    if (!colourOf.has(key)) colourOf.set(key, rgb);
    return colourOf.get(key) === rgb ? null : `piece ${key} in two colours`;
  });
  // Pieces of one stone get colours of their own (their own random values).
  if (new Set(colourOf.values()).size < 0.8 * colourOf.size) out.bricks!.bad++;
  check('lit', draw(wallMaterial(o)), () => null);
  // The world and triplanar mappings (a plane facing +z: one projection weighs) at 4 cell heights a unit, the same 8 x 8 cells from the origin.
  const worldOrigin: [number, number] = [ox + Math.round(w / 2), oy + 4];
  for (const mapping of ['world', 'triplanar'] as const) {
    const place = { ...o, mapping, scale: 4, origin: worldOrigin };
    check(mapping, draw(wallMaterial(place)), () => null, place);
  }
  const baked = bakeWallTextures(renderer, { seed: options.seed, colors: options.colors, maxLine: options.maxLine, origin: options.origin, cells: [w, 8], size: SIZE, openings: wall });
  const albedo = new Uint8Array(4 * SIZE * SIZE);
  renderer.readRenderTargetPixels(baked.targets.albedo as THREE.WebGLRenderTarget, 0, 0, SIZE, SIZE, albedo);
  check('baked', albedo, () => null);
  out.baked!.bad += baked.parameters.alphaTest === 0.5 ? 0 : 1;
  baked.dispose();
  // One period of a tileable wall laid around openings (two across its sides): seamless, its holes alpha 0.
  const period = { width: 8, height: 8 };
  const tile = createTileableWall({ ...period, seed: options.seed, colors: options.colors, maxLine: options.maxLine, openings: [...door({ x: 1, y: 0.5, width: 1.5, height: 3.5 }), { x0: 6.5, y0: 5, x1: 8, y1: 6.5 }, { x0: 0, y0: 5.25, x1: 0.75, y1: 6.25, kind: 'stone' }] });
  const tiled = bakeWallTextures(renderer, { seed: options.seed, colors: options.colors, maxLine: options.maxLine, tileable: period, openings: tile, size: SIZE });
  renderer.readRenderTargetPixels(tiled.targets.albedo as THREE.WebGLRenderTarget, 0, 0, SIZE, SIZE, albedo);
  let bad = 0, holes = 0, first = '';
  for (let y = 0; y < SIZE; y++) for (let x = 0; x < SIZE; x++) {
    const b = tile.brickAt(((x + 0.5) / SIZE) * 8, ((y + 0.5) / SIZE) * 8), a = albedo[4 * (y * SIZE + x) + 3];
    holes += +(b.kind === 'hole');
    if ((b.kind === 'hole') !== (a === 0) && !bad++) first = `texel (${x}, ${y}): alpha ${a} for ${b.kind}`;
  }
  out['tileable baked'] = { checked: SIZE * SIZE, bad, first, holes };
  tiled.dispose();
  renderer.setClearAlpha(1);
  return out;
}

Object.assign(window, { threeTest: { uvView, boxView, cylinderView, parallaxView, lit, badOptions, antialiasing, laid, ready: true } });
