#include "render/mesh_pass.h"

#include <algorithm>
#include <array>
#include <string>

#include "core/error.h"
#include "gpu/image.h"
#include "gpu/shader.h"
#include "gpu/vk_check.h"
#include "spv/mesh_frag.h"
#include "spv/mesh_vert.h"
#include "spv/outline_frag.h"
#include "spv/outline_vert.h"

namespace jz::render {
namespace {

std::uint32_t packRgba8(const glm::vec3& c) {
  return glm::packUnorm4x8(glm::vec4(glm::clamp(c, 0.0f, 1.0f), 1.0f));
}

}  // namespace

MeshPushConstants meshPushConstants(const Camera& camera, const Vec3& centre,
                                    const PaperShading& shading, std::uint32_t baseTriangleId) {
  const Vec3 f = camera.forward();
  const Vec3 right = glm::normalize(glm::cross(f, camera.up));
  const Vec3 up = glm::cross(right, f);
  const Vec3 towardsLight = glm::normalize(-0.6 * right + 0.8 * up - 0.45 * f);
  MeshPushConstants c{};
  c.mvp = glm::mat4(camera.viewProjection() * glm::translate(Mat4(1.0), centre));
  c.eye = glm::vec4(glm::vec3(camera.eye - centre), 1.0f);
  c.light = glm::vec4(glm::vec3(towardsLight), shading.ambient);
  std::uint32_t flags = 0;
  if (shading.smooth) flags |= kMeshSmooth;
  if (shading.unlit) flags |= kMeshUnlit;
  if (shading.hideBackFaces) flags |= kMeshHideBackFaces;
  c.misc = glm::uvec4(baseTriangleId, packRgba8(shading.front), packRgba8(shading.back), flags);
  c.outline = glm::uvec4(std::uint32_t(std::max(camera.width, 1)),
                         std::uint32_t(std::max(camera.height, 1)),
                         glm::floatBitsToUint(std::max(shading.outlineWidthPx, 0.0f)),
                         packRgba8(shading.outlineColour));
  return c;
}

namespace {

// The render pass: colour, triangle ID and depth, cleared (or loaded, formats.loadContents)
// and left in their final layouts for the copies that follow.
gpu::Handle<vkDestroyRenderPass> makeRenderPass(VkDevice dev, const MeshPassFormats& formats) {
  std::array<VkAttachmentDescription, 3> att{};
  const VkFormat fmts[3] = {formats.color, formats.triangleId, formats.depth};
  const VkImageLayout finals[3] = {formats.colorFinalLayout, formats.triangleIdFinalLayout,
                                   formats.depthFinalLayout};
  for (int i = 0; i < 3; ++i) {
    att[i].format = fmts[i];
    att[i].samples = VK_SAMPLE_COUNT_1_BIT;
    att[i].loadOp = formats.loadContents ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    att[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[i].initialLayout = formats.loadContents ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL
                                                : VK_IMAGE_LAYOUT_UNDEFINED;  // from a clear
    att[i].finalLayout = finals[i];
  }
  const VkAttachmentReference colorRefs[2] = {
      {0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
      {1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}};
  const VkAttachmentReference depthRef{2, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 2;
  subpass.pColorAttachments = colorRefs;
  subpass.pDepthStencilAttachment = &depthRef;

  constexpr VkPipelineStageFlags attachmentStages =
      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  constexpr VkAccessFlags attachmentWrites = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                             VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  std::array<VkSubpassDependency, 2> deps{};
  // Before: the previous frame's copies out of (or into, or presentation of) these images are done
  // before the layout transition and the clears write them again.
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = attachmentStages | VK_PIPELINE_STAGE_TRANSFER_BIT;
  // (Transfer writes too: a pass with loadContents draws over contents copied in; the
  // same dependency in every variant keeps the passes compatible with one framebuffer.)
  deps[0].srcAccessMask = attachmentWrites | VK_ACCESS_TRANSFER_WRITE_BIT;
  deps[0].dstStageMask = attachmentStages;
  deps[0].dstAccessMask = attachmentWrites | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  // After: the attachments are written before they are copied out.
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = attachmentStages;
  deps[1].srcAccessMask = attachmentWrites;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo rpInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpInfo.attachmentCount = std::uint32_t(att.size());
  rpInfo.pAttachments = att.data();
  rpInfo.subpassCount = 1;
  rpInfo.pSubpasses = &subpass;
  rpInfo.dependencyCount = std::uint32_t(deps.size());
  rpInfo.pDependencies = deps.data();
  VkRenderPass renderPass = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateRenderPass(dev, &rpInfo, nullptr, &renderPass));
  return gpu::Handle<vkDestroyRenderPass>(dev, renderPass);
}

// One push-constant block (MeshPushConstants) for both stages, no descriptors.
gpu::Handle<vkDestroyPipelineLayout> makeLayout(VkDevice dev) {
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                            sizeof(MeshPushConstants)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &layout));
  return gpu::Handle<vkDestroyPipelineLayout>(dev, layout);
}

// The fixed-function state both pipelines share (the outline's differs in its vertex input and
// depth test alone); info() points into this object, which must stay where it is.
struct PipelineStates {
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  std::array<VkPipelineColorBlendAttachmentState, 2> blendAtt{};
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  VkDynamicState dynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};

