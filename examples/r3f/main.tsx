// The wall in react-three-fiber, as its users write it (docs/R3F.md): a ground and a wall
// in JSX, the brick under the pointer named by the core and outlined. `extend` once, then
// <wallMaterial {...options} /> is a typed element whose props go through setWall. With
// ?webgpu the same scene on WebGPURenderer, with <wallNodeMaterial />; ?still draws only
// what example.picture() asks for.
import { StrictMode, useMemo, useState } from 'react';
import { createRoot } from 'react-dom/client';
import { Canvas, extend, useThree, type ThreeEvent } from '@react-three/fiber';
import * as THREE from 'three';
import { WebGPURenderer } from 'three/webgpu';
import { WallMaterial, wallElementClass } from 'stochastic-wall/r3f';
import { WallNodeMaterial } from 'stochastic-wall/tsl';
import { wallWorldPoint, type WallMaterialOptions } from 'stochastic-wall/three';
import type { Brick } from 'stochastic-wall';
import { BACKGROUND, CAMERA, GROUND, OUTLINE, SKY, SUN, WALL, outlineEdges, wallBricks } from './scene.js';
import { picture } from '../picture.js';

const query = new URLSearchParams(location.search);
const webgpu = query.has('webgpu');
// ?still: nothing drawn but what example.picture() asks for (a presented WebGPU canvas is lost headless on SwiftShader).
const still = query.has('still');
extend({ WallMaterial, WallNodeMaterial: wallElementClass(WallNodeMaterial) });

/** The wall's look, one material or the other by renderer. */
function Look(props: WallMaterialOptions) {
  return webgpu ? <wallNodeMaterial {...props} /> : <wallMaterial {...props} />;
}

/** The wall, the brick under the pointer outlined. */
function Wall({ look, onBrick }: { look: WallMaterialOptions; onBrick: (b: Brick | null) => void }) {
  const bricks = useMemo(() => wallBricks(look), [look.seed, look.maxLine]);
  const [brick, setBrick] = useState<Brick | null>(null);
  const pick = (e: ThreeEvent<PointerEvent>) => {
    if (!e.face) return;
    const normal = e.face.normal.clone().transformDirection(e.object.matrixWorld);
    const b = bricks.brickAt(...wallWorldPoint(e.point, normal, look));
    if (b.i !== brick?.i || b.j !== brick?.j) {
      setBrick(b);
      onBrick(b);
    }
  };
  return (
    <>
      <mesh position={[...WALL.position]} onPointerMove={pick} onPointerOut={() => (setBrick(null), onBrick(null))}>
        <boxGeometry args={[...WALL.size]} />
        <Look {...look} />
      </mesh>
      {brick && (
        <lineSegments>
          <bufferGeometry>
            <bufferAttribute attach="attributes-position" args={[new Float32Array(outlineEdges(brick, look)), 3]} />
          </bufferGeometry>
          <lineBasicMaterial color={OUTLINE.color} />
        </lineSegments>
      )}
    </>
  );
}

/** What the page gives its tests: a picture, the materials, a look to change. */
function Expose({ look, setLook, hovered, setShown }: { look: WallMaterialOptions; setLook: (l: WallMaterialOptions) => void; hovered: Brick | null; setShown: (shown: boolean) => void }) {
  const { gl, scene, camera } = useThree();
  Object.assign(window, {
    example: {
      ready: true,
      webgpu,
      renderer: gl,
      scene,
      camera,
      look,
      setLook,
      hovered: hovered && { i: hovered.i, j: hovered.j },
      picture: (width: number, height: number) => picture(THREE, gl, scene, camera as THREE.PerspectiveCamera, { width, height, samples: 0 }),
      setShown,
    },
  });
  return null;
}

function App() {
  const [look, setLook] = useState<WallMaterialOptions>(WALL.look);
  const [hovered, setHovered] = useState<Brick | null>(null);
  const [shown, setShown] = useState(true);
  return (
    <Canvas
      flat
      dpr={1}
      frameloop={still ? 'never' : 'demand'}
      camera={{ fov: CAMERA.fov, near: CAMERA.near, far: CAMERA.far, position: [...CAMERA.position] }}
      gl={
        webgpu
          ? async (props) => {
              const renderer = new WebGPURenderer({ canvas: props.canvas as HTMLCanvasElement, antialias: false });
              await renderer.init();
              return renderer as unknown as THREE.WebGLRenderer;
            }
          : { antialias: false }
      }
      onCreated={({ camera }) => camera.lookAt(...CAMERA.target)}
    >
      <color attach="background" args={[BACKGROUND]} />
      <directionalLight color={SUN.color} intensity={SUN.intensity} position={[...SUN.position]} />
      <hemisphereLight args={[SKY.sky, SKY.ground, SKY.intensity]} />
      <mesh rotation-x={-Math.PI / 2}>
        <planeGeometry args={[GROUND.size, GROUND.size]} />
        <Look {...GROUND.look} />
      </mesh>
      {shown && <Wall look={look} onBrick={setHovered} />}
      <Expose look={look} setLook={setLook} hovered={hovered} setShown={setShown} />
    </Canvas>
  );
}

createRoot(document.querySelector('#root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
