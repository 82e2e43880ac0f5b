#pragma once
// The viewer's GPU copy of a mesh edited in place (scene::Engine's live mesh), patched after an
// edit instead of uploaded again: one slot of three corners per face id (primitive i is face
// i, so the triangle-ID pass names faces directly; a deleted face is a degenerate triangle that
// rasterizes nothing), buffers with room to grow, and per edit only the slots of the faces that
// changed and of the faces around their vertices (whose crease normals and rims they change)
// are written. The shading is that of uploadMesh (render/gpu_mesh.h): crease-split
// angle-weighted vertex normals (surface/crease_normals.h) and rim edges for the outline.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "gpu/context.h"
#include "render/gpu_mesh.h"
#include "surface/mesh.h"

namespace jz::render {

class LiveGpuMesh {
 public:
  explicit LiveGpuMesh(gpu::Context& ctx, double creaseDeg = 40.0);

  /// Everything from mesh, with capacity for half as many faces again.
  void rebuild(const surface::Mesh& mesh);
  /// After faces `changed` (ids, repeats allowed) were added to or deleted from mesh since the
  /// last rebuild/patch (vertices are only ever added, never moved): writes the slots they
  /// reach. Rebuilds when the mesh outgrew the capacity. The device must not be using the
  /// buffers (the caller waited for its last frame).
  void patch(const surface::Mesh& mesh, const std::vector<surface::FaceId>& changed);

  /// For MeshPass::recordDraw: faceCount is the face id range (deleted slots included).
  [[nodiscard]] const GpuMesh& mesh() const { return gpu_; }

  struct Stats {
    bool rebuilt = false;
    std::size_t slotsWritten = 0;  // faces whose three corners were written
    std::size_t bytesWritten = 0;  // positions, normals, indices and rims sent to the device
  };
  [[nodiscard]] const Stats& lastStats() const { return stats_; }

 private:
  void writeSlots(const surface::Mesh& mesh, const std::vector<std::uint32_t>& faces);
  void writeRims();
  [[nodiscard]] glm::vec3 cornerNormal(std::uint32_t f, int k) const;
  void faceGeometry(std::uint32_t f);
  void recomputeRims(std::uint32_t f);
  [[nodiscard]] bool alive(std::uint32_t f) const { return f < alive_.size() && alive_[f]; }

  gpu::Context& ctx_;
  double cosCrease_;
  GpuMesh gpu_;
  std::size_t capacity_ = 0;      // face slots the buffers hold
  std::size_t rimCapacity_ = 0;   // rim edges the rim buffer holds
  // CPU mirror: positions as float (as a TriangleSoup holds them), faces per slot.
  std::vector<glm::vec3> positions_;
  std::vector<std::array<std::uint32_t, 3>> faces_;
  std::vector<char> alive_;
  std::vector<std::vector<std::uint32_t>> vertexFaces_;  // live faces around each vertex
  std::vector<Vec3> faceNormal_;                         // unit or zero
  std::vector<std::array<double, 3>> cornerAngle_;
  struct Rim {
    glm::vec3 a, b;  // relative to the centre
    std::uint32_t face;
  };
  std::unordered_map<std::uint32_t, std::vector<Rim>> rims_;  // faces with boundary edges
  Stats stats_;
};

}  // namespace jz::render