  PipelineStates() {
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;  // paper has two sides; holes show the inside
    // Counter-clockwise seen from outside stays counter-clockwise in Vulkan's y-down
    // framebuffer because Camera::projection flips y as well.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;
    // No blending: R32_UINT attachments cannot blend, and paper is opaque. Both states are
    // identical because independentBlend is not enabled (missing components are ignored).
    for (auto& a : blendAtt)
      a.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                         VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    blend.attachmentCount = std::uint32_t(blendAtt.size());
    blend.pAttachments = blendAtt.data();
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;
  }
  PipelineStates(const PipelineStates&) = delete;
  PipelineStates& operator=(const PipelineStates&) = delete;

  void setStages(VkShaderModule v, VkShaderModule f) {
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = v;
    stages[0].pName = "main";
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = f;
    stages[1].pName = "main";
  }

  [[nodiscard]] VkGraphicsPipelineCreateInfo info(VkPipelineLayout layout, VkRenderPass renderPass) const {
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = std::uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    info.renderPass = renderPass;
    info.subpass = 0;
    return info;
  }
};

gpu::Handle<vkDestroyPipeline> makePipeline(VkDevice dev, const PipelineStates& states,
                                            VkPipelineLayout layout, VkRenderPass renderPass) {
  const VkGraphicsPipelineCreateInfo info = states.info(layout, renderPass);
  VkPipeline pipeline = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return gpu::Handle<vkDestroyPipeline>(dev, pipeline);
}

// The mesh: positions (binding 0) and normals (binding 1), per vertex (shaders/mesh.*).
gpu::Handle<vkDestroyPipeline> makeMeshPipeline(gpu::Context& ctx, VkPipelineLayout layout,
                                                VkRenderPass renderPass) {
  gpu::ShaderModule vert(ctx, JZ_SPIRV(jz_spv_mesh_vert));
  gpu::ShaderModule frag(ctx, JZ_SPIRV(jz_spv_mesh_frag));
  PipelineStates states;
  states.setStages(vert.handle(), frag.handle());
  const VkVertexInputBindingDescription bindings[2] = {
      {0, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
      {1, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX}};
  const VkVertexInputAttributeDescription attributes[2] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 1, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  states.vertexInput.vertexBindingDescriptionCount = 2;
  states.vertexInput.pVertexBindingDescriptions = bindings;
  states.vertexInput.vertexAttributeDescriptionCount = 2;
  states.vertexInput.pVertexAttributeDescriptions = attributes;
  return makePipeline(ctx.device(), states, layout, renderPass);
}

// The outline: one instance per rim edge (vec3 a, vec3 b, uint face), six vertices each
// (shaders/outline.*), drawn where the mesh already wrote its depth.
gpu::Handle<vkDestroyPipeline> makeOutlinePipeline(gpu::Context& ctx, VkPipelineLayout layout,
                                                   VkRenderPass renderPass) {
  gpu::ShaderModule vert(ctx, JZ_SPIRV(jz_spv_outline_vert));
  gpu::ShaderModule frag(ctx, JZ_SPIRV(jz_spv_outline_frag));
  PipelineStates states;
  states.setStages(vert.handle(), frag.handle());
  const VkVertexInputBindingDescription rimBinding{0, 28, VK_VERTEX_INPUT_RATE_INSTANCE};
  const VkVertexInputAttributeDescription rimAttributes[3] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
      {2, 0, VK_FORMAT_R32_UINT, 24}};
  states.vertexInput.vertexBindingDescriptionCount = 1;
  states.vertexInput.pVertexBindingDescriptions = &rimBinding;
  states.vertexInput.vertexAttributeDescriptionCount = 3;
  states.vertexInput.pVertexAttributeDescriptions = rimAttributes;
  states.depth.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  return makePipeline(ctx.device(), states, layout, renderPass);
}

}  // namespace

