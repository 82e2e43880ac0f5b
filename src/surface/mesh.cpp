#include "surface/mesh.h"

#include <algorithm>

#include "core/error.h"
#include "surface/face_reader.h"
#include "surface/mesh_impl.h"
#include "surface/om_messages.h"
#include "surface/triangle_geometry.h"

namespace jz::surface {

Mesh::Mesh() : impl_(std::make_unique<Impl>()) {}
Mesh::~Mesh() = default;
// A copy of an OpenMesh mesh has capacity == size: the reserved counters must not be copied.
Mesh::Mesh(const Mesh& other) : impl_(std::make_unique<Impl>()) {
  impl_->om = other.impl_->om;
  impl_->canon = other.impl_->canon;
}
Mesh& Mesh::operator=(const Mesh& other) {
  if (this != &other) {
    impl_->om = other.impl_->om;
    impl_->canon = other.impl_->canon;
    impl_->reservedVertices = impl_->reservedEdges = impl_->reservedFaces = 0;
  }
  return *this;
}

void Mesh::reserveForEdits(std::size_t extraFaces) {
  OmMesh& om = impl_->om;
  impl_->reservedVertices = std::max(impl_->reservedVertices, om.n_vertices() + extraFaces);
  impl_->reservedEdges = std::max(impl_->reservedEdges, om.n_edges() + 2 * extraFaces);
  impl_->reservedFaces = std::max(impl_->reservedFaces, om.n_faces() + extraFaces);
  om.reserve(impl_->reservedVertices, impl_->reservedEdges, impl_->reservedFaces);
}
Mesh::Mesh(Mesh&&) noexcept = default;
Mesh& Mesh::operator=(Mesh&&) noexcept = default;

Mesh Mesh::fromTriangles(const std::vector<Vec3>& positions,
                         const std::vector<std::array<VertexId, 3>>& triangles,
                         std::size_t* skipped) {
  Mesh m;
  OmMesh& om = m.impl_->om;
  om.reserve(positions.size(), triangles.size() * 3 / 2, triangles.size());
  std::vector<OmMesh::VertexHandle> vh;
  vh.reserve(positions.size());
  for (const Vec3& p : positions) vh.push_back(om.add_vertex(toPoint(p)));
  std::size_t bad = 0;
  CaptureOmErr quiet;  // rejected faces are counted in *skipped, not printed
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k)
      JZ_ASSERT(t[k] >= 0 && std::size_t(t[k]) < positions.size(), "vertex index out of range");
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++bad;
      continue;
    }
    if (!m.impl_->addFace(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid()) ++bad;
  }
  if (skipped) *skipped = bad;
  return m;
}

std::size_t Mesh::vertexCount() const { return impl_->om.n_vertices(); }
std::size_t Mesh::faceCount() const { return impl_->om.n_faces(); }

bool Mesh::isDeleted(FaceId f) const {
  const OmMesh& om = impl_->om;
  return om.has_face_status() && om.status(OmMesh::FaceHandle(f)).deleted();
}

std::size_t Mesh::liveFaceCount() const {
  const OmMesh& om = impl_->om;
  if (!om.has_face_status()) return om.n_faces();
  std::size_t n = 0;
  for (auto f : om.faces()) n += !om.status(f).deleted();  // faces() skips deleted ones
  return n;
}

Vec3 Mesh::position(VertexId v) const {
  return toVec3(impl_->om.point(OmMesh::VertexHandle(v)));
}

