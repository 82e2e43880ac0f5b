#pragma once
// One Vulkan context and offscreen renderer for a process, made on first use: lavapipe's
// start-up and shader compilation cost ~100 ms, so work that needs no GPU never pays for it.
// The command line and the scene application (apply/apply_scene.h) share it.
#include <cstdint>
#include <memory>

#include "gpu/context.h"
#include "render/mesh_renderer.h"

namespace jz::render {

class LazyGpu {
 public:
  LazyGpu() = default;
  LazyGpu(const LazyGpu&) = delete;
  LazyGpu& operator=(const LazyGpu&) = delete;
  /// Adds the validation layer's message count (JZ_VULKAN_VALIDATION=1) to
  /// validationMessagesSeen(); the CLI fails the command if it is not zero.
  ~LazyGpu();
  /// The context; JZ_VULKAN_VALIDATION=1 in the environment turns the validation layer on.
  gpu::Context& context();
  [[nodiscard]] std::uint32_t validationMessages() const;
  MeshRenderer& renderer();

 private:
  std::unique_ptr<gpu::Context> ctx_;
  std::unique_ptr<MeshRenderer> renderer_;
};

/// Vulkan validation messages of every LazyGpu of this process so far (a command that misuses
/// Vulkan must not pass its tests).
std::uint32_t validationMessagesSeen();

}  // namespace jz::render
