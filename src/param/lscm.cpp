#include "param/lscm.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <optional>

#ifdef JZ_HAVE_CHOLMOD
#include <dlfcn.h>

#include <Eigen/CholmodSupport>
#endif

#include "core/error.h"
#include "param/nested_dissection.h"
#include "param/ordered_ldlt.h"
#include "param/vertex_order.h"

namespace jz::param {
namespace {

// Per-triangle gradient operators. In the triangle's own orthonormal frame with vertices
// q0, q1, q2 (counter-clockwise), the hat function phi_j has the constant gradient
//   g_j = perp(q_{j+2} - q_{j+1}) / (2A),   perp(x, y) = (-y, x).
// For u = sum u_j phi_j, v = sum v_j phi_j the Cauchy-Riemann residuals are
//   r1 = u_x - v_y = sum_j (u_j g_j.x - v_j g_j.y)
//   r2 = u_y + v_x = sum_j (u_j g_j.y + v_j g_j.x)
// and Lévy et al.'s conformal energy is E_T = A/2 (r1^2 + r2^2). Expanding,
//   r1^2 + r2^2 = |grad u|^2 + |grad v|^2 - 2 (u_x v_y - u_y v_x),
// and A (u_x v_y - u_y v_x) is the signed area of the image triangle, hence
//   E = E_Dirichlet - Area(U): the identity the tests check independently.
struct TriangleGradients {
  double area = 0;
  std::array<Vec2, 3> g{};
};

TriangleGradients gradients(const std::array<Vec3, 3>& p) {
  TriangleGradients tg;
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const Vec3 n = glm::cross(e1, e2);
  const double twiceArea = glm::length(n);
  const double len1 = glm::length(e1);
  if (!(twiceArea > 1e-300) || !(len1 > 0)) return tg;  // degenerate: contributes nothing
  const Vec3 x = e1 / len1;
  const Vec3 y = glm::cross(n / twiceArea, x);
  const std::array<Vec2, 3> q{Vec2(0, 0), Vec2(len1, 0), Vec2(glm::dot(e2, x), glm::dot(e2, y))};
  tg.area = 0.5 * twiceArea;
  for (int j = 0; j < 3; ++j) {
    const Vec2 e = q[(j + 2) % 3] - q[(j + 1) % 3];
    tg.g[j] = Vec2(-e.y, e.x) / twiceArea;
  }
  return tg;
}

// Calls add(row, col, value) for the 6x6 block of triangle t (dofs 2*local, 2*local+1).
template <typename Add>
void triangleBlock(const TriangleGradients& tg, const std::array<int, 3>& t, Add&& add) {
  if (tg.area == 0) return;
  // Coefficients of r1 and r2 on (u_j, v_j).
  std::array<double, 6> r1{}, r2{};
  std::array<int, 6> dof{};
  for (int j = 0; j < 3; ++j) {
    r1[2 * j] = tg.g[j].x;
    r1[2 * j + 1] = -tg.g[j].y;
    r2[2 * j] = tg.g[j].y;
    r2[2 * j + 1] = tg.g[j].x;
    dof[2 * j] = 2 * t[j];
    dof[2 * j + 1] = 2 * t[j] + 1;
  }
  const double w = 0.5 * tg.area;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) add(dof[a], dof[b], w * (r1[a] * r1[b] + r2[a] * r2[b]));
}

std::vector<int> boundaryVertices(const Chart& chart) {
  std::vector<char> onBoundary(chart.vertices.size(), 0);
  for (const auto& [a, b] : chart.borderEdges()) onBoundary[a] = onBoundary[b] = 1;
  std::vector<int> out;
  for (std::size_t i = 0; i < onBoundary.size(); ++i)
    if (onBoundary[i]) out.push_back(int(i));
  return out;
}

using C = std::complex<double>;
using HermitianMatrix = Eigen::SparseMatrix<C>;  // lower triangle set

// Solves H x = rhs, or nullopt if the factorization fails (H not positive definite): in the
// elimination order given (order[k]: the unknown eliminated k-th), or without one in AMD's.
std::optional<Eigen::VectorXcd> solveSimplicial(const HermitianMatrix& H, const Eigen::VectorXcd& rhs,
                                                const std::vector<int>* order) {
  if (!order) {
    Eigen::SimplicialLDLT<HermitianMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> solver;
    solver.compute(H);
    if (solver.info() != Eigen::Success) return std::nullopt;
    Eigen::VectorXcd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success) return std::nullopt;
    return x;
  }
  const OrderedLdlt<C> solver(H, *order);
  if (!solver.ok()) return std::nullopt;
  return solver.solve(rhs);
}

