#include "render/mesh_renderer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/silhouette_outline.h"

namespace jz::render {
namespace {

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

MeshRenderer::MeshRenderer(gpu::Context& ctx) : ctx_(ctx), pass_(ctx, MeshPassFormats{}) {}

MeshRenderer::~MeshRenderer() = default;

void MeshRenderer::upload(const TriangleSoup& soup, const UploadOptions& options) {
  mesh_ = uploadMesh(ctx_, soup, options);
}

void compositeBackground(Frame& frame, const BackgroundImage& image) {
  const std::size_t n = std::size_t(frame.width) * std::size_t(frame.height);
  if (frame.triangleId.size() != n || frame.rgba.size() != 4 * n)
    throw Error(ErrorCode::InvalidArgument, "background compositing needs colour and triangle IDs");
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    throw Error(ErrorCode::InvalidArgument, "background image size does not match its data");
  // Cover: the image scaled by the larger of the two ratios, centred.
  const double s = std::max(double(frame.width) / image.width, double(frame.height) / image.height);
  const double ox = 0.5 * (image.width - frame.width / s), oy = 0.5 * (image.height - frame.height / s);
  auto texel = [&](int x, int y, int k) {
    x = std::clamp(x, 0, image.width - 1);
    y = std::clamp(y, 0, image.height - 1);
    return double(image.rgba[(std::size_t(y) * image.width + x) * 4 + k]);
  };
  for (int row = 0; row < frame.height; ++row)
    for (int col = 0; col < frame.width; ++col) {
      const std::size_t i = frame.index(col, row);
      if (frame.triangleId[i] != kBackgroundId) continue;
      const double u = ox + (col + 0.5) / s - 0.5, v = oy + (row + 0.5) / s - 0.5;
      const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
      const double fx = u - x0, fy = v - y0;
      for (int k = 0; k < 3; ++k) {
        const double top = texel(x0, y0, k) * (1 - fx) + texel(x0 + 1, y0, k) * fx;
        const double bottom = texel(x0, y0 + 1, k) * (1 - fx) + texel(x0 + 1, y0 + 1, k) * fx;
        frame.rgba[4 * i + k] = std::uint8_t(std::lround(top * (1 - fy) + bottom * fy));
      }
      frame.rgba[4 * i + 3] = 255;
    }
}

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
  const bool compositing = options.backgroundImage != nullptr || options.silhouetteOutline;
  FrameParts parts = options.parts;
  if (compositing) parts.color = parts.triangleId = true;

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
    pass_.recordDraw(cmd, extent, mesh_, constants, options.shading.outline);
    vkCmdEndRenderPass(cmd);
    target_->recordCopyOut(cmd, parts);
  });
  target_->read(frame, parts);
  if (compositing) {
    if (options.backgroundImage) compositeBackground(frame, *options.backgroundImage);
    if (options.silhouetteOutline)
      drawSilhouetteOutline(frame, options.shading.outlineWidthPx, options.shading.outlineColour);
    if (!options.parts.triangleId) frame.triangleId.clear();
    if (!options.parts.color) frame.rgba.clear();
  }
}

}  // namespace jz::render
