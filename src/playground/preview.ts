// The playground's 3D preview (docs/PLAYGROUND.md): the look in force on a short wall
// built along a path (createWallPath: a corner, a door and a window) standing on a bit of
// paved ground, lit by a light the user drags, seen by an orbit camera. three.js and
// stochastic-wall/three are loaded only when the preview is first opened (main.ts). It
// follows every control: the look by setWall (uniforms; a change of features compiles
// once), the wall itself (seed, colours, maxLine, the cell's aspect) by laying the path
// again. Frames are drawn on demand, not in a loop.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { createWallPath, type WallPath } from '../path/layout.js';
import { wallMaterial, type WallMaterial } from '../three/material.js';
import { wallPathGeometry } from '../three/path.js';
import type { PlaygroundState } from './params.js';

/** The preview: show a state, its frame count, its picture, and letting it go. */
export interface Preview {
  show(s: PlaygroundState): void;
  /** The canvas's picture as a PNG data URL (drawn first). */
  picture(): string;
  dispose(): void;
}

/** The wall: an L of 4 m and 2 m, 2.4 m high, 0.4 m thick, a door and a window on its long run. */
const PATH: [number, number][] = [[-2.2, 0], [1.8, 0], [1.8, -2]];
const OPENINGS = [{ at: 1.1, width: 0.9, top: 2, jambs: true }, { at: 2.9, width: 0.7, bottom: 0.9, top: 1.7 }];

/** A preview drawing into `canvas`, saying what it does in `status`. */
export function createPreview(canvas: HTMLCanvasElement, status: HTMLElement): Preview {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(devicePixelRatio, 2));
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xb9c9d8);
  const camera = new THREE.PerspectiveCamera(45, 1.6, 0.05, 60);
  camera.position.set(-1.6, 2.2, 4.8);
  const controls = new OrbitControls(camera, canvas);
  controls.target.set(0.2, 1, -0.4);
  // Right drag and Shift drag move the light, not the view.
  controls.enablePan = false;
  controls.update();
  const sun = new THREE.DirectionalLight(0xfff3e0, 2.6);
  const marker = new THREE.Mesh(new THREE.SphereGeometry(0.12, 16, 8), new THREE.MeshBasicMaterial({ color: 0xffd27a }));
  let azimuth = -0.9, elevation = 0.7;
  const placeLight = () => {
    const d = new THREE.Vector3(Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.cos(azimuth));
    sun.position.copy(d).multiplyScalar(6);
    marker.position.copy(d).multiplyScalar(4);
  };
  placeLight();
  scene.add(sun, marker, new THREE.HemisphereLight(0xe4ecf4, 0x6d5c4a, 0.7));
  const ground = new THREE.Mesh(new THREE.CircleGeometry(4.5, 48).rotateX(-Math.PI / 2), wallMaterial({ seed: 3, maxLine: 3, mapping: 'world', scale: 2.5, shading: 'flagstone' }));
  scene.add(ground);

  let path: WallPath | null = null, key = '', materials: WallMaterial[] = [], mesh: THREE.Mesh | null = null, frames = 0, queued = 0;
  const draw = () => {
    queued = 0;
    renderer.render(scene, camera);
    canvas.dataset.frames = String(++frames);
  };
  const redraw = () => {
    if (!queued) queued = requestAnimationFrame(draw);
  };
  controls.addEventListener('change', redraw);

  // The light: dragged with the right button or Shift.
  let dragging: { x: number; y: number } | null = null;
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 2 && !e.shiftKey) return;
    dragging = { x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    azimuth -= ((e.clientX - dragging.x) / canvas.clientWidth) * Math.PI * 2;
    elevation = Math.min(1.5, Math.max(0.05, elevation + ((e.clientY - dragging.y) / canvas.clientHeight) * Math.PI));
    dragging = { x: e.clientX, y: e.clientY };
    placeLight();
    canvas.dataset.light = `${azimuth.toFixed(3)},${elevation.toFixed(3)}`;
    redraw();
  });
  canvas.addEventListener('pointerup', () => (dragging = null));

  const resize = () => {
    const w = canvas.clientWidth || 276, h = canvas.clientHeight || 172;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    redraw();
  };
  const observer = new ResizeObserver(resize);
  observer.observe(canvas);
  resize();
  status.textContent = 'drag to orbit, wheel to zoom; right drag or Shift drag moves the light';

  function show(s: PlaygroundState): void {
    // The wall is laid again only when what lays it changes; the look follows by uniforms.
    const next = `${s.seed} ${s.colors} ${s.maxLine} ${s.shading.aspect}`;
    if (next !== key || !path) {
      key = next;
      path = createWallPath(PATH, { height: 2.4, thickness: 0.4, seed: s.seed, colors: s.colors, maxLine: s.maxLine, shading: s.shading, openings: OPENINGS });
      for (const m of materials) m.dispose();
      const faces = wallMaterial({ ...path.material, shading: s.shading, antialias: s.antialias, samples: s.samples });
      materials = [faces];
      if (mesh) {
        scene.remove(mesh);
        mesh.geometry.dispose();
      }
      mesh = new THREE.Mesh(wallPathGeometry(path), faces);
      scene.add(mesh);
      canvas.dataset.wall = next;
    } else {
      for (const m of materials) m.setWall({ shading: s.shading, antialias: s.antialias, samples: s.samples });
    }
    redraw();
  }

  return {
    show,
    picture() {
      draw();
      return canvas.toDataURL('image/png');
    },
    dispose() {
      observer.disconnect();
      controls.dispose();
      for (const m of materials) m.dispose();
      renderer.dispose();
    },
  };
}