#ifdef JZ_HAVE_CHOLMOD
// A multithreaded BLAS may split a product differently from run to run (and the engine's
// replay compares an incremental run with a fresh one bit for bit): one thread. OpenBLAS
// (Debian's libopenblas) exports its setter; a BLAS without one is taken to be sequential.
void pinSolverThreads() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads", "omp_set_num_threads"})
      if (void* f = dlsym(RTLD_DEFAULT, name)) reinterpret_cast<void (*)(int)>(f)(1);
  });
}

// CHOLMOD's supernodal factorization clears and scatters its supernodes in OpenMP loops of a
// fixed num_threads(CHOLMOD_OMP_NUM_THREADS) = 4 (cholmod_core.h), which neither
// omp_set_num_threads nor OMP_NUM_THREADS lowers: on these systems (a few thousand unknowns)
// the team's start and its waits cost more than the loops (on 2 cores, a third of LSCM's CPU
// time in futex and libgomp). While one lives, OpenMP runs no region in parallel
// (max-active-levels 0: every region inactive, one thread); the loops only move memory, so
// the factor's bits are the same. A process-wide setting in libgomp, so the first of
// overlapping guards saves it and the last puts it back. A CHOLMOD built without OpenMP
// loads no OpenMP runtime: nothing to do.
class SerialOpenMp {
 public:
  SerialOpenMp() {
    if (!api().set) return;
    const std::lock_guard<std::mutex> lock(api().mutex);
    if (api().depth++ == 0) {
      api().saved = api().get();
      api().set(0);
    }
  }
  ~SerialOpenMp() {
    if (!api().set) return;
    const std::lock_guard<std::mutex> lock(api().mutex);
    if (--api().depth == 0) api().set(api().saved);
  }
  SerialOpenMp(const SerialOpenMp&) = delete;
  SerialOpenMp& operator=(const SerialOpenMp&) = delete;

 private:
  struct Api {
    void (*set)(int) = nullptr;
    int (*get)() = nullptr;
    std::mutex mutex;
    int depth = 0, saved = 1;
    Api() {
      void* s = dlsym(RTLD_DEFAULT, "omp_set_max_active_levels");
      void* g = dlsym(RTLD_DEFAULT, "omp_get_max_active_levels");
      if (s && g) set = reinterpret_cast<void (*)(int)>(s), get = reinterpret_cast<int (*)()>(g);
    }
  };
  static Api& api() {
    static Api a;
    return a;
  }
};

// CHOLMOD's supernodal LL^T with the elimination order given: the region's
// (LscmOptions::vertexOrder, restricted to the free vertices), or nested dissection from the
// vertex positions (param/nested_dissection.h). For LSCM alone that is cheaper than AMD, whose
// factor takes less work on regions of a scan but whose ordering costs more than it saves
// there, and METIS's ordering costs about as much as the factorization it saves (bench_lscm);
// a region's one order serves three solvers, which pays for minimum degree
// (param/vertex_order.h).
std::optional<Eigen::VectorXcd> solveCholmod(const HermitianMatrix& H, const Eigen::VectorXcd& rhs,
                                             std::vector<int> order) {
  pinSolverThreads();
  const SerialOpenMp serial;
  struct Session {
    cholmod_common c;
    cholmod_factor* L = nullptr;
    cholmod_dense* X = nullptr;
    Session() { cholmod_start(&c); }
    ~Session() {
      if (X) cholmod_free_dense(&X, &c);
      if (L) cholmod_free_factor(&L, &c);
      cholmod_finish(&c);
    }
  } s;
  s.c.print = 0;  // failures are reported through status, as a jz::Error by the caller
  s.c.nmethods = 1;
  s.c.method[0].ordering = CHOLMOD_GIVEN;
  s.c.postorder = 1;
  s.c.supernodal = CHOLMOD_SUPERNODAL;
  cholmod_sparse A = Eigen::viewAsCholmod(H.selfadjointView<Eigen::Lower>());
  s.L = cholmod_analyze_p(&A, order.data(), nullptr, 0, &s.c);
  if (!s.L || s.c.status < CHOLMOD_OK) return std::nullopt;
  if (!cholmod_factorize(&A, s.L, &s.c) || s.c.status != CHOLMOD_OK || s.L->minor < s.L->n) return std::nullopt;
  Eigen::VectorXcd b = rhs;
  cholmod_dense B = Eigen::viewAsCholmod(b);
  s.X = cholmod_solve(CHOLMOD_A, s.L, &B, &s.c);
  if (!s.X || s.c.status != CHOLMOD_OK) return std::nullopt;
  const C* x = static_cast<const C*>(s.X->x);
  return Eigen::VectorXcd(Eigen::Map<const Eigen::VectorXcd>(x, Eigen::Index(s.X->nrow)));
}
#endif

