#pragma once
// Shader modules from SPIR-V embedded at build time (third_party/shaders.cmake turns
// shaders/mesh.vert into "spv/mesh_vert.h" with `const uint32_t jz_spv_mesh_vert[]`).
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace jz::gpu {

struct SpirvCode {
  const std::uint32_t* words = nullptr;
  std::size_t bytes = 0;
};

/// SpirvCode of an embedded array: JZ_SPIRV(jz_spv_pick_comp).
#define JZ_SPIRV(array) (::jz::gpu::SpirvCode{array, sizeof(array)})

/// RAII VkShaderModule.
class ShaderModule {
 public:
  ShaderModule(Context& ctx, SpirvCode code);
  [[nodiscard]] VkShaderModule handle() const { return module_.get(); }

 private:
  Handle<vkDestroyShaderModule> module_;
};

}  // namespace jz::gpu
