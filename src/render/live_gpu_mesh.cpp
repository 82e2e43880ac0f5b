#include "render/live_gpu_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/error.h"

namespace jz::render {
namespace {

constexpr VkBufferUsageFlags kVertex = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;

gpu::Buffer deviceBuffer(gpu::Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  return gpu::Buffer(ctx, std::max<VkDeviceSize>(bytes, 16), usage, gpu::MemoryUse::DeviceLocal);
}

}  // namespace

LiveGpuMesh::LiveGpuMesh(gpu::Context& ctx, double creaseDeg)
    : ctx_(ctx), cosCrease_(std::cos(creaseDeg * std::numbers::pi / 180.0)) {
  if (!(creaseDeg >= 0 && creaseDeg <= 180))
    throw Error(ErrorCode::InvalidArgument,
                "crease angle must be in [0, 180] degrees, got " + std::to_string(creaseDeg));
}

void LiveGpuMesh::faceGeometry(std::uint32_t f) {
  // As surface::creaseNormals computes them, from the float positions a soup holds.
  Vec3 p[3];
  for (int k = 0; k < 3; ++k) p[k] = Vec3(positions_[faces_[f][k]]);
  const Vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  const double len = glm::length(n);
  faceNormal_[f] = len > 0 && std::isfinite(len) ? n / len : Vec3(0);
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
    const double la = glm::length(a), lb = glm::length(b);
    cornerAngle_[f][k] =
        la > 0 && lb > 0 ? std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) : 0.0;
  }
}

glm::vec3 LiveGpuMesh::cornerNormal(std::uint32_t f, int k) const {
  // The smooth fan of corner k of face f around its vertex v (surface/crease_normals.h): faces
  // around v joined across edges v-w that exactly one face runs each way and that bend less
  // than the crease angle; the angle-weighted sum of the fan's face normals.
  const std::uint32_t v = faces_[f][k];
  const std::vector<std::uint32_t>& around = vertexFaces_[v];
  const std::size_t n = around.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto cornerOf = [&](std::uint32_t g) {
    for (int j = 0; j < 3; ++j)
      if (faces_[g][j] == v) return j;
    return -1;
  };
  // Directed edges out of v (v -> next) and into v (prev -> v) per face around v.
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t g = around[i];
    const int j = cornerOf(g);
    const std::uint32_t w = faces_[g][(j + 1) % 3];  // g runs v -> w
    std::size_t twin = n, sameWay = 0, otherWay = 0;
    for (std::size_t t = 0; t < n; ++t) {
      const std::uint32_t h = around[t];
      const int jh = cornerOf(h);
      if (faces_[h][(jh + 1) % 3] == w) ++sameWay;                  // h runs v -> w
      if (faces_[h][(jh + 2) % 3] == w) ++otherWay, twin = t;       // h runs w -> v
    }
    if (sameWay != 1 || otherWay != 1 || twin == i) continue;
    const std::uint32_t h = around[twin];
    if (faceNormal_[g] == Vec3(0) || faceNormal_[h] == Vec3(0)) continue;
    if (glm::dot(faceNormal_[g], faceNormal_[h]) < cosCrease_ - 1e-12) continue;
    parent[find(i)] = find(twin);
  }
  std::size_t self = n;
  for (std::size_t i = 0; i < n; ++i)
    if (around[i] == f) self = i;
  Vec3 sum(0);
  if (self < n) {
    const std::size_t root = find(self);
    for (std::size_t i = 0; i < n; ++i)
      if (find(i) == root) sum += cornerAngle_[around[i]][cornerOf(around[i])] * faceNormal_[around[i]];
  }
  const double len = glm::length(sum);
  const glm::vec3 out = len > 1e-300 && std::isfinite(len) ? glm::vec3(sum / len) : glm::vec3(0, 0, 1);
  return glm::normalize(out);
}

void LiveGpuMesh::recomputeRims(std::uint32_t f) {
  // Edges of f no other live face uses (surface/boundary_edges.h): the rims of holes.
  rims_.erase(f);
  if (!alive(f)) return;
  std::vector<Rim> rims;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t a = faces_[f][k], b = faces_[f][(k + 1) % 3];
    int users = 0;
    for (std::uint32_t g : vertexFaces_[a]) {
      const auto& t = faces_[g];
      users += t[0] == b || t[1] == b || t[2] == b;
    }
    if (users == 1)
      rims.push_back({glm::vec3(Vec3(positions_[a]) - gpu_.centre), glm::vec3(Vec3(positions_[b]) - gpu_.centre), f});
  }
  if (!rims.empty()) rims_[f] = std::move(rims);
}

void LiveGpuMesh::rebuild(const surface::Mesh& mesh) {
  stats_ = {};
  stats_.rebuilt = true;
  const std::size_t nf = mesh.faceCount(), nv = mesh.vertexCount();
  positions_.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) positions_[v] = glm::vec3(mesh.position(surface::VertexId(v)));
  faces_.assign(nf, {0, 0, 0});
  alive_.assign(nf, 0);
  faceNormal_.assign(nf, Vec3(0));
  cornerAngle_.assign(nf, {0, 0, 0});
  vertexFaces_.assign(nv, {});
  for (std::size_t f = 0; f < nf; ++f) {
    if (mesh.isDeleted(surface::FaceId(f))) continue;
    const auto t = mesh.faceVertices(surface::FaceId(f));
    faces_[f] = {std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])};
    alive_[f] = 1;
    for (int k = 0; k < 3; ++k) vertexFaces_[std::size_t(t[k])].push_back(std::uint32_t(f));
    faceGeometry(std::uint32_t(f));
  }
  Box3 box;
  for (std::size_t v = 0; v < nv; ++v) box.extend(Vec3(positions_[v]));
  gpu_ = {};
  gpu_.centre = nv ? box.center() : Vec3(0);
  capacity_ = nf + nf / 2 + 1024;
  const VkDeviceSize corners = VkDeviceSize(capacity_) * 3;
  gpu_.positions = deviceBuffer(ctx_, corners * sizeof(glm::vec3), kVertex);
  gpu_.normals = deviceBuffer(ctx_, corners * sizeof(glm::vec3), kVertex);
  gpu_.indices = deviceBuffer(ctx_, corners * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  std::vector<std::uint32_t> identity(corners);
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = std::uint32_t(i);
  gpu_.indices.write(identity.data(), identity.size() * sizeof(std::uint32_t));
  stats_.bytesWritten += identity.size() * sizeof(std::uint32_t);
  gpu_.faceCount = std::uint32_t(nf);
  std::vector<std::uint32_t> all(nf);
  for (std::size_t f = 0; f < nf; ++f) all[f] = std::uint32_t(f);
  rims_.clear();
  for (std::uint32_t f : all) recomputeRims(f);
  rimCapacity_ = 0;
  writeSlots(mesh, all);
  writeRims();
}

