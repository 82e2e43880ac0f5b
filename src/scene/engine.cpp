// Interim engine: every update recomputes from the base mesh (the incremental engine
// replaces this file; the interface in engine.h is what the viewer and the animator use).
#include "scene/engine.h"

#include <chrono>

#include "scene/recompute.h"

namespace jz::scene {

struct Engine::Impl {
  surface::Mesh base;
  EngineOptions options;
  RecomputeResult result;
  Scene doc;
  std::vector<PlacementStatus> status;
  std::uint64_t revision = 0;
};

Engine::Engine(surface::Mesh base, EngineOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->base = std::move(base);
  impl_->options = std::move(options);
  impl_->result.mesh = impl_->base;
  for (std::size_t f = 0; f < impl_->base.faceCount(); ++f) impl_->result.faceSource.push_back(surface::FaceId(f));
}
Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

UpdateStats Engine::update(const Scene& doc, const std::vector<SurfaceAnchor>& anchors) {
  const auto t0 = std::chrono::steady_clock::now();
  RecomputeOptions ro;
  ro.distanceField = impl_->options.distanceField;
  RecomputeResult r = recompute(impl_->base, doc, anchors, ro);
  impl_->status.assign(doc.placements.size(), {});
  for (std::size_t i = 0; i < doc.placements.size(); ++i) {
    impl_->status[i].cut = true;
    impl_->status[i].report = r.reports[i];
  }
  impl_->result = std::move(r);
  impl_->doc = doc;
  ++impl_->revision;
  UpdateStats s;
  s.recut = doc.placements.size();
  s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

const surface::Mesh& Engine::base() const { return impl_->base; }
const surface::Mesh& Engine::live() const { return impl_->result.mesh; }
surface::Mesh Engine::exportMesh() const { return impl_->result.mesh; }
std::vector<surface::FaceId> Engine::exportFaceSource() const { return impl_->result.faceSource; }
const std::vector<PlacementStatus>& Engine::status() const { return impl_->status; }
const Scene& Engine::document() const { return impl_->doc; }
int Engine::ownerOf(surface::FaceId) const { return -1; }
std::uint64_t Engine::revision() const { return impl_->revision; }

}  // namespace jz::scene
