#pragma once
// Picking on the frame on screen (paper §3: reverse projection through the depth buffer): the
// triangle-ID and depth images of the last frame drawn, copied to the host when a pick first
// needs them, with the camera that frame was drawn with (its size is the frame's, smaller than
// the window while the camera moves) and the live-mesh revision it showed. Everything here
// works on that CPU copy, so it is tested on frames a test makes.
#include <cstdint>
#include <functional>
#include <optional>

#include "app/edit_context.h"
#include "render/frame.h"
#include "view/camera.h"

namespace jz::app {

// Triangle IDs of the overlays drawn over the model, above any mesh face index.
constexpr std::uint32_t kPreviewIdBase = 0x40000000u;
constexpr std::uint32_t kFailedIdBase = 0x60000000u;

/// A surface point under the cursor: on the live (cut) mesh, and the same point on the base
/// mesh, which is what the document stores.
struct Pick {
  Vec3 point{0};
  scene::SurfaceAnchor live;
  scene::SurfaceAnchor base;
};

class ScreenPicker {
 public:
  /// Fills a frame's depth and triangleId with what the screen shows now (a GPU readback).
  using Reader = std::function<void(render::Frame&)>;
  explicit ScreenPicker(Reader reader) : reader_(std::move(reader)) {}

  /// A frame was drawn that picking may read: camera (its width and height the frame's),
  /// showing the live mesh at revision. The next pick reads it again.
  void frameDrawn(const Camera& camera, std::uint64_t revision);
  /// The images behind the reader changed (a new swapchain): read again before the next pick.
  void invalidate() { stale_ = true; }
  /// The window's size in framebuffer pixels (the swapchain's).
  void setWindowSize(int width, int height);

  [[nodiscard]] const Camera& camera() const { return camera_; }
  [[nodiscard]] std::uint64_t revision() const { return revision_; }
  /// Window pixels to pixels of the frame on screen.
  [[nodiscard]] Vec2 toFrame(const Vec2& windowPx) const;

  /// The surface under a window pixel; nullopt on the background or the panels' side of it.
  std::optional<Pick> pick(EditSession& session, const Vec2& windowPx);
  /// The surface under a pixel of the frame on screen.
  std::optional<Pick> pickOnFrame(EditSession& session, const Vec2& framePx);
  /// The placement under a window pixel, in screen space: the cursor within its projected
  /// radius (a strip: within half its width of its drawn line), its anchor not hidden behind
  /// other paper. *partner: the mirror partner was hit rather than the entry.
  std::optional<std::size_t> placementAt(const EditContext& ctx, const Vec2& windowPx,
                                         bool* partner = nullptr);

 private:
  const render::Frame& frame();

  Reader reader_;
  render::Frame frame_;
  bool stale_ = true;
  Camera camera_;
  std::uint64_t revision_ = ~0ull;
  int windowWidth_ = 1, windowHeight_ = 1;
};

}  // namespace jz::app