// The pinned vertices and their uv: as given, or two boundary vertices far apart (two
// farthest-point sweeps: well-separated pins keep the system well conditioned) at their
// distance along u.
void choosePins(const Chart& chart, const LscmOptions& options,
                std::vector<int>& pins, std::vector<Vec2>& pinUv) {
  auto pos = [&](int local) { return chart.positions[std::size_t(local)]; };
  pins = options.pinned;
  pinUv = options.pinnedUv;
  if (pins.empty()) {
    std::vector<int> boundary = boundaryVertices(chart);
    if (boundary.size() < 2)
      throw Error(ErrorCode::NotADisk, "LSCM: the region has no boundary to pin");
    auto farthestFrom = [&](int from) {
      int best = boundary.front();
      double bestD = -1;
      for (int b : boundary) {
        const double d = glm::length(pos(b) - pos(from));
        if (d > bestD) bestD = d, best = b;
      }
      return best;
    };
    const int a = farthestFrom(boundary.front());
    const int b = farthestFrom(a);
    pins = {a, b};
  }
  if (pinUv.empty()) {
    JZ_ASSERT(pins.size() == 2, "default pin positions need exactly two pins");
    pinUv = {Vec2(0, 0), Vec2(glm::length(pos(pins[1]) - pos(pins[0])), 0)};
  }
  JZ_ASSERT(pins.size() == pinUv.size() && pins.size() >= 2, "need >= 2 pins with positions");
}

// The unknowns: each free vertex's index among them (-2 for a pin), and the pins' values.
struct Unknowns {
  std::vector<int> freeIndex;
  std::vector<C> pinnedValue;
  int nFree = 0;
};

Unknowns numberUnknowns(int n, const std::vector<int>& pins, const std::vector<Vec2>& pinUv) {
  Unknowns u;
  u.freeIndex.assign(std::size_t(n), -1);
  u.pinnedValue.assign(std::size_t(n), C(0));
  for (std::size_t i = 0; i < pins.size(); ++i) {
    u.freeIndex[std::size_t(pins[i])] = -2;
    u.pinnedValue[std::size_t(pins[i])] = C(pinUv[i].x, pinUv[i].y);
  }
  for (int v = 0; v < n; ++v)
    if (u.freeIndex[std::size_t(v)] == -1) u.freeIndex[std::size_t(v)] = u.nFree++;
  return u;
}

// H's lower triangle in compressed columns: colStart, rows and the values summed into them.
struct LowerMatrix {
  std::vector<int> colStart, rows;
  std::vector<C> values;
};

// H's pattern from the triangles: column c holds rows r >= c of the free vertices sharing a
// triangle with c, the diagonal first.
void hermitianPattern(const Chart& chart, const Unknowns& u, LowerMatrix& h) {
  const std::vector<int>& freeIndex = u.freeIndex;
  std::vector<int> colStart(static_cast<std::size_t>(u.nFree) + 1, 0);
  for (const auto& t : chart.triangles)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int fa = freeIndex[std::size_t(t[a])], fb = freeIndex[std::size_t(t[b])];
        if (fa >= 0 && fb >= fa) ++colStart[std::size_t(fa) + 1];
      }
  for (std::size_t i = 1; i < colStart.size(); ++i) colStart[i] += colStart[i - 1];
  std::vector<int> all(std::size_t(colStart.back()));
  std::vector<int> fill(colStart.begin(), colStart.end() - 1);
  for (const auto& t : chart.triangles)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int fa = freeIndex[std::size_t(t[a])], fb = freeIndex[std::size_t(t[b])];
        if (fa >= 0 && fb >= fa) all[std::size_t(fill[std::size_t(fa)]++)] = fb;
      }
  h.rows.reserve(all.size());
  h.colStart.assign(colStart.size(), 0);
  for (int c = 0; c < u.nFree; ++c) {
    auto first = all.begin() + colStart[std::size_t(c)], last = all.begin() + colStart[std::size_t(c) + 1];
    std::sort(first, last);
    h.colStart[std::size_t(c)] = int(h.rows.size());
    h.rows.insert(h.rows.end(), first, std::unique(first, last));
  }
  h.colStart[std::size_t(u.nFree)] = int(h.rows.size());
}

