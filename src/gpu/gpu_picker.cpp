#include "gpu/gpu_picker.h"

#include <algorithm>
#include <bit>
#include <vector>

#include "spv/pick_comp.h"

namespace jz::gpu {
namespace {

constexpr std::uint32_t kGroupSize = 256;  // local_size_x in pick.comp
// Workgroups per dispatch, each leaving one candidate; the grid-stride loop covers the rest.
// A real GPU wants many groups in flight. lavapipe runs a group's barriers as coroutine
// switches on the CPU, so each extra group costs: on 100k faces 256 groups took 8.9 ms,
// 32 groups 1.2 ms, 8 groups 1.0 ms (bench_gpu, 2 cores).
constexpr std::uint32_t kMaxGroupsGpu = 1024;
constexpr std::uint32_t kMaxGroupsCpu = 32;
// The last step of the reduction is on the host: at most 1024 candidates are 8 KiB, read back
// after the fence we wait on anyway, and the loop over them costs about a microsecond, while a
// second dispatch would add a barrier and a launch (tens of microseconds on lavapipe).

struct Push {
  glm::vec4 origin;
  glm::vec4 direction;
  std::uint32_t triangleCount;
  std::uint32_t pad[3];
};

FaceKernelGrid oneCandidatePerGroup(const Context& ctx, std::uint32_t faceCount) {
  const std::uint32_t groups = std::clamp((faceCount + kGroupSize - 1) / kGroupSize, 1u,
                                          ctx.isCpuDevice() ? kMaxGroupsCpu : kMaxGroupsGpu);
  return {groups, VkDeviceSize(groups) * sizeof(glm::uvec2)};
}

}  // namespace

GpuPicker::GpuPicker(Context& ctx, const TriangleSoup& soup)
    : kernel_(ctx, soup, {JZ_SPIRV(jz_spv_pick_comp), sizeof(Push)}, oneCandidatePerGroup) {}

std::optional<PickHit> GpuPicker::pick(const Ray& ray) {
  if (kernel_.faceCount() == 0) return std::nullopt;
  Push push{};
  push.origin = glm::vec4(glm::vec3(ray.origin - kernel_.centre()), 0.0f);
  push.direction = glm::vec4(glm::vec3(ray.direction), 0.0f);
  push.triangleCount = kernel_.faceCount();
  std::vector<glm::uvec2> c(kernel_.groups());
  kernel_.run(&push, c.data(), c.size() * sizeof(glm::uvec2));
  // Non-negative floats order like their bit patterns, so (bits, id) compares as (t, id).
  const glm::uvec2 best = *std::min_element(c.begin(), c.end(), [](glm::uvec2 a, glm::uvec2 b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (best.y == 0xFFFFFFFFu) return std::nullopt;
  const double t = std::bit_cast<float>(best.x);
  return PickHit{best.y, t, ray.origin + t * ray.direction};
}

}  // namespace jz::gpu
