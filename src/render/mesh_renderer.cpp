#include "render/mesh_renderer.h"

#include <cmath>

#include "core/error.h"

namespace jz::render {
namespace {

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

MeshRenderer::MeshRenderer(gpu::Context& ctx) : ctx_(ctx), pass_(ctx, MeshPassFormats{}) {}

MeshRenderer::~MeshRenderer() = default;

void MeshRenderer::upload(const TriangleSoup& soup) { mesh_ = uploadMesh(ctx_, soup); }

Frame MeshRenderer::render(const Camera& camera, const RenderOptions& options) {
  Frame frame;
  renderInto(camera, options, frame);
  return frame;
}

void MeshRenderer::renderInto(const Camera& camera, const RenderOptions& options, Frame& frame) {
  if (camera.width <= 0 || camera.height <= 0)
    throw Error(ErrorCode::InvalidArgument, "camera size must be positive");
  const VkExtent2D extent{std::uint32_t(camera.width), std::uint32_t(camera.height)};
  if (!target_ || target_->extent().width != extent.width ||
      target_->extent().height != extent.height) {
    target_.reset();  // free the old attachments before allocating new ones
    target_ = std::make_unique<OffscreenTarget>(ctx_, pass_, extent);
  }
  const MeshPushConstants constants = meshPushConstants(camera, mesh_.centre, options.shading, 0);

  VkClearValue clears[3]{};
  // The colour attachment is sRGB: clear with the linear value so it reads back as typed.
  clears[0].color = {{srgbToLinear(options.background.x), srgbToLinear(options.background.y),
                      srgbToLinear(options.background.z), 1.0f}};
  clears[1].color.uint32[0] = kBackgroundId;
  clears[2].depthStencil = {1.0f, 0};

  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = pass_.renderPass();
    begin.framebuffer = target_->framebuffer();
    begin.renderArea = {{0, 0}, extent};
    begin.clearValueCount = 3;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    pass_.recordDraw(cmd, extent, mesh_.positions.handle(), mesh_.indices.handle(),
                     mesh_.faceCount * 3, constants);
    vkCmdEndRenderPass(cmd);
    target_->recordCopyOut(cmd, options.parts);
  });
  target_->read(frame, options.parts);
}

}  // namespace jz::render
