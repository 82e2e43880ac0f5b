#include "scene/scene_cutter.h"

#include "core/error.h"

namespace jz::scene {
ExpandedScene expandMirrorsEach(const Scene& doc, const surface::Mesh& base,
                                const std::vector<SurfaceAnchor>& anchors,
                                std::vector<std::optional<Error>>* errors, const std::vector<std::string>& unresolved) {
  JZ_ASSERT(anchors.size() == doc.placements.size(), "one anchor per placement");
  if (errors) errors->assign(doc.placements.size(), std::nullopt);
  ExpandedScene x;
  x.scene = doc;
  x.scene.placements.clear();
  for (std::size_t i = 0; i < doc.placements.size(); ++i) {
    if (i < unresolved.size() && !unresolved[i].empty()) {
      x.planes.emplace_back();
      continue;
    }
    try {
      expandPlacement(x, doc.placements[i], i, anchors[i], base);
    } catch (const Error& e) {
      if (!errors || !e.isUserError()) throw;
      (*errors)[i] = e;
      Placement alone = doc.placements[i];  // cut alone; the status says why its partner is not
      alone.mirror.reset();
      expandPlacement(x, alone, i, anchors[i], base);
    }
  }
  return x;
}

SceneCutter::SceneCutter(surface::Mesh base, EngineOptions options)
    : engine_(std::move(base), options), keepGoing_(options.keepGoing) {}

SceneCutter::~SceneCutter() = default;

UpdateStats SceneCutter::apply(const Scene& doc, const std::vector<SurfaceAnchor>& anchors,
                               const std::vector<std::string>& unresolved) {
  std::vector<std::optional<Error>> errors;
  const std::vector<std::string> none;
  ExpandedScene x = expandMirrorsEach(doc, engine_.base(), anchors, keepGoing_ ? &errors : nullptr,
                                      keepGoing_ ? unresolved : none);
  try {
    // The engine checks the anchors' faces and names the (expanded) placement.
    const UpdateStats st = engine_.update(x.scene, x.anchors);
    expanded_ = std::move(x);
    mirrorErrors_ = std::move(errors);
    unresolved_ = keepGoing_ ? unresolved : none;
    return st;
  } catch (const Error& e) {
    throw x.toDocument(e);
  }
}

std::vector<DocumentPlacementStatus> SceneCutter::documentStatus() const {
  std::vector<DocumentPlacementStatus> out(expanded_.planes.size());
  const auto& st = engine_.status();
  for (std::size_t k = 0; k < expanded_.origin.size() && k < st.size(); ++k) {
    const PlacementOrigin& o = expanded_.origin[k];
    DocumentPlacementStatus& d = out[o.placement];
    const std::string why = st[k].cut ? "" : expanded_.toDocument(*st[k].failure).reason();
    if (o.partner) {
      d.partnerReport = st[k].report;
      d.partnerAnchor = expanded_.anchors[k];
      d.partnerLaidOut = st[k].cut || st[k].laidOut;
      if (!st[k].cut) d.cut = false;
      if (!st[k].cut && d.error.empty()) d.error = "mirror partner: " + why;
    } else {
      d.cut = st[k].cut;
      d.laidOut = st[k].cut || st[k].laidOut;
      d.report = st[k].report;
      if (!st[k].cut) d.error = why;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].plane = expanded_.planes[i];
    if (i < unresolved_.size() && !unresolved_[i].empty()) {
      out[i].cut = false;
      out[i].error = unresolved_[i];
    }
    if (i < mirrorErrors_.size() && mirrorErrors_[i]) {
      out[i].cut = false;
      if (out[i].error.empty()) out[i].error = "mirror partner: " + mirrorErrors_[i]->reason();
    }
  }
  return out;
}

AppliedScene applyResolved(const surface::Mesh& base, const Scene& s,
                           const std::vector<SurfaceAnchor>& anchors, EngineOptions options,
                           const std::vector<std::string>& unresolved) {
  AppliedScene a;
  const bool keepGoing = options.keepGoing;
  SceneCutter cutter(base, std::move(options));
  const UpdateStats st = cutter.apply(s, anchors, unresolved);
  if (keepGoing) a.unresolved = unresolved;
  a.cutMs = st.ms;
  a.expanded = cutter.expanded();
  a.mirrorErrors = cutter.mirrorErrors();
  a.anchors = a.expanded.anchors;
  a.result.mesh = cutter.engine().exportMesh();
  a.result.faceSource = cutter.engine().exportFaceSource();
  a.status = cutter.engine().status();
  // keepGoing: a failed placement's error names placements in the document's numbering.
  for (auto& st : a.status)
    if (st.failure) st.failure = a.expanded.toDocument(*st.failure);
  for (const auto& p : a.status) a.result.reports.push_back(p.report);
  return a;
}

}  // namespace jz::scene
