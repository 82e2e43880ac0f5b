#include "render/mesh_renderer.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
  // Cover: the image scaled by the larger of the two ratios, centred. Bilinear, the texels
  // clamped at the edges; the sample positions of a column (row) are the same on every row
  // (column), so they are found once.
  const double s = std::max(double(frame.width) / image.width, double(frame.height) / image.height);
  const double ox = 0.5 * (image.width - frame.width / s), oy = 0.5 * (image.height - frame.height / s);
  struct Tap {
    int a, b;  // the two texels (clamped)
    double f;  // weight of b
  };
  auto taps = [&](int n, double origin, int size) {
    std::vector<Tap> t(std::size_t(std::max(n, 0)));
    for (int i = 0; i < n; ++i) {
      const double u = origin + (i + 0.5) / s - 0.5;
      const int x0 = int(std::floor(u));
      t[std::size_t(i)] = {std::clamp(x0, 0, size - 1), std::clamp(x0 + 1, 0, size - 1), u - x0};
    }
    return t;
  };
  const std::vector<Tap> cols = taps(frame.width, ox, image.width), rows = taps(frame.height, oy, image.height);
  const std::size_t stride = std::size_t(image.width) * 4;
  for (int row = 0; row < frame.height; ++row) {
    const Tap& ty = rows[std::size_t(row)];
    const std::uint8_t* top = &image.rgba[std::size_t(ty.a) * stride];
    const std::uint8_t* bottom = &image.rgba[std::size_t(ty.b) * stride];
    const double fy = ty.f;
    for (int col = 0; col < frame.width; ++col) {
      const std::size_t i = frame.index(col, row);
      if (frame.triangleId[i] != kBackgroundId) continue;
      const Tap& tx = cols[std::size_t(col)];
      const double fx = tx.f;
      const std::size_t a = std::size_t(tx.a) * 4, b = std::size_t(tx.b) * 4;
      for (int k = 0; k < 3; ++k) {
        const double t = double(top[a + k]) * (1 - fx) + double(top[b + k]) * fx;
        const double d = double(bottom[a + k]) * (1 - fx) + double(bottom[b + k]) * fx;
        frame.rgba[4 * i + k] = std::uint8_t(t * (1 - fy) + d * fy + 0.5);  // in [0, 255]: rounded
      }
      frame.rgba[4 * i + 3] = 255;
    }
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
