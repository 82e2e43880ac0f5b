#include "app/scene_meshes.h"

#include "app/frame_times.h"
#include "core/log.h"
#include "render/look_settings.h"

namespace jz::app {

void SceneMeshes::forget() {
  liveRevision_ = ~0ull;
  failedRevision_ = ~0ull;
}

void SceneMeshes::syncLive(const EditSession& session) {
  // Only what the edit changed goes to the GPU: the faces the engine added or deleted since
  // the revision on the GPU, and the faces around them. The outline and smooth shading are
  // flags of the draw.
  const auto t0 = Clock::now();
  const double crease = render::uploadOptionsFor(session.doc().look).creaseDeg;
  auto changed = liveRevision_ == ~0ull ? std::nullopt : session.facesChangedSince(liveRevision_);
  if (!liveGpu_ || crease_ != crease) {
    liveGpu_ = std::make_unique<render::LiveGpuMesh>(ctx_, crease);
    crease_ = crease;
    changed.reset();
  }
  if (changed)
    liveGpu_->patch(session.live(), *changed);
  else
    liveGpu_->rebuild(session.live());
  liveRevision_ = session.liveRevision();
  lastUploadMs_ = seconds(t0, Clock::now()) * 1e3;
  const auto& stats = liveGpu_->lastStats();
  log::info("mesh upload: ", stats.rebuilt ? "whole mesh, " : "patched, ", stats.slotsWritten, " faces, ",
            stats.bytesWritten, " bytes, ", lastUploadMs_, " ms");
}

void SceneMeshes::sync(const EditSession& session) {
  if (liveRevision_ != session.liveRevision()) syncLive(session);
  if (previewRevision_ != session.overlayRevision()) {
    preview_ = render::uploadMesh(ctx_, session.previewOverlay().soup);
    previewRevision_ = session.overlayRevision();
  }
  if (failedRevision_ != session.failedRevision()) {
    failed_ = render::uploadMesh(ctx_, session.failedOverlay().soup);
    failedRevision_ = session.failedRevision();
  }
}

}  // namespace jz::app