void LiveGpuMesh::patch(const surface::Mesh& mesh, const std::vector<surface::FaceId>& changed) {
  if (mesh.faceCount() > capacity_ || gpu_.positions.handle() == VK_NULL_HANDLE) return rebuild(mesh);
  stats_ = {};
  for (std::size_t v = positions_.size(); v < mesh.vertexCount(); ++v)
    positions_.push_back(glm::vec3(mesh.position(surface::VertexId(v))));
  vertexFaces_.resize(positions_.size());
  const std::size_t nf = mesh.faceCount();
  faces_.resize(nf, {0, 0, 0});
  alive_.resize(nf, 0);
  faceNormal_.resize(nf, Vec3(0));
  cornerAngle_.resize(nf, {0, 0, 0});
  std::vector<std::uint32_t> ids;
  ids.reserve(changed.size());
  for (surface::FaceId f : changed)
    if (f >= 0 && std::size_t(f) < nf) ids.push_back(std::uint32_t(f));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  // Vertices whose fans changed: those of the faces that went and of those that came.
  std::vector<std::uint32_t> touched;
  for (std::uint32_t f : ids) {
    if (alive(f)) {
      for (std::uint32_t v : faces_[f]) {
        auto& around = vertexFaces_[v];
        around.erase(std::remove(around.begin(), around.end(), f), around.end());
        touched.push_back(v);
      }
      alive_[f] = 0;
    }
    if (!mesh.isDeleted(surface::FaceId(f))) {
      const auto t = mesh.faceVertices(surface::FaceId(f));
      faces_[f] = {std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])};
      alive_[f] = 1;
      for (std::uint32_t v : faces_[f]) {
        vertexFaces_[v].push_back(f);
        touched.push_back(v);
      }
      faceGeometry(f);
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  // Slots to write: the changed faces (a deleted one becomes degenerate) and every live face
  // around a touched vertex (its corner normals there, its rims).
  std::vector<std::uint32_t> slots = ids;
  for (std::uint32_t v : touched) slots.insert(slots.end(), vertexFaces_[v].begin(), vertexFaces_[v].end());
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  for (std::uint32_t f : slots) recomputeRims(f);
  gpu_.faceCount = std::uint32_t(nf);
  writeSlots(mesh, slots);
  writeRims();
}

void LiveGpuMesh::writeSlots(const surface::Mesh&, const std::vector<std::uint32_t>& faces) {
  // Runs of consecutive slots go out as one write each.
  std::vector<glm::vec3> pos, nor;
  std::size_t i = 0;
  while (i < faces.size()) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j] == faces[j - 1] + 1) ++j;
    pos.clear();
    nor.clear();
    for (std::size_t q = i; q < j; ++q) {
      const std::uint32_t f = faces[q];
      for (int k = 0; k < 3; ++k) {
        if (alive(f)) {
          pos.push_back(glm::vec3(Vec3(positions_[faces_[f][k]]) - gpu_.centre));
          nor.push_back(cornerNormal(f, k));
        } else {
          pos.emplace_back(0.0f);  // degenerate: covers no pixel
          nor.emplace_back(0.0f, 0.0f, 1.0f);
        }
      }
    }
    const VkDeviceSize offset = VkDeviceSize(faces[i]) * 3 * sizeof(glm::vec3);
    gpu_.positions.write(pos.data(), pos.size() * sizeof(glm::vec3), offset);
    gpu_.normals.write(nor.data(), nor.size() * sizeof(glm::vec3), offset);
    stats_.bytesWritten += 2 * pos.size() * sizeof(glm::vec3);
    stats_.slotsWritten += j - i;
    i = j;
  }
}

void LiveGpuMesh::writeRims() {
  static_assert(sizeof(Rim) == 28, "matches the vertex input of shaders/outline.vert");
  std::vector<std::uint32_t> order;
  order.reserve(rims_.size());
  for (const auto& [f, r] : rims_) order.push_back(f);
  std::sort(order.begin(), order.end());
  std::vector<Rim> all;
  for (std::uint32_t f : order) all.insert(all.end(), rims_[f].begin(), rims_[f].end());
  gpu_.rimEdgeCount = std::uint32_t(all.size());
  if (all.empty()) return;
  if (all.size() > rimCapacity_) {
    rimCapacity_ = all.size() * 2 + 256;
    gpu_.rimEdges = deviceBuffer(ctx_, rimCapacity_ * sizeof(Rim), kVertex);
  }
  gpu_.rimEdges.write(all.data(), all.size() * sizeof(Rim));
  stats_.bytesWritten += all.size() * sizeof(Rim);
}

}  // namespace jz::render
