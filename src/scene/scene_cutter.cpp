#include "scene/scene_cutter.h"

#include "core/error.h"

namespace jz::scene {
namespace {

// "placement 0..." of a one-placement expansion -> "placement i...".
Error renumbered(const Error& e, std::size_t i) {
  std::string m = e.what();
  const std::string zero = "placement 0";
  if (m.rfind(zero, 0) == 0) m = "placement " + std::to_string(i) + m.substr(zero.size());
  return Error(e.code(), m);
}

}  // namespace

ExpandedScene expandMirrorsEach(const Scene& doc, const surface::Mesh& base,
                                const std::vector<SurfaceAnchor>& anchors,
                                std::vector<std::string>* errors, const std::vector<std::string>& unresolved) {
  JZ_ASSERT(anchors.size() == doc.placements.size(), "one anchor per placement");
  if (errors) errors->assign(doc.placements.size(), "");
  ExpandedScene x;
  x.scene = doc;
  x.scene.placements.clear();
  Scene one = doc;
  for (std::size_t i = 0; i < doc.placements.size(); ++i) {
    if (i < unresolved.size() && !unresolved[i].empty()) {
      x.planes.emplace_back();
      continue;
    }
    one.placements = {doc.placements[i]};
    ExpandedScene xi;
    try {
      xi = expandMirrors(one, base, {anchors[i]}, i);
    } catch (const Error& e) {
      if (!errors || !e.isUserError()) throw renumbered(e, i);
      (*errors)[i] = renumbered(e, i).what();
      one.placements[0].mirror.reset();  // cut alone; the status says why its partner is not
      xi = expandMirrors(one, base, {anchors[i]}, i);
    }
    for (std::size_t k = 0; k < xi.scene.placements.size(); ++k) {
      x.scene.placements.push_back(xi.scene.placements[k]);
      x.anchors.push_back(xi.anchors[k]);
      x.origin.push_back({i, xi.origin[k].partner});
      x.planeDistance.push_back(xi.planeDistance[k]);
    }
    x.planes.push_back(xi.planes.front());
  }
  return x;
}

SceneCutter::SceneCutter(surface::Mesh base, EngineOptions options)
    : engine_(std::move(base), options), keepGoing_(options.keepGoing) {}

SceneCutter::~SceneCutter() = default;

UpdateStats SceneCutter::apply(const Scene& doc, const std::vector<SurfaceAnchor>& anchors,
                               const std::vector<std::string>& unresolved) {
  std::vector<std::string> errors;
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
    throw x.rename(e);
  }
}

std::vector<DocumentPlacementStatus> SceneCutter::documentStatus() const {
  std::vector<DocumentPlacementStatus> out(expanded_.planes.size());
  const auto& st = engine_.status();
  for (std::size_t k = 0; k < expanded_.origin.size() && k < st.size(); ++k) {
    const PlacementOrigin& o = expanded_.origin[k];
    DocumentPlacementStatus& d = out[o.placement];
    if (o.partner) {
      d.partnerReport = st[k].report;
      d.partnerAnchor = expanded_.anchors[k];
      if (!st[k].cut) d.cut = false;
      if (!st[k].cut && d.error.empty()) d.error = "mirror partner: " + st[k].error;
    } else {
      d.cut = st[k].cut;
      d.report = st[k].report;
      if (!st[k].cut) d.error = st[k].error;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].plane = expanded_.planes[i];
    if (i < unresolved_.size() && !unresolved_[i].empty()) {
      out[i].cut = false;
      out[i].error = unresolved_[i];
    }
    if (i < mirrorErrors_.size() && !mirrorErrors_[i].empty()) {
      out[i].cut = false;
      if (out[i].error.empty()) out[i].error = mirrorErrors_[i];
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
  // keepGoing: a failed placement's message names placements in the document's numbering.
  for (std::size_t k = 0; k < a.status.size(); ++k) {
    auto& st = a.status[k];
    if (st.cut) continue;
    // A partner kept from its cut by its own original: that first.
    const std::string cause = a.expanded.overlapCause(k, st.error);
    st.error = a.expanded.rename(Error(st.errorCode, (cause.empty() ? "" : cause + "; ") + st.error)).what();
  }
  for (const auto& p : a.status) a.result.reports.push_back(p.report);
  return a;
}

}  // namespace jz::scene
