#include "surface/geodesic_distance.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.h"
#include "surface/face_reader.h"
#include "surface/id_marks.h"
#include "surface/mesh_defects.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {
namespace {

// Nearest-source queries for the patch test: sources hashed into cubes of the patch radius.
struct SourceGrid {
  double cell;
  std::unordered_map<std::int64_t, std::vector<Vec3>> cells;
  static std::int64_t key(long x, long y, long z) {
    return (std::int64_t(x & 0x1fffff) << 42) | (std::int64_t(y & 0x1fffff) << 21) | std::int64_t(z & 0x1fffff);
  }
  SourceGrid(const std::vector<SurfacePoint>& s, double c) : cell(c) {
    for (const auto& p : s) cells[key(cellOf(p.position.x), cellOf(p.position.y), cellOf(p.position.z))].push_back(p.position);
  }
  long cellOf(double v) const { return long(std::floor(v / cell)); }
  // Smallest distance from point p to a source, or +inf when none is within one cell.
  double pointDistance(const Vec3& p) const {
    double best = std::numeric_limits<double>::infinity();
    const long cx = cellOf(p.x), cy = cellOf(p.y), cz = cellOf(p.z);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (const Vec3& q : it->second) best = std::min(best, glm::length(p - q));
        }
    return best;
  }
  // Smallest distance from triangle to a source, or +inf when none is within one cell.
  double distance(const std::array<Vec3, 3>& t) const {
    const Vec3 c = (t[0] + t[1] + t[2]) / 3.0;
    double best = std::numeric_limits<double>::infinity();
    const long cx = cellOf(c.x), cy = cellOf(c.y), cz = cellOf(c.z);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (const Vec3& p : it->second) best = std::min(best, pointTriangleDistance(p, t[0], t[1], t[2]));
        }
    return best;
  }
};

double cotangent(const Vec3& a, const Vec3& b) {  // cot of the angle between a and b
  const double s = glm::length(glm::cross(a, b));
  return s > 1e-300 ? glm::dot(a, b) / s : 0.0;
}

}  // namespace

// A system that cannot be factored: a zero-area face in the patch gives its vertices no mass
// and its edges no stiffness (fuzz_place_cut: an anchor on a degenerate face of
// cgal_degtri_sliding.obj). That is the input's defect (a user error, as when a region touches
// one); anything else is ours.
void LocalGeodesic::refuseDegenerate(const Mesh& mesh, const char* system) const {
  for (FaceId f : patchFaces_) {
    const auto p = mesh.facePositions(f);
    if (!(glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) > 0))
      throw Error(ErrorCode::MeshDefect,
                  "geodesic distance: the surface near the anchor has a zero-area face (at vertex " +
                      std::to_string(mesh.inputVertex(mesh.faceVertices(f)[0]) + 1) +
                      "; `jianzhi info MESH -v` lists the defects): move the anchor away or " + kRepairHint);
  }
  throw Error(ErrorCode::SolverFailed, std::string("geodesic distance: the ") + system + " system cannot be factored");
}

