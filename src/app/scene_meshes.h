#pragma once
// The GPU copies of what the viewer draws: the live (cut) mesh, patched per edit with only the
// faces the engine changed (render/live_gpu_mesh.h), the preview overlay and the overlay of
// placements that could not be cut. Each is uploaded when the session's revision of it moved.
#include <cstdint>
#include <memory>

#include "app/edit_session.h"
#include "gpu/context.h"
#include "render/gpu_mesh.h"
#include "render/live_gpu_mesh.h"

namespace jz::app {

class SceneMeshes {
 public:
  explicit SceneMeshes(gpu::Context& ctx) : ctx_(ctx) {}

  /// Brings the copies to the session's revisions. The scene's look sets the crease angle.
  void sync(const EditSession& session);
  /// A new session (its revisions say nothing about the copies here).
  void forget();

  [[nodiscard]] const render::GpuMesh& live() const { return liveGpu_->mesh(); }
  [[nodiscard]] const render::GpuMesh& preview() const { return preview_; }
  [[nodiscard]] const render::GpuMesh& failed() const { return failed_; }
  /// The session revisions the copies hold (the frame caches compare them).
  [[nodiscard]] std::uint64_t liveRevision() const { return liveRevision_; }
  [[nodiscard]] std::uint64_t previewRevision() const { return previewRevision_; }
  [[nodiscard]] std::uint64_t failedRevision() const { return failedRevision_; }
  /// Milliseconds of the last upload of the live mesh.
  [[nodiscard]] double lastUploadMs() const { return lastUploadMs_; }

 private:
  void syncLive(const EditSession& session);

  gpu::Context& ctx_;
  std::unique_ptr<render::LiveGpuMesh> liveGpu_;  // primitive i = live face i, patched per edit
  render::GpuMesh preview_, failed_;
  double crease_ = -1;
  double lastUploadMs_ = 0;
  std::uint64_t liveRevision_ = ~0ull, previewRevision_ = ~0ull, failedRevision_ = ~0ull;
};

}  // namespace jz::app
