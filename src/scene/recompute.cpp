#include "scene/recompute.h"

#include "core/error.h"
#include "scene/engine.h"

namespace jz::scene {

RecomputeResult recompute(const surface::Mesh& base, const Scene& scene,
                          const std::vector<SurfaceAnchor>& anchors,
                          const RecomputeOptions& recomputeOptions) {
  JZ_ASSERT(anchors.size() == scene.placements.size(), "one anchor per placement");
  EngineOptions options;
  options.distanceField = recomputeOptions.distanceField;
  Engine engine(base, options);
  engine.update(scene, anchors);
  RecomputeResult r;
  r.mesh = engine.exportMesh();
  r.faceSource = engine.exportFaceSource();
  for (const auto& st : engine.status()) r.reports.push_back(st.report);
  return r;
}

surface::Mesh editableCopy(const surface::Mesh& base) {
  surface::Mesh m = base;
  // One reservation for the whole scene instead of a reallocation at the first cut.
  m.reserveForEdits(base.faceCount() / 8 + 1024);
  return m;
}

}  // namespace jz::scene