namespace {

// 1. The patch: faces connected to the sources through faces within reach of them (every
// face read goes to visited).
std::vector<FaceId> growPatch(const Mesh& mesh, const FaceReader& read, const std::vector<SurfacePoint>& sources,
                              const SourceGrid& grid, double reach, std::vector<FaceId>* visited) {
  std::vector<FaceId> patch;
  const MarksLease in;
  in->reset(mesh.faceCount());
  for (const auto& s : sources)
    if (in->insert(s.face)) patch.push_back(s.face);
  for (std::size_t i = 0; i < patch.size(); ++i) {
    const FaceId f = patch[i];
    if (visited) visited->push_back(f);
    for (FaceId g : read.neighbors(f)) {
      if (g == kInvalid || mesh.isDeleted(g) || !in->insert(g)) continue;
      if (grid.distance(read.positions(g)) < reach) {
        patch.push_back(g);
      } else if (visited) {
        visited->push_back(g);
      }
    }
  }
  return patch;
}

// 2. Cotan stiffness K (positive semidefinite, K = -L), lumped mass M, the mean edge length h
// of the patch, and per face what the divergence (4.) reads again: its corners' patch indices
// and positions, its unit normal and the cotangent at each corner.
struct PatchFace {
  std::array<int, 3> local;
  std::array<Vec3, 3> p;
  std::array<double, 3> cot;  // cot[c]: the angle at corner c
  Vec3 normal;                // unit; zero for a zero-area face
};

struct CotanSystem {
  Eigen::SparseMatrix<double> K;
  Eigen::VectorXd mass;
  double h = 0;
  std::vector<PatchFace> faces;
};

CotanSystem cotanSystem(const FaceReader& read, const std::vector<FaceId>& faces, const std::vector<int>& local,
                        int n) {
  CotanSystem c;
  std::vector<Eigen::Triplet<double>> kt;
  kt.reserve(faces.size() * 12);
  c.mass = Eigen::VectorXd::Zero(n);
  c.faces.resize(faces.size());
  double edgeSum = 0;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    PatchFace& pf = c.faces[fi];
    const auto vi = read.vertices(faces[fi]);
    const auto& p = pf.p;
    for (int k = 0; k < 3; ++k) {
      pf.local[std::size_t(k)] = local[std::size_t(vi[std::size_t(k)])];
      pf.p[std::size_t(k)] = read.position(vi[std::size_t(k)]);
    }
    const Vec3 nrm = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double a2 = glm::length(nrm);
    pf.normal = a2 > 0 ? nrm / a2 : Vec3(0);
    const double area = 0.5 * a2;
    for (int k = 0; k < 3; ++k) {
      const int i = pf.local[std::size_t(k)], j = pf.local[std::size_t((k + 1) % 3)];
      const int o = (k + 2) % 3;  // the corner opposite edge (i, j)
      const double cot = cotangent(p[std::size_t(k)] - p[std::size_t(o)], p[std::size_t((k + 1) % 3)] - p[std::size_t(o)]);
      pf.cot[std::size_t(o)] = cot;
      const double w = 0.5 * cot;
      kt.emplace_back(i, j, -w);
      kt.emplace_back(j, i, -w);
      kt.emplace_back(i, i, w);
      kt.emplace_back(j, j, w);
      c.mass[i] += area / 3;
      edgeSum += glm::length(p[std::size_t((k + 1) % 3)] - p[std::size_t(k)]);
    }
  }
  c.K = Eigen::SparseMatrix<double>(n, n);
  c.K.setFromTriplets(kt.begin(), kt.end());
  c.h = edgeSum / double(3 * faces.size());
  return c;
}

// 4. X = -grad u / |grad u| per face; its integrated divergence per vertex.
Eigen::VectorXd divergence(const std::vector<PatchFace>& faces, const Eigen::VectorXd& u) {
  Eigen::VectorXd div = Eigen::VectorXd::Zero(u.size());
  for (const PatchFace& pf : faces) {
    if (pf.normal == Vec3(0)) continue;
    const auto& p = pf.p;
    Vec3 grad(0);
    for (int k = 0; k < 3; ++k)
      grad += u[pf.local[std::size_t(k)]] * glm::cross(pf.normal, p[std::size_t((k + 2) % 3)] - p[std::size_t((k + 1) % 3)]);
    const double gl = glm::length(grad);
    if (!(gl > 0)) continue;
    const Vec3 X = -grad / gl;
    for (int k = 0; k < 3; ++k) {
      const Vec3 &pi = p[std::size_t(k)], &pj = p[std::size_t((k + 1) % 3)], &pk = p[std::size_t((k + 2) % 3)];
      // cot is symmetric in its two edge vectors (the same bits either way round)
      const double cotK = pf.cot[std::size_t((k + 2) % 3)], cotJ = pf.cot[std::size_t((k + 1) % 3)];
      div[pf.local[std::size_t(k)]] += 0.5 * (cotK * glm::dot(pj - pi, X) + cotJ * glm::dot(pk - pi, X));
    }
  }
  return div;
}

// 6. The Poisson solution is defined up to a constant. Close to the sources (2 to 5 mean
// edges h away) the surface distance is the straight one to second order, so the constant is
// the median of phi - Euclidean distance there (the median ignores vertices across a thin
// gap, which are near in space only); none where no vertex is that near. Matching phi at the
// source point itself would be off by the rounding the heat step gives the distance's cone tip.
std::optional<double> medianOffset(const Mesh& mesh, const std::vector<VertexId>& verts, const Eigen::VectorXd& phi,
                                   const SourceGrid& grid, double h) {
  std::vector<double> offsets;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const double e = grid.pointDistance(mesh.position(verts[i]));
    if (e >= 2 * h && e <= 5 * h) offsets.push_back(phi[Eigen::Index(i)] - e);
  }
  if (offsets.empty()) return std::nullopt;
  std::nth_element(offsets.begin(), offsets.begin() + long(offsets.size() / 2), offsets.end());
  return offsets[offsets.size() / 2];
}

}  // namespace

