// Size budgets, min+gz bytes, read by npm run size (scripts/size.ts) and tests/package.test.ts.
/**
 * Budgets in bytes, min+gz (the glsl row: the library string alone, gz). The surface
 * of §3.2 (issue 9) raised them: the core carries the presets and their check (about
 * 1.6 KB), and the GLSL library the surface and the presets' constructors (about 4 KB).
 */
/* The tileable wall and the playground (issues 10, 11) raised them again: the core carries
 * createTileableWall and the baselines it is built on (+1.9 KB), the renderer and the
 * element one period's data (Appendix A and the dappled tiling, without the brick code),
 * renderTile and the edge-map GLSL (+2.5 KB each). */
/* The playground's answers (issue 19) raised them again: the renderer's resolution option
 * (a buffer of its own, blitted), compiled(options) and renderTileFloat (a float buffer
 * read back) add about 0.6 KB to the renderer and to the element that carries it. */
/* The look at every distance (issue 16) raised them again: the filtered surface (the gap's
 * pulse train, the filtered smoothsteps and their squares, gradient noise and its octaves,
 * the scratches' strokes, the chips' scar, the shoulder) adds about 1 KB gz to the GLSL
 * library and so to the renderer, the element and the three.js materials that carry it. */
/* Anisotropic filtering (issue 16, the ground at eye height): wallSurfaceOver and
 * wallViewOver, the probes along a footprint's longer side, add about 0.2 KB gz to the
 * library and to everything that carries it. */
/* WebGPU (issue 17): stochastic-wall/wgsl, the library's WGSL twin as one string, and
 * stochastic-wall/tsl, which carries both libraries (WGSL for WebGPU, GLSL for the WebGL2
 * fallback) and the material options' checks. */
/* three.js for games (issue 18): the material classes (clone, copy, a chained
 * onBeforeCompile, setWall), the world and triplanar mappings, bakeWallTextures,
 * wallColliders and wallWorldPoint add about 4.5 KB to stochastic-wall/three, and its
 * tileable option the period's solver (about 2.5 KB, as the renderer carries it); the
 * same materials, mappings and bake in TSL add about 3.9 KB to stochastic-wall/tsl, which
 * refuses tileable walls and so leaves the solver out. */
/* The house (issue 28): the surface's numbers named and generated into <constants> for both
 * languages, wallFacet's features as functions of their own, and the hash moduli and
 * Appendix B tables generated too, add about 0.2 KB gz to the GLSL library string and
 * about 1 KB gz (the chunks' longer text and the code that generates <constants>) to
 * the renderer, the element and the three.js subpaths that carry the chunks. */
/* Reliability (issue 29, first items): wallColliders checks every material option, the
 * wall against them and its region in the user's units; wall materials keep their
 * defines, refuse null and a copy of what is not a material: about 0.4 KB on /three and /tsl;
 * long texts quoted cut short: about 0.15 KB on the core; tileable edge maps freed by the
 * last material to let them go: 0.1 KB on /three; a node material on WebGLRenderer named:
 * 0.1 KB on /tsl; bakes that keep their programs per renderer: 0.2 KB on /three.
 * Bakes in slices (bakeWallTexturesAsync: the slicer, its options, the GPU waits) and
 * node bakes kept per renderer with a lost device refused: 0.7 KB on /three, 1.1 KB on /tsl. */
/* Openings (issue 30): the checks, the layering and its hash grid, the cut of a stone by
 * joints drawn from the openings' corners with its neighbours asked, the slivers, the
 * region forms as laid, door and windowOpening: about 5.7 KB on the core, 5.3 KB on
 * createWall alone (the openings are one of its options, so they never shake away).
 * Openings on the GPU: the table a shader reads (core/table.ts, 0.6 KB on the core), the
 * lookup in wallBrickAt and WallBrick.kind (0.4 KB on the GLSL library string, so on
 * /three and /tsl), the renderer's openings and holeColor (1.1 KB on /render, /element).
 * The materials' openings option (one reading with the renderer's), their table textures
 * shared and freed with the edge maps, holes discarded and baked as alpha: 0.8 KB on
 * /three. The table lookup in WGSL (wallOpeningLookup, wallOpeningTexel: 0.4 KB on the WGSL
 * library string) and withOpenings; in TSL the table written into the shader as a constant
 * array on both backends, holes as three's maskNode, baked as alpha: 1.9 KB on /tsl. The
 * renderer's hole test from the one sample's own brick: 0.1 KB on /render and /element.
 * Openings on a tileable wall (tileable/laid.ts: laid over the nine periods around the
 * first, asked there, moved back; the table keyed by the cell modulo the period): 1.1 KB
 * on the core. */
/* The playground's second pass (issue 35): renderTileFloatAsync and the read back through
 * a pixel buffer and a fence (render/readback.ts): 0.35 KB on /render and /element.
 * wallShadowMaterials (depth and distance materials that discard a laid wall's holes and
 * follow setWall): 0.45 KB on /three. wallWorldColliders (a world box's faces, each in its
 * projection): 0.6 KB on /three and /tsl, which also exports wallPoint and wallWorldPoint
 * now (0.3 KB). The bakes' wrap option and /tsl's anisotropic targets: 0.1 KB on each. */