// H's values and the right-hand side (the pins moved over), triangle by triangle. A vertex
// touched only by degenerate faces has an empty row; it is tied down weakly so the system
// stays definite (it then sits at the origin and is reported by flippedCount).
void assemble(const surface::Mesh& mesh, const Chart& chart, const Unknowns& u, LowerMatrix& h,
              Eigen::VectorXcd& rhs) {
  h.values.assign(h.rows.size(), C(0));
  auto at = [&](int r, int c) -> C& {  // r >= c, in the pattern
    int i = h.colStart[std::size_t(c)];
    while (h.rows[std::size_t(i)] != r) ++i;
    return h.values[std::size_t(i)];
  };
  rhs = Eigen::VectorXcd::Zero(u.nFree);
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
    const TriangleGradients tg = gradients(chart.facePositions(mesh, i));
    if (tg.area == 0) continue;
    const auto& t = chart.triangles[i];
    const double w = 0.5 * tg.area;
    for (int a = 0; a < 3; ++a) {
      const int fr = u.freeIndex[std::size_t(t[a])];
      if (fr < 0) continue;
      const C ga = std::conj(C(tg.g[a].x, tg.g[a].y));
      for (int b = 0; b < 3; ++b) {
        const C value = w * ga * C(tg.g[b].x, tg.g[b].y);
        const int fc = u.freeIndex[std::size_t(t[b])];
        if (fc >= 0) {
          if (fc <= fr) at(fr, fc) += value;  // lower triangle only
        } else {
          rhs[fr] -= value * u.pinnedValue[std::size_t(t[b])];
        }
      }
    }
  }
  double meanDiag = 0;
  for (int c = 0; c < u.nFree; ++c) meanDiag += h.values[std::size_t(h.colStart[std::size_t(c)])].real();
  meanDiag = u.nFree > 0 ? meanDiag / u.nFree : 1.0;
  for (int c = 0; c < u.nFree; ++c)
    if (C& d = h.values[std::size_t(h.colStart[std::size_t(c)])]; d.real() <= 1e-14 * meanDiag) d += meanDiag;
}

#ifdef JZ_HAVE_CHOLMOD
// The elimination order for CHOLMOD without one given: nested dissection of the free
// vertices' graph (H's pattern, both ways) by their positions.
std::vector<int> freeVertexOrder(const Chart& chart, const Unknowns& u,
                                 const LowerMatrix& h) {
  const int nFree = u.nFree;
  std::vector<int> offsets(static_cast<std::size_t>(nFree) + 1, 0), neighbours;
  for (int c = 0; c < nFree; ++c)
    for (int i = h.colStart[std::size_t(c)] + 1; i < h.colStart[std::size_t(c) + 1]; ++i)
      ++offsets[std::size_t(c) + 1], ++offsets[std::size_t(h.rows[std::size_t(i)]) + 1];
  for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
  neighbours.resize(std::size_t(offsets.back()));
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (int c = 0; c < nFree; ++c)
    for (int i = h.colStart[std::size_t(c)] + 1; i < h.colStart[std::size_t(c) + 1]; ++i) {
      const int r = h.rows[std::size_t(i)];
      neighbours[std::size_t(fill[std::size_t(c)]++)] = r;
      neighbours[std::size_t(fill[std::size_t(r)]++)] = c;
    }
  std::vector<Vec3> points(static_cast<std::size_t>(nFree));
  for (std::size_t v = 0; v < chart.vertices.size(); ++v)
    if (u.freeIndex[v] >= 0) points[std::size_t(u.freeIndex[v])] = chart.positions[v];
  return nestedDissectionOrder(points, offsets, neighbours);
}
#endif

