#pragma once
// Offscreen rendering of one mesh: paper-shaded colour, depth and triangle ID, read back to
// the host (render/frame.h). The screen-space input of the pipeline (clicks, strokes) is
// resolved against these frames (render/reverse_projection.h).
#include <cstdint>
#include <memory>
#include <vector>

#include "core/triangle_soup.h"
#include "gpu/context.h"
#include "render/frame.h"
#include "render/gpu_mesh.h"
#include "render/mesh_pass.h"
#include "render/offscreen_target.h"
#include "view/camera.h"

namespace jz::render {

/// An RGBA8 picture (rows from the top) shown behind the model, e.g. from io::readPng.
struct BackgroundImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

struct RenderOptions {
  glm::vec3 background{244 / 255.0f, 238 / 255.0f, 224 / 255.0f};  // warm paper white #F4EEE0, sRGB
  PaperShading shading;
  FrameParts parts;  // which attachments to read back (all by default)
  /// When set, fills every background pixel (triangle ID kBackgroundId, which includes what
  /// is seen through holes when shading.hideBackFaces), scaled to cover the frame and
  /// centred (aspect kept, the overhang cropped), bilinear. Composited on the host after
  /// readback (the triangle IDs are read back for it even when parts.triangleId is false).
  std::shared_ptr<const BackgroundImage> backgroundImage;
  /// Outline where the model's picture meets the background (render/silhouette_outline.h), in
  /// shading.outlineColour and shading.outlineWidthPx, drawn on the host after the background
  /// image (the triangle IDs are read back for it).
  bool silhouetteOutline = false;
};

/// Fills the background pixels of frame (frame.triangleId == kBackgroundId) from image as
/// RenderOptions::backgroundImage describes. Needs frame.triangleId and frame.rgba.
void compositeBackground(Frame& frame, const BackgroundImage& image);

class MeshRenderer {
 public:
  explicit MeshRenderer(gpu::Context& ctx);
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  /// Replaces the mesh drawn by render(); triangle IDs are indices into soup.triangles.
  void upload(const TriangleSoup& soup, const UploadOptions& options = {});
  /// Draws the uploaded mesh (none: background only) at camera.width x camera.height and
  /// reads back options.parts. Waits for the device. Throws jz::Error.
  Frame render(const Camera& camera, const RenderOptions& options = {});
  /// The same into frame, reusing its storage: for repeated renders. A fresh 1280x720 frame
  /// is 11 MB of new pages, whose page faults cost more than the copy into them.
  void renderInto(const Camera& camera, const RenderOptions& options, Frame& frame);

 private:
  gpu::Context& ctx_;
  MeshPass pass_;
  GpuMesh mesh_;
  std::unique_ptr<OffscreenTarget> target_;  // remade when the size changes
};

}  // namespace jz::render
