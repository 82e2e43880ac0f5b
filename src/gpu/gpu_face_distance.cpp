#include "gpu/gpu_face_distance.h"

#include "spv/face_distance_comp.h"

namespace jz::gpu {
namespace {

struct Push {
  glm::vec4 point;
  std::uint32_t triangleCount;
  std::uint32_t pad[3];
};

}  // namespace

GpuFaceDistance::GpuFaceDistance(Context& ctx, const TriangleSoup& soup)
    : kernel_(ctx, soup, {JZ_SPIRV(jz_spv_face_distance_comp), sizeof(Push)}, oneFloatPerFace) {}

std::vector<float> GpuFaceDistance::distances(const Vec3& p) {
  std::vector<float> out(kernel_.faceCount());
  if (out.empty()) return out;
  Push push{};
  push.point = glm::vec4(glm::vec3(p - kernel_.centre()), 0.0f);
  push.triangleCount = kernel_.faceCount();
  kernel_.run(&push, out.data(), out.size() * sizeof(float));
  return out;
}

}  // namespace jz::gpu