/* No cross left by openings (issue 30): a corner stuck both ways has its cross undone in
 * the stone (core/cut.ts: two pieces joined, or given to the mortar): 0.25 KB on the core
 * and on the wall alone. */
/* Tileable walls on WebGPU (issue 33): the edge map read through wallEdgeTexel (a texture
 * or a constant array) and bricks named by wallNamed, in both libraries: 0.14 KB on /glsl
 * and /wgsl, 0.2 KB on /render, /three and /element, which carry the GLSL. /tsl draws and
 * bakes tileable walls: their period solver (tileable/torus.ts) and the edge maps written
 * into the shader, 2.8 KB. wallNodeViewMaterial and the node function wallView (every
 * view of wallShaderMaterial on WebGPURenderer): 0.4 KB on /tsl. The node material's
 * cost: triplanar as one loop over the projections that weigh, with the surface's normal
 * tilted in the native code (a fourth native function, in WGSL and GLSL), and world's
 * projection as two dot products: 0.6 KB on /tsl. */
/* Walls along a path (issue 31): createWallPath in the core (its checks, the segments'
 * mitres, the leaves' bands, the openings laid into both, the tileable wall of a closed
 * path): 2.9 KB on stochastic-wall. The mesh (sides cut round the openings, the top, the
 * ends, the reveals) and the colliders, with the geometry wrapper: 2.4 KB on /three and
 * /tsl, which also threads the openings table through the WGSL library as a texture
 * parameter (threadParameter, 0.6 KB), so that a path's large table draws on WebGPU. */
/* react-three-fiber (issue 34): stochastic-wall/r3f, the element classes (an accessor per
 * option, the defaults a removed prop goes back to), with /three imported by the package's
 * name (so none of its code is counted twice, and no other subpath's chunks move): 0.7 KB. */
/* A path that runs into itself refused (issue 31): createWallPath's footprint test (the
 * segments' mitred quads on a grid, separating axes), 0.22 KB on stochastic-wall. */
/* Babylon.js (issue 34): stochastic-wall/babylon, the material plugin with the GLSL library
 * (its feature tests decided for Babylon's preprocessor), the material options and their
 * checks, the tileable wall's and the openings' constant arrays (24.6 KB), the colliders
 * (wallWorldColliders and its region scan, 2.4 KB), picking, and the bake (its settings
 * shared with /three's, 1.6 KB), clone and serialization (0.35 KB): 29.0 KB beside /three's 32.7 KB, @babylonjs/core
 * imported, not bundled. No other subpath grew (/three 7 and /tsl 11 bytes less: the
 * chunks they share were split anew, and the bake's GLSL moved to materials/fragment.ts). */
/* WebGPU at parity (issue 33): the shipped WGSL writes min, max and clamp as selects
 * (library/selects.ts, and the longer text it makes: 0.4 KB gz on the /wgsl library
 * string, 0.6 KB on /tsl, which carries it), and the solver's Appendix B tables are packed
 * words in both languages (the packer and the longer solver: 0.2 KB on /render, /three,
 * /element and /tsl). */
/* 32 samples shaded by their bits (issue 32): a round's second loop over the bits of its
 * samples, in both libraries: 52 B gz on the /glsl library string. */
/* Mappings 'box' and 'cylinder' (issue 32): the mesh's frame in the vertex code of /three,
 * /tsl and /babylon, the cylinder's angle and its derivatives, wallMeshPoint and its checks
 * of a world matrix and a period (each message naming what to give or call instead),
 * wallPickPoint's mirrored frame, 'box' colliders: 0.9 KB on /three and /tsl, 1.1 KB on
 * /babylon (about half of it the messages). */
/* Parallax (issue 32): wallShapeHeight and wallParallax (the march, its step halved five
 * times, a brick looked up only where the ray leaves the one in hand) in both libraries
 * (0.41 KB gz on the /glsl string, 0.43 KB on /wgsl), which /render and /element carry
 * though they do not march (0.46 KB); the parallax option and its checks, the view ray's
 * step into wall coordinates (wallRelieve) and each host's view hook: 1.1 KB on /three,
 * 1.5 KB on /tsl (its march a sixth native function), 1.1 KB on /babylon. */
/* Stone up close (issue 32): a chip's scar as a flake's (its margin the noise's contour,
 * a conchoidal bowl with ripples along it, blended with the far band in one filtered
 * step) and a scratch as a groove (smooth profiles across and along it, tapering, with
 * their gradients), in both libraries: 0.7 KB gz on the /glsl string, 0.7 KB on /wgsl,
 * about 0.7 KB on /render, /three, /element and /babylon, which carry the GLSL, and 1.3 KB
 * on /tsl, which carries both. */
export const BUDGETS: Record<string, number> = { index: 20224, render: 26368, glsl: 14336, wgsl: 14336, tsl: 50944, three: 36608, element: 28416, internals: 8192, r3f: 768, babylon: 33024 };

/* The region scan of bricksIn, forEachBrickIn and brickArraysIn (issue 21) added about
 * 1.1 KB to the wall: its row solver, the edge rows, the column values, the three forms. */
/* Reliability (issue 29): a long text quoted cut short in every message, and forEachBrickIn's
 * word when a visit freezes its record, add about 0.15 KB to the wall alone. */
/** createWall imported alone and tree-shaken (esbuild), min+gz: the wall's queries and checks, no presets. */
export const WALL_ALONE = 12288;
