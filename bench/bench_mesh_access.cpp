// What reading one face costs. Mesh::faceVertices and faceNeighbors start at the face's
// canonical rotation (smallest position first), which each face stores when it is added
// (surface/mesh_impl.h); the baseline, in the same run, finds that rotation from the three
// positions at every call instead. Every face of a 328k-face icosphere, in id order;
// per_face is the CPU time per face.
//   access/vertices/{recomputed,stored}   faceVertices
//   access/neighbors/{recomputed,stored}  faceNeighbors
#include <benchmark/benchmark.h>

#include <array>

#include "surface/mesh_impl.h"
#include "surface/primitives.h"

namespace {

using namespace jz;
using surface::OmMesh;

const surface::Mesh& sphere() {
  static const surface::Mesh m = surface::makeIcosphere(7);
  return m;
}

std::array<int, 3> verticesRecomputed(const OmMesh& om, int f) {
  auto h = surface::computeCanonicalHalfedge(om, OmMesh::FaceHandle(f));
  std::array<int, 3> out{};
  for (int k = 0; k < 3; ++k) {
    out[std::size_t(k)] = om.from_vertex_handle(h).idx();
    h = om.next_halfedge_handle(h);
  }
  return out;
}

std::array<int, 3> neighborsRecomputed(const OmMesh& om, int f) {
  auto h = surface::computeCanonicalHalfedge(om, OmMesh::FaceHandle(f));
  std::array<int, 3> out{};
  for (int k = 0; k < 3; ++k) {
    const auto opp = om.opposite_halfedge_handle(h);
    out[std::size_t(k)] = om.is_boundary(opp) ? surface::kInvalid : om.face_handle(opp).idx();
    h = om.next_halfedge_handle(h);
  }
  return out;
}

template <bool Neighbors>
void BM_Access(benchmark::State& state, bool stored) {
  const surface::Mesh& m = sphere();
  const OmMesh& om = m.impl().om;
  const int n = int(m.faceCount());
  for (int f = 0; f < n; ++f) {  // both ways give the same answer
    const bool same = Neighbors ? m.faceNeighbors(f) == neighborsRecomputed(om, f)
                                : m.faceVertices(f) == verticesRecomputed(om, f);
    if (!same) return state.SkipWithError("stored and recomputed rotations differ");
  }
  for (auto _ : state) {
    for (int f = 0; f < n; ++f) {
      std::array<int, 3> r;
      if constexpr (Neighbors)
        r = stored ? m.faceNeighbors(f) : neighborsRecomputed(om, f);
      else
        r = stored ? m.faceVertices(f) : verticesRecomputed(om, f);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["per_face"] =
      benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Vertices(benchmark::State& state, bool stored) { BM_Access<false>(state, stored); }
void BM_Neighbors(benchmark::State& state, bool stored) { BM_Access<true>(state, stored); }

BENCHMARK_CAPTURE(BM_Vertices, recomputed, false)->Name("access/vertices/recomputed")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Vertices, stored, true)->Name("access/vertices/stored")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Neighbors, recomputed, false)->Name("access/neighbors/recomputed")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Neighbors, stored, true)->Name("access/neighbors/stored")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
