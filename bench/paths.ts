// npm run bench (part): what a wall along a path costs (docs/PATHS.md). A sweep of closed
// square courtyards, round towers and open walls: laying it (createWallPath, a median of
// runs, its table built) against its baseline in the same run (the plain tileable wall of the same period,
// or createWall, with no openings), its openings table (the texels a shader reads), its
// mesh's triangles and its colliders (count and time).
import { createTileableWall, createWall, createWallPath, openingsTable, type WallPath } from '../src/index.js';
import { wallPathMesh } from '../src/path/mesh.js';
import { wallPathColliders } from '../src/path/colliders.js';

const RUNS = Number(process.env.BENCH_PATH_RUNS ?? 3);
const median = (a: number[]) => [...a].sort((p, q) => p - q)[Math.floor(a.length / 2)]!;
const time = (f: () => unknown) => median(Array.from({ length: RUNS }, () => {
  const t0 = performance.now();
  f();
  return performance.now() - t0;
}));

const square = (side: number) => [[0, 0], [side, 0], [side, side * 0.75], [0, side * 0.75]] as [number, number][];
const circle = (r: number) => Array.from({ length: 64 }, (_, k) => [r * Math.cos((2 * Math.PI * k) / 64), -r * Math.sin((2 * Math.PI * k) / 64)] as [number, number]);
const cases: [string, () => WallPath][] = [
  ...[4, 16, 40].map((s) => [`courtyard ${s} x ${s * 0.75} m, a gate`, () => createWallPath(square(s), { height: 3, thickness: 0.5, closed: true, seed: 1, openings: [{ at: s / 2, width: 1.2, top: 2.2 }] })] as [string, () => WallPath]),
  ...[2, 5].map((r) => [`tower, radius ${r} m`, () => createWallPath(circle(r), { height: 6, thickness: 0.6, closed: true, seed: 2 })] as [string, () => WallPath]),
  ...[10, 100].map((l) => [`open wall ${l} m, a door every 10 m`, () => createWallPath([[0, 0], [l, 0]], { height: 2.5, thickness: 0.4, seed: 3, openings: Array.from({ length: l / 10 }, (_, k) => ({ at: 10 * k + 5, width: 1, top: 2 })) })] as [string, () => WallPath]),
];

console.log('\nWalls along a path (createWallPath; ms, medians of runs; baseline: the plain wall of the same period, or createWall, with no openings)\n');
console.log('| path | cells (period) | laid, table built | baseline | ratio | table texels | triangles | colliders | colliders ms |');
console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- |');
for (const [name, make] of cases) {
  const path = make(), w = path.wall as unknown as { width?: number; height?: number };
  // Laid and its table built (what a renderer asks for first).
  const lay = time(() => openingsTable(make().wall));
  const base = time(() => (path.closed ? createTileableWall({ width: w.width!, height: w.height!, seed: path.wall.seed }) : createWall({ seed: path.wall.seed })));
  const tris = wallPathMesh(path).index.length / 3;
  let count = 0;
  const colliders = time(() => (count = wallPathColliders(path).length));
  console.log(`| ${name} | ${path.closed ? `${w.width} x ${w.height}` : 'unbounded'} | ${lay.toFixed(1)} | ${base.toFixed(1)} | ${(lay / base).toFixed(1)} | ${openingsTable(path.wall)!.texels} | ${tris} | ${count} | ${colliders.toFixed(0)} |`);
}