MeshPass::MeshPass(gpu::Context& ctx, const MeshPassFormats& formats)
    : formats_(formats) {
  if (!ctx.geometryShaderEnabled())
    throw Error(ErrorCode::GpuError, "the mesh pass needs the geometryShader feature "
                                     "(gl_PrimitiveID), which " + ctx.deviceName() + " lacks");
  gpu::requireFormatFeatures(ctx, formats.color, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT,
                             "mesh pass colour");
  gpu::requireFormatFeatures(ctx, formats.triangleId, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT,
                             "mesh pass triangle id");
  gpu::requireFormatFeatures(ctx, formats.depth, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
                             "mesh pass depth");
  // A throw on the way destroys what the handles made so far hold.
  renderPass_ = makeRenderPass(ctx.device(), formats);
  layout_ = makeLayout(ctx.device());
  pipeline_ = makeMeshPipeline(ctx, layout_.get(), renderPass_.get());
  outlinePipeline_ = makeOutlinePipeline(ctx, layout_.get(), renderPass_.get());
}

void MeshPass::recordDraw(VkCommandBuffer cmd, VkExtent2D extent, VkBuffer positions,
                          VkBuffer indices, std::uint32_t indexCount,
                          const MeshPushConstants& constants) const {
  // No normals: binding 1 reads the positions again and the shader shades flat.
  MeshPushConstants flat = constants;
  flat.misc.w &= ~std::uint32_t(kMeshSmooth);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  const VkViewport vp{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(MeshPushConstants), &flat);
  if (indexCount == 0) return;
  const VkBuffer buffers[2] = {positions, positions};
  const VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
  vkCmdBindIndexBuffer(cmd, indices, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, indexCount, 1, 0, 0, 0);
}

void MeshPass::recordDraw(VkCommandBuffer cmd, VkExtent2D extent, const GpuMesh& mesh,
                          const MeshPushConstants& constants, bool drawOutline) const {
  MeshPushConstants c = constants;
  if (!mesh.hasNormals()) c.misc.w &= ~std::uint32_t(kMeshSmooth);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  const VkViewport vp{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  c.outline.x = extent.width;
  c.outline.y = extent.height;
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(MeshPushConstants), &c);
  if (mesh.faceCount == 0) return;
  const VkBuffer buffers[2] = {mesh.positions.handle(),
                               mesh.hasNormals() ? mesh.normals.handle() : mesh.positions.handle()};
  const VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
  vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mesh.faceCount * 3, 1, 0, 0, 0);
  if (!drawOutline || mesh.rimEdgeCount == 0) return;
  // Same layout: the push constants stay bound across the pipeline change.
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, outlinePipeline_.get());
  const VkBuffer rim = mesh.rimEdges.handle();
  vkCmdBindVertexBuffers(cmd, 0, 1, &rim, offsets);
  vkCmdDraw(cmd, 6, mesh.rimEdgeCount, 0, 0);
}

}  // namespace jz::render