// The halfedge of f whose from-vertex comes first in the canonical order: the smallest
// position (lexicographic x, y, z), ties broken by the next positions around the face. Every
// per-face accessor starts there, so a face reads the same whatever rotation it was added
// with: the engine re-adds faces when it undoes a cut, and its results must not depend on
// that (engine.h: same mesh as a from-scratch run, bit for bit). Computed once per face, when
// it is added (Mesh::Impl::addFace); the accessors read the stored rotation.
OmMesh::HalfedgeHandle computeCanonicalHalfedge(const OmMesh& om, OmMesh::FaceHandle f) {
  const auto h0 = om.halfedge_handle(f);
  const auto h1 = om.next_halfedge_handle(h0), h2 = om.next_halfedge_handle(h1);
  const OmMesh::Point& p0 = om.point(om.from_vertex_handle(h0));
  const OmMesh::Point& p1 = om.point(om.from_vertex_handle(h1));
  const OmMesh::Point& p2 = om.point(om.from_vertex_handle(h2));
  auto less = [](const OmMesh::Point& a, const OmMesh::Point& b) {
    if (a[0] != b[0]) return a[0] < b[0];
    if (a[1] != b[1]) return a[1] < b[1];
    return a[2] < b[2];
  };
  // Compare the three rotations (p0 p1 p2), (p1 p2 p0), (p2 p0 p1) lexicographically.
  auto rotLess = [&](const OmMesh::Point& a0, const OmMesh::Point& a1, const OmMesh::Point& a2,
                     const OmMesh::Point& b0, const OmMesh::Point& b1, const OmMesh::Point& b2) {
    if (less(a0, b0) || less(b0, a0)) return less(a0, b0);
    if (less(a1, b1) || less(b1, a1)) return less(a1, b1);
    return less(a2, b2);
  };
  OmMesh::HalfedgeHandle best = h0;
  const OmMesh::Point *b0 = &p0, *b1 = &p1, *b2 = &p2;
  if (rotLess(p1, p2, p0, *b0, *b1, *b2)) best = h1, b0 = &p1, b1 = &p2, b2 = &p0;
  if (rotLess(p2, p0, p1, *b0, *b1, *b2)) best = h2;
  return best;
}

std::size_t staleRotations(const Mesh& mesh) {
  const Mesh::Impl& impl = mesh.impl();
  const FaceReader read(mesh);
  std::size_t n = 0;
  for (auto f : impl.om.faces())  // faces() skips deleted ones
    n += read.canonical(f.idx()) != computeCanonicalHalfedge(impl.om, f);
  return n;
}

std::array<VertexId, 3> Mesh::faceVertices(FaceId f) const { return FaceReader(*this).vertices(f); }

std::array<Vec3, 3> Mesh::facePositions(FaceId f) const {
  const auto v = faceVertices(f);
  return {position(v[0]), position(v[1]), position(v[2])};
}

Vec3 Mesh::pointAt(FaceId f, const Vec3& bary) const {
  const auto p = facePositions(f);
  return bary.x * p[0] + bary.y * p[1] + bary.z * p[2];
}

std::array<FaceId, 3> Mesh::faceNeighbors(FaceId f) const { return FaceReader(*this).neighbors(f); }

double Mesh::faceArea(FaceId f) const {
  const auto p = facePositions(f);
  return triangleArea(p[0], p[1], p[2]);
}

Vec3 Mesh::faceNormal(FaceId f) const {
  const auto p = facePositions(f);
  const Vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  const double len = glm::length(n);
  return len > 0 ? n / len : Vec3(0);
}

Box3 Mesh::bounds() const {
  Box3 b;
  for (auto v : impl_->om.vertices()) b.extend(toVec3(impl_->om.point(v)));
  return b;
}

double Mesh::longestEdge() const {
  double best = 0;
  const OmMesh& om = impl_->om;
  for (auto e : om.edges()) best = std::max(best, double(om.calc_edge_length(e)));
  return best;
}

std::vector<Vec3> Mesh::positions() const {
  std::vector<Vec3> out;
  out.reserve(vertexCount());
  for (auto v : impl_->om.vertices()) out.push_back(toVec3(impl_->om.point(v)));
  return out;
}

std::vector<std::array<VertexId, 3>> Mesh::triangles() const {
  std::vector<std::array<VertexId, 3>> out;
  out.reserve(faceCount());
  for (std::size_t f = 0; f < faceCount(); ++f) out.push_back(faceVertices(FaceId(f)));
  return out;
}

TriangleSoup Mesh::toSoup(std::vector<FaceId>* faceOfTriangle) const {
  TriangleSoup s;
  const OmMesh& om = impl_->om;
  // All vertex slots are kept (deleted or unused ones are simply not referenced), so the
  // soup's vertex i is the mesh's vertex i.
  s.positions.reserve(om.n_vertices());
  for (std::size_t v = 0; v < om.n_vertices(); ++v)
    s.positions.push_back(glm::vec3(toVec3(om.point(OmMesh::VertexHandle(int(v))))));
  s.triangles.reserve(faceCount());
  if (faceOfTriangle) faceOfTriangle->clear();
  for (std::size_t f = 0; f < faceCount(); ++f) {
    if (isDeleted(FaceId(f))) continue;
    const auto t = faceVertices(FaceId(f));
    s.triangles.emplace_back(t[0], t[1], t[2]);
    if (faceOfTriangle) faceOfTriangle->push_back(FaceId(f));
  }
  return s;
}

}  // namespace jz::surface