// H x = rhs by the solver the options choose; nullopt where the factorization fails.
std::optional<Eigen::VectorXcd> solveHermitian(const Chart& chart, const Unknowns& u,
                                               const LowerMatrix& h, const Eigen::VectorXcd& rhs,
                                               const LscmOptions& options) {
  const HermitianMatrix H = Eigen::Map<const HermitianMatrix>(u.nFree, u.nFree, Eigen::Index(h.rows.size()),
                                                              h.colStart.data(), h.rows.data(), h.values.data());
  std::optional<std::vector<int>> order;
  if (options.vertexOrder) order = restrictOrder(*options.vertexOrder, u.freeIndex);
#ifdef JZ_HAVE_CHOLMOD
  if (options.solver == LscmSolver::Cholmod ||
      (options.solver == LscmSolver::Auto && u.nFree >= kCholmodMinVertices))
    return solveCholmod(H, rhs, order ? std::move(*order) : freeVertexOrder(chart, u, h));
#else
  (void)chart;
#endif
  return solveSimplicial(H, rhs, order ? &*order : nullptr);
}

}  // namespace

bool cholmodAvailable() {
#ifdef JZ_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

Chart computeLscm(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces,
                  const LscmOptions& options) {
  Chart chart = Chart::fromFaces(mesh, faces);
  const int n = int(chart.vertices.size());
  JZ_ASSERT(n >= 3, "LSCM needs at least one triangle");
  if (options.vertexOrder) checkVertexOrder(*options.vertexOrder, chart.vertices.size(), "LSCM");
  std::vector<int> pins;
  std::vector<Vec2> pinUv;
  choosePins(chart, options, pins, pinUv);

  // Solve in Lévy et al.'s complex form: with G_j = g_j.x + i g_j.y and U_j = u_j + i v_j,
  // r1 + i r2 = sum_j G_j U_j, so E = sum_T A/2 |sum_j G_j U_j|^2 = U^H H U with the
  // Hermitian V x V matrix H = sum_T A/2 G^H G. Same minimizer as the real 2V x 2V system
  // (lscmQuadraticForm), but half the dimension and a quarter of the non-zeros, which makes
  // the sparse factorization about twice as fast.
  const Unknowns u = numberUnknowns(n, pins, pinUv);
  LowerMatrix h;
  hermitianPattern(chart, u, h);
  Eigen::VectorXcd rhs;
  assemble(mesh, chart, u, h, rhs);
  const std::optional<Eigen::VectorXcd> x = solveHermitian(chart, u, h, rhs, options);
  if (!x) {
    std::size_t degenerate = 0;
    for (std::size_t i = 0; i < chart.faces.size(); ++i) degenerate += !(chart.faceArea(mesh, i) > 0);
    throw Error(ErrorCode::SolverFailed,
                "LSCM: the region cannot be flattened (sparse factorization failed; " +
                    std::to_string(degenerate) + " of its " + std::to_string(chart.faces.size()) +
                    " triangles are degenerate)");
  }
  if (!x->allFinite()) throw Error(ErrorCode::SolverFailed, "LSCM: solve failed");

  chart.uv.assign(std::size_t(n), Vec2(0));
  for (int v = 0; v < n; ++v) {
    const C z = u.freeIndex[std::size_t(v)] >= 0 ? (*x)[u.freeIndex[std::size_t(v)]] : u.pinnedValue[std::size_t(v)];
    chart.uv[std::size_t(v)] = Vec2(z.real(), z.imag());
  }
  return chart;
}

Eigen::SparseMatrix<double> lscmQuadraticForm(const surface::Mesh& mesh, const Chart& chart) {
  const int n = int(chart.vertices.size());
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t i = 0; i < chart.triangles.size(); ++i) {
    const TriangleGradients tg = gradients(chart.facePositions(mesh, i));
    triangleBlock(tg, chart.triangles[i],
                  [&](int r, int c, double value) { triplets.emplace_back(r, c, value); });
  }
  Eigen::SparseMatrix<double> Q(2 * n, 2 * n);
  Q.setFromTriplets(triplets.begin(), triplets.end());
  return Q;
}

double lscmEnergy(const surface::Mesh& mesh, const Chart& chart) {
  const int n = int(chart.vertices.size());
  Eigen::VectorXd U(2 * n);
  for (int v = 0; v < n; ++v) {
    U[2 * v] = chart.uv[v].x;
    U[2 * v + 1] = chart.uv[v].y;
  }
  return U.dot(lscmQuadraticForm(mesh, chart) * U);
}

}  // namespace jz::param