LocalGeodesic::LocalGeodesic(const Mesh& mesh, const std::vector<SurfacePoint>& sources,
                             double radius, const GeodesicOptions& options,
                             std::vector<FaceId>* visited)
    : mesh_(&mesh) {
  JZ_ASSERT(!sources.empty() && radius > 0, "geodesic distance needs sources and a radius");
  double maxEdge = 0;
  for (const auto& s : sources) {
    JZ_ASSERT(s.face >= 0 && std::size_t(s.face) < mesh.faceCount(), "source face out of range");
    sourceFace_[s.face] = true;
    const auto p = mesh.facePositions(s.face);
    for (int k = 0; k < 3; ++k) maxEdge = std::max(maxEdge, glm::length(p[k] - p[(k + 1) % 3]));
  }
  const double reach = radius * (1 + options.margin) + 2 * maxEdge;
  const SourceGrid grid(sources, reach);
  const FaceReader read(mesh);
  patchFaces_ = growPatch(mesh, read, sources, grid, reach, visited);
  std::vector<VertexId> verts;
  local_.assign(mesh.vertexCount(), -1);
  for (FaceId f : patchFaces_)
    for (VertexId v : read.vertices(f))
      if (int& l = local_[std::size_t(v)]; l < 0) l = int(verts.size()), verts.push_back(v);
  const int n = int(verts.size());
  const CotanSystem c = cotanSystem(read, patchFaces_, local_, n);
  const double t = options.timeFactor * c.h * c.h;
  // 3. Heat flow: (M + t K) u = delta (each source spread on its face's vertices by bary).
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  for (const auto& s : sources) {
    const auto vi = mesh.faceVertices(s.face);
    for (int k = 0; k < 3; ++k) delta[local_[std::size_t(vi[k])]] += s.bary[k];
  }
  Eigen::SparseMatrix<double> A = c.K * t;
  for (int i = 0; i < n; ++i) A.coeffRef(i, i) += c.mass[i];
  // The heat and Poisson systems share K's pattern (the mass only adds to its diagonal, which
  // K holds): one ordering and symbolic analysis serve both factorizations.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.analyzePattern(A);
  ldlt.factorize(A);
  if (ldlt.info() != Eigen::Success) refuseDegenerate(mesh, "heat");
  const Eigen::VectorXd u = ldlt.solve(delta);
  const Eigen::VectorXd div = divergence(c.faces, u);
  // 5. Poisson: L phi = div X with L = -K; K is singular (constants), a tiny mass term fixes it.
  const double eps = 1e-10 * c.K.diagonal().mean() / std::max(c.mass.mean(), 1e-300);
  Eigen::SparseMatrix<double> P = c.K;
  for (int i = 0; i < n; ++i) P.coeffRef(i, i) += eps * c.mass[i];
  ldlt.factorize(P);
  if (ldlt.info() != Eigen::Success) refuseDegenerate(mesh, "Poisson");
  const Eigen::VectorXd phi = ldlt.solve(-div);
  dist_.assign(phi.data(), phi.data() + n);
  double shift = std::numeric_limits<double>::infinity();
  if (const auto median = medianOffset(mesh, verts, phi, grid, c.h)) {
    shift = *median;
  } else {
    for (const auto& s : sources) shift = std::min(shift, pointDistance(s));
  }
  for (double& d : dist_) d = std::max(0.0, d - shift);
}

double LocalGeodesic::vertexDistance(VertexId v) const {
  const int l = std::size_t(v) < local_.size() ? local_[std::size_t(v)] : -1;
  return l < 0 ? std::numeric_limits<double>::infinity() : dist_[std::size_t(l)];
}

double LocalGeodesic::faceDistance(FaceId f) const {
  if (sourceFace_.count(f)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (VertexId v : mesh_->faceVertices(f)) d = std::min(d, vertexDistance(v));
  if (!std::isfinite(d)) return d;
  // Every point of the face is within its longest edge of a corner: d - edge is a lower bound
  // of the face's own (closest point) distance.
  const auto p = mesh_->facePositions(f);
  double edge = 0;
  for (int k = 0; k < 3; ++k) edge = std::max(edge, glm::length(p[k] - p[(k + 1) % 3]));
  return std::max(0.0, d - edge);
}

double LocalGeodesic::pointDistance(const SurfacePoint& p) const {
  const auto vi = mesh_->faceVertices(p.face);
  double d = 0;
  for (int k = 0; k < 3; ++k) d += p.bary[k] * vertexDistance(vi[k]);
  return d;
}

}  // namespace jz::surface
