// Walls along a path on both renderers (docs/PATHS.md): the bricks view of a closed square
// path and of a round tower, seen from close by at each corner, on WebGLRenderer
// (wallShaderMaterial) and on WebGPURenderer's WebGPU backend (wallNodeViewMaterial), each
// drawn into a render target and read back (a presented WebGPU canvas loses its instance
// headless on SwiftShader). Each corner's pixels either side of the edge, a few
// millimetres apart, say whether the same brick folds round it.
import * as THREE from 'three';
import * as GPU from 'three/webgpu';
import { createWallPath, type WallPath } from 'stochastic-wall';
import { wallPathGeometry, wallShaderMaterial } from 'stochastic-wall/three';
import { wallNodeViewMaterial, wallPathGeometry as gpuGeometry } from 'stochastic-wall/tsl';
import { flipRows } from './rows.js';

/** The paths the corners are read on. */
const paths = {
  square: () => createWallPath([[0, 0], [10, 0], [10, 8], [0, 8]], { height: 3, thickness: 0.5, closed: true, seed: 7, openings: [{ at: 5, width: 1.2, top: 2.2 }] }),
  tower: () => createWallPath(Array.from({ length: 64 }, (_, k) => [3 * Math.cos((2 * Math.PI * k) / 64), -3 * Math.sin((2 * Math.PI * k) / 64)] as [number, number]), { height: 5, thickness: 0.6, closed: true, seed: 2 }),
};
const SIZE = 48;
/** The pixel columns compared, either side of the corner's edge at the middle column. */
const LEFT = SIZE / 2 - 3, RIGHT = SIZE / 2 + 2;
let gpu: GPU.WebGPURenderer | null = null;
const gl = new THREE.WebGLRenderer({ antialias: false });

/** A corner of a face: its point on the ground, and the directions along the faces before and after it and out of them. */
interface Corner {
  at: [number, number];
  out: [number, number];
  index: number;
  /** How far out the camera stands, default 0.4 m. */
  distance?: number;
}

/** Each corner of both faces of `path`, its mitre point and the bisector out of the face there. */
function cornersOf(path: WallPath): Corner[] {
  const pts = path.points, n = pts.length, t = path.thickness / 2, out: Corner[] = [];
  for (let i = 0; i < n; i++) {
    const p = pts[i]!, a = pts[(i + n - 1) % n]!, b = pts[(i + 1) % n]!;
    const unit = (x: number, z: number) => [x / Math.hypot(x, z), z / Math.hypot(x, z)] as [number, number];
    const d0 = unit(p[0] - a[0], p[1] - a[1]), d1 = unit(b[0] - p[0], b[1] - p[1]);
    const m = unit(d0[1] + d1[1], -d0[0] - d1[0]), k = t / (m[0] * d0[1] - m[1] * d0[0]);
    for (const sign of [-1, 1]) out.push({ at: [p[0] + sign * k * m[0], p[1] + sign * k * m[1]], out: [sign * m[0], sign * m[1]], index: i });
  }
  return out;
}

/** The stone the core names under pixel (x, y) of `camera`'s view of `mesh` (a ray through the pixel's centre, the UV three interpolates there), as a key a tileable wall's repeats share; '' where the ray misses. */
function coreStone(path: WallPath, mesh: THREE.Mesh, camera: THREE.Camera, x: number, y: number): string {
  const ray = new THREE.Raycaster();
  ray.setFromCamera(new THREE.Vector2(((x + 0.5) / SIZE) * 2 - 1, 1 - ((y + 0.5) / SIZE) * 2), camera);
  const hit = ray.intersectObject(mesh)[0];
  if (!hit?.uv) return '';
  const b = path.wall.brickAt(hit.uv.x, hit.uv.y), w = (path.wall as unknown as { width: number }).width;
  return `${b.random} ${(((b.x0 % w) + w) % w).toFixed(6)} ${b.y0.toFixed(6)}`;
}

