#include "gpu/shader.h"

#include "core/error.h"
#include "gpu/vk_check.h"

namespace jz::gpu {

ShaderModule::ShaderModule(Context& ctx, SpirvCode code) {
  constexpr std::uint32_t kSpirvMagic = 0x07230203;
  if (!code.words || code.bytes < 20 || code.bytes % 4 != 0 || code.words[0] != kSpirvMagic)
    throw Error(ErrorCode::Internal, "embedded SPIR-V is not valid");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = code.bytes;
  info.pCode = code.words;
  VkShaderModule module = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
  module_ = Handle<vkDestroyShaderModule>(ctx.device(), module);
}

}  // namespace jz::gpu
