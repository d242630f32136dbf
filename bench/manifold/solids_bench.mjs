// Manifold (npm manifold-3d) on the solids benchmarks of og_bench: a geodesic sphere minus a copy
// moved by (0.5, 0.5, 0.5) — the same meshes as bench/solids_bench.cpp builds — and the Menger
// sponge of depth 3 by Manifold's own sample. Prints JSON: median seconds of `runs` runs.
//   node bench/manifold/solids_bench.mjs DIR [runs]   (DIR holds node_modules/manifold-3d)
import { pathToFileURL } from 'node:url';
import { performance } from 'node:perf_hooks';

const dir = process.argv[2];
const runs = Number(process.argv[3] || 5);
const { default: Module } = await import(pathToFileURL(`${dir}/node_modules/manifold-3d/manifold.js`).href);
const wasm = await Module();
wasm.setup();
const { Manifold, Mesh } = wasm;

// The octahedron with every face cut into n × n triangles, on the unit sphere (as GeodesicSphere).
function geodesicSphere(n, shift) {
  const corner = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  const faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
  const index = new Map();
  const verts = [];
  const tris = [];
  const vertex = (f, i, j) => {
    const q = [0, 1, 2].map(k => corner[faces[f][0]][k] * (n - i - j) + corner[faces[f][1]][k] * i + corner[faces[f][2]][k] * j);
    const key = q.join(',');
    if (!index.has(key)) {
      const p = q.map(c => c / n);
      const l = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      index.set(key, verts.length / 3);
      verts.push(p[0] / l + shift, p[1] / l + shift, p[2] / l + shift);
    }
    return index.get(key);
  };
  for (let f = 0; f < 8; f++)
    for (let i = 0; i < n; i++)
      for (let j = 0; i + j < n; j++) {
        tris.push(vertex(f, i, j), vertex(f, i + 1, j), vertex(f, i, j + 1));
        if (i + j + 1 < n) tris.push(vertex(f, i + 1, j), vertex(f, i + 1, j + 1), vertex(f, i, j + 1));
      }
  return Manifold.ofMesh(new Mesh({ numProp: 3, vertProperties: new Float32Array(verts), triVerts: new Uint32Array(tris) }));
}

function median(times) {
  const s = [...times].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
}

// Seconds of make() → a Manifold, evaluated (Manifold evaluates lazily: numTri forces it).
function time(make) {
  const times = [];
  let triangles = 0;
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    const m = make();
    triangles = m.numTri();
    times.push((performance.now() - t0) / 1000);
    m.delete();
  }
  return { seconds: median(times), triangles };
}

const results = {};
for (const n of [128, 256]) {
  const a = geodesicSphere(n, 0), b = geodesicSphere(n, 0.5);
  a.numTri();
  b.numTri();
  results[`sphere_minus_moved_copy/${n}`] = { ...time(() => a.subtract(b)), operand_triangles: a.numTri() };
  a.delete();
  b.delete();
}

// Manifold's Menger sample (samples/src/menger_sponge.cpp), depth 3: the three subtractions timed.
function fractal(holes, hole, w, position, depth, maxDepth) {
  w /= 3;
  holes.push(hole.scale([w, w, 1.0]).translate([position[0], position[1], 0.0]));
  if (depth == maxDepth) return;
  const offsets = [[-w, -w], [-w, 0.0], [-w, w], [0.0, w], [w, w], [w, 0.0], [w, -w], [0.0, -w]];
  for (const o of offsets) fractal(holes, hole, w, [position[0] + o[0], position[1] + o[1]], depth + 1, maxDepth);
}
const cube = Manifold.cube([1, 1, 1], true);
const pieces = [];
fractal(pieces, cube, 1.0, [0.0, 0.0], 1, 3);
const hole = Manifold.compose(pieces);
const holeX = hole.rotate([0, 90, 0]), holeY = hole.rotate([90, 0, 0]);
for (const h of [hole, holeX, holeY]) h.numTri();
results['menger_sponge/3'] = time(() => cube.subtract(hole).subtract(holeX).subtract(holeY));
const sponge = cube.subtract(hole).subtract(holeX).subtract(holeY);
results['menger_sponge/3'].genus = sponge.genus();
console.log(JSON.stringify({ manifold_version: '3.5.4', node: process.version, runs, results }, null, 1));