/** The bricks view of `path` seen 0.4 m out from `c` along its bisector at height y, looking at the corner: SIZE x SIZE RGBA, rows from the top, and whether the core names one stone under the two pixels compared. */
async function look(path: WallPath, backend: 'webgl' | 'webgpu', c: Corner, y: number, view: 'bricks' | 'shaded' = 'bricks'): Promise<{ px: Uint8Array; core: boolean }> {
  const material = backend === 'webgl' ? wallShaderMaterial({ ...path.material, view }) : wallNodeViewMaterial({ ...path.material, view });
  const geometry = backend === 'webgl' ? wallPathGeometry(path) : gpuGeometry(path);
  const scene = new THREE.Scene(), mesh = new THREE.Mesh(geometry as THREE.BufferGeometry, material as THREE.Material);
  scene.add(mesh);
  // Its far plane 2 m past what it looks at: the walls beyond are not drawn.
  const camera = new THREE.PerspectiveCamera(20, 1, 0.01, (c.distance ?? 0.4) + 2);
  camera.position.set(c.at[0] + (c.distance ?? 0.4) * c.out[0], y, c.at[1] + (c.distance ?? 0.4) * c.out[1]);
  camera.lookAt(c.at[0], y, c.at[1]);
  camera.updateMatrixWorld();
  const core = coreStone(path, mesh, camera, LEFT, SIZE / 2) === coreStone(path, mesh, camera, RIGHT, SIZE / 2);
  const px = new Uint8Array(4 * SIZE * SIZE);
  if (backend === 'webgl') {
    const target = new THREE.WebGLRenderTarget(SIZE, SIZE);
    gl.setRenderTarget(target);
    gl.render(scene, camera);
    gl.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, px);
    gl.setRenderTarget(null);
    target.dispose();
    return { px: flipRows(px, SIZE, SIZE), core };
  }
  if (!gpu) {
    gpu = new GPU.WebGPURenderer({ antialias: false });
    await gpu.init();
  }
  const target = new GPU.RenderTarget(SIZE, SIZE);
  gpu.setRenderTarget(target);
  gpu.render(scene as unknown as GPU.Scene, camera);
  gpu.setRenderTarget(null);
  px.set(new Uint8Array((await gpu.readRenderTargetPixelsAsync(target, 0, 0, SIZE, SIZE)) as Uint8Array));
  target.dispose();
  return { px, core };
}

/** The corners' counts of a path: pixel pairs of one brick's colour, of two, those at the closing corner of one, and pairs where the picture and the core disagree. */
interface Counts {
  same: number;
  differ: number;
  closing: number;
  disagree: string[];
}

/** At every corner of both faces and a few heights: whether the pixels either side of the edge (3 px, 4 to 12 mm at 0.4 m) are one brick's colour, and whether the core names one stone there, per path. */
async function corners(backend: 'webgl' | 'webgpu'): Promise<Record<string, Counts>> {
  const out: Record<string, Counts> = {};
  for (const [name, make] of Object.entries(paths)) {
    const path = make();
    // The tower: every eighth corner (its corners are alike), and its first, where it closes.
    const list = cornersOf(path).filter((c) => name === 'square' || c.index % 8 === 0);
    let same = 0, differ = 0, closing = 0;
    const disagree: string[] = [];
    for (const c of list) {
      for (const y of [0.37, 1.21, 2.63]) {
        const { px, core } = await look(path, backend, c, y);
        const row = SIZE / 2, left = 4 * (row * SIZE + LEFT), right = 4 * (row * SIZE + RIGHT);
        const a = px.slice(left, left + 3).join(), b = px.slice(right, right + 3).join();
        if (a === b) same++;
        else differ++;
        if (a === b && c.index === 0) closing++;
        if ((a === b) !== core) disagree.push(`corner ${c.index} out (${c.out.map((v) => v.toFixed(2))}) at ${y} m: ${a} | ${b}, the core ${core ? 'one stone' : 'two'}`);
      }
    }
    out[name] = { same, differ, closing, disagree };
  }
  return out;
}

/**
 * The seam test: the shaded picture at every outer corner of the square, 1.5 m out, each
 * row's colour difference between the columns 3 px either side of the edge, as a mean.
 * The corner where the path closes must differ no more than the others: a seam (cells
 * that do not start again there) would show as the largest step.
 */
async function seam(backend: 'webgl' | 'webgpu'): Promise<{ closing: number; others: number[] }> {
  const path = paths.square(), out: number[] = [];
  for (const c of cornersOf(path).filter((c) => c.out[0] * (c.at[0] - 5) + c.out[1] * (c.at[1] - 4) > 0)) {
    const { px } = await look(path, backend, { ...c, distance: 1.5 }, 1.5, 'shaded');
    let sum = 0;
    for (let y = 0; y < SIZE; y++) for (let k = 0; k < 3; k++) sum += Math.abs(px[4 * (y * SIZE + LEFT) + k]! - px[4 * (y * SIZE + RIGHT) + k]!);
    out[c.index] = sum / (3 * SIZE);
  }
  return { closing: out[0]!, others: out.slice(1) };
}

/** The colour drawn at the middle of the square's door, seen square on from outside 6 m off (the door 27 px wide, the pixel beside it 20 px off its middle), and the background's: nothing of the wall is drawn in an opening. */
async function door(backend: 'webgl' | 'webgpu'): Promise<{ middle: number[]; beside: number[] }> {
  const path = paths.square();
  // The door's middle is 5 m along the first run (z = 0), 1.1 m up; outside is -z, the left face at z = -0.25.
  const { px } = await look(path, backend, { at: [5, -0.25], out: [0, -1], index: -1, distance: 6 }, 1.1, 'bricks');
  const at = (x: number, y: number) => [...px.slice(4 * (y * SIZE + x), 4 * (y * SIZE + x) + 3)];
  return { middle: at(SIZE / 2, SIZE / 2), beside: at(SIZE / 2 + 20, SIZE / 2) };
}

Object.assign(window, { pathTest: { corners, seam, door, ready: true } });
