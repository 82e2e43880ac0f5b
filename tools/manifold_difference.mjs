// Manifold's Boolean difference (npm package manifold-3d, WebAssembly, one thread; tools/jz
// installs it into .gl/node) on meshes bench/bench_engine.cpp writes, for its table beside
// jianzhi and CGAL. Usage: node tools/manifold_difference.mjs MESHES.bin REPETITIONS
// MESHES.bin: two meshes, the solid then the tool, each as uint32 vertex count, uint32
// triangle count, float64 x y z per vertex, uint32 a b c per triangle (little endian).
// Prints one JSON line: the version, the solid's faces, the result's faces, and per
// repetition the milliseconds (wall and process CPU) of building the solid from its mesh
// (a caller who keeps it pays this once) and of the difference itself (subtract, evaluated).
// Exit status 2 if manifold-3d is not installed (JZ_MANIFOLD may name its folder).
import { readFileSync } from 'fs';
import path from 'path';
import { fileURLToPath, pathToFileURL } from 'url';

const here = path.dirname(fileURLToPath(import.meta.url));
const moduleDir = process.env.JZ_MANIFOLD || path.join(here, '..', '.gl', 'node', 'node_modules', 'manifold-3d');
let Module, version;
try {
  Module = (await import(pathToFileURL(path.join(moduleDir, 'manifold.js')).href)).default;
  version = JSON.parse(readFileSync(path.join(moduleDir, 'package.json'), 'utf8')).version;
} catch (e) {
  console.error(`manifold_difference: manifold-3d not found at ${moduleDir} (tools/jz installs it): ${e.message}`);
  process.exit(2);
}

const [file, reps = '3'] = process.argv.slice(2);
const buf = readFileSync(file);
const view = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
let at = 0;
function readMesh() {
  const nv = view.getUint32(at, true), nt = view.getUint32(at + 4, true);
  at += 8;
  // Manifold's meshes hold float32 positions.
  const vertProperties = new Float32Array(3 * nv);
  for (let i = 0; i < 3 * nv; ++i, at += 8) vertProperties[i] = view.getFloat64(at, true);
  const triVerts = new Uint32Array(3 * nt);
  for (let i = 0; i < 3 * nt; ++i, at += 4) triVerts[i] = view.getUint32(at, true);
  return { numProp: 3, vertProperties, triVerts };
}

const wasm = await Module();
wasm.setup();
const { Manifold, Mesh } = wasm;
const solidMesh = new Mesh(readMesh());
const toolMesh = new Mesh(readMesh());
const tool = new Manifold(toolMesh);

function clock() {
  const u = process.cpuUsage();
  return { wall: Number(process.hrtime.bigint()) / 1e6, cpu: (u.user + u.system) / 1e3 };
}
const runs = [];
let faces = 0, resultFaces = 0;
for (let r = 0; r < Number(reps); ++r) {
  const t0 = clock();
  const solid = new Manifold(solidMesh);
  faces = solid.numTri();
  const t1 = clock();
  const out = solid.subtract(tool);
  resultFaces = out.numTri();  // evaluates the deferred Boolean
  if (out.status() !== 'NoError') {
    console.error(`manifold_difference: ${out.status()}`);
    process.exit(1);
  }
  const t2 = clock();
  runs.push({ build_wall_ms: t1.wall - t0.wall, build_cpu_ms: t1.cpu - t0.cpu,
              difference_wall_ms: t2.wall - t1.wall, difference_cpu_ms: t2.cpu - t1.cpu });
  out.delete();
  solid.delete();
}
console.log(JSON.stringify({ version, faces, result_faces: resultFaces, runs }));
