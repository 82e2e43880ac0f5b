#include "gpu/compute_pipeline.h"

#include <vector>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace jz::gpu {

ComputePipeline::ComputePipeline(Context& ctx, SpirvCode code, std::uint32_t storageBuffers,
                                 std::uint32_t pushConstantBytes)
    : ctx_(ctx), bindings_(storageBuffers), pushBytes_(pushConstantBytes) {
  if (pushConstantBytes % 4 != 0 ||
      pushConstantBytes > ctx.properties().limits.maxPushConstantsSize)
    throw Error(ErrorCode::Internal, "push-constant block too large or unaligned");
  VkDevice dev = ctx.device();
  // A throw on the way destroys what the handles made so far hold.
  std::vector<VkDescriptorSetLayoutBinding> b(storageBuffers);
  for (std::uint32_t i = 0; i < storageBuffers; ++i)
    b[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = storageBuffers;
  setInfo.pBindings = b.data();
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateDescriptorSetLayout(dev, &setInfo, nullptr, &setLayout));
  setLayout_ = Handle<vkDestroyDescriptorSetLayout>(dev, setLayout);

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout;
  layoutInfo.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
  layoutInfo.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &layout));
  layout_ = Handle<vkDestroyPipelineLayout>(dev, layout);

  ShaderModule module(ctx, code);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.handle();
  info.stage.pName = "main";
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  pipeline_ = Handle<vkDestroyPipeline>(dev, pipeline);

  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storageBuffers};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 1;
  poolInfo.poolSizeCount = 1;
  poolInfo.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateDescriptorPool(dev, &poolInfo, nullptr, &pool));
  pool_ = Handle<vkDestroyDescriptorPool>(dev, pool);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &setLayout;
  JZ_VK_CHECK(vkAllocateDescriptorSets(dev, &alloc, &set_));
}

void ComputePipeline::bindBuffers(std::span<const Buffer* const> buffers) {
  if (buffers.size() != bindings_)
    throw Error(ErrorCode::Internal, "bindBuffers: wrong number of buffers");
  std::vector<VkDescriptorBufferInfo> infos;
  std::vector<VkWriteDescriptorSet> writes;
  infos.reserve(bindings_);
  for (const Buffer* b : buffers) infos.push_back({b->handle(), 0, VK_WHOLE_SIZE});
  for (std::uint32_t i = 0; i < bindings_; ++i) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = i;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = &infos[i];
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(ctx_.device(), bindings_, writes.data(), 0, nullptr);
}

void ComputePipeline::recordDispatch(VkCommandBuffer cmd, const void* push,
                                     std::uint32_t groupsX) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0,
                          nullptr);
  if (pushBytes_)
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes_, push);
  vkCmdDispatch(cmd, groupsX, 1, 1);
}

}  // namespace jz::gpu
