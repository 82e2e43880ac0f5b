#include "app/edit_session.h"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "app/stroke_marker.h"
#include "core/timing.h"
#include "pattern/param_schema.h"
#include "scene/curve_resolution.h"
#include "scene/mirror_layout.h"
#include "scene/place_pattern.h"

namespace jz::app {
namespace {

bool sameCamera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fovYDeg == b.fovYDeg &&
         a.width == b.width && a.height == b.height;
}

void append(PatternOverlay& into, const PatternOverlay& o) {
  const auto base = std::uint32_t(into.soup.positions.size());
  into.soup.positions.insert(into.soup.positions.end(), o.soup.positions.begin(), o.soup.positions.end());
  for (const auto& t : o.soup.triangles) into.soup.triangles.push_back(t + glm::uvec3(base));
  into.faceOfTriangle.insert(into.faceOfTriangle.end(), o.faceOfTriangle.begin(), o.faceOfTriangle.end());
}

// "; warning: ..." for what a cut placement's report warns about (params.check = 1 findings,
// a region over a quarter of the model); "" when nothing. index: named when given.
std::string cutWarnings(const PlacementState& st, std::optional<std::size_t> index = std::nullopt) {
  std::string out;
  const std::string who = index ? "placement " + std::to_string(*index) + ": " : "";
  auto add = [&](const scene::PlaceReport& r, const std::string& partner) {
    for (const std::string& w : r.warnings) out += "; warning: " + who + partner + w + " (cut anyway: params.check = 1)";
    if (r.regionShare > scene::kCoverageWarning) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "; warning: %s%sits region covers %.0f%% of the model (more than %.0f%%)",
                    who.c_str(), partner.c_str(), 100 * r.regionShare, 100 * scene::kCoverageWarning);
      out += buf;
    }
  };
  add(st.report, "");
  if (st.partnerReport) add(*st.partnerReport, "mirror partner: ");
  return out;
}

}  // namespace

bool samePlacement(const scene::Placement& a, const scene::Placement& b) {
  auto sameAnchor = [](const scene::Anchor& x, const scene::Anchor& y) {
    if (x.pixel.has_value() != y.pixel.has_value() || x.surface.has_value() != y.surface.has_value())
      return false;
    if (x.pixel && (x.pixel->x != y.pixel->x || x.pixel->y != y.pixel->y)) return false;
    if (x.surface && (x.surface->face != y.surface->face || x.surface->bary != y.surface->bary))
      return false;
    return true;
  };
  return a.pattern == b.pattern && a.params == b.params && a.points == b.points &&
         sameAnchor(a.anchor, b.anchor) && a.scale == b.scale && a.rotationDeg == b.rotationDeg &&
         a.region.mode == b.region.mode && a.region.k == b.region.k && a.region.width == b.region.width &&
         a.region.curve == b.region.curve && a.region.boundary == b.region.boundary &&
         a.region.distance == b.region.distance && a.mirror == b.mirror;
}

EditSession::EditSession(scene::Scene doc, surface::Mesh base, PixelResolver resolver, StrokeResolver strokes)
    : doc_(std::move(doc)), resolver_(std::move(resolver)), strokes_(std::move(strokes)) {
  scene::EngineOptions options;
  options.keepGoing = true;  // a placement that cannot be cut stays a preview
  cutter_ = std::make_unique<scene::SceneCutter>(std::move(base), options);
  baseLocator_ = std::make_unique<FaceLocator>(engine().base());
  modelDiagonal_ = engine().base().bounds().diagonal();
  cut(std::nullopt);
  std::size_t failed = 0;
  for (const auto& s : states_) failed += !s.cut;
  message_ = failed ? std::to_string(failed) + " placement(s) could not be cut (marked; select one to see why)"
                    : "ready";
}

EditSession::~EditSession() { dropPreviewJob(); }

void EditSession::setMessage(std::string m) {
  message_ = std::move(m);
  log::info("status: ", message_);
}

const FaceLocator& EditSession::liveLocator() {
  if (!liveLocator_ || liveLocatorRevision_ != engine().revision()) {
    liveLocator_ = std::make_unique<FaceLocator>(engine().live());
    liveLocatorRevision_ = engine().revision();
  }
  return *liveLocator_;
}

scene::PlaceOptions EditSession::placeOptions() const {
  scene::PlaceOptions o;
  o.up = doc_.camera.screenUp();  // as scene::recompute does: the document camera, not the view
  o.modelDiagonal = modelDiagonal_;  // the engine's (base mesh), and no O(mesh) pass per preview
  return o;
}

const EditSession::PixelHit* EditSession::cachedPixel(const Camera& camera, const Vec2& px) const {
  for (const PixelHit& h : pixelCache_)
    if (h.px == px && sameCamera(h.camera, camera)) return &h;
  return nullptr;
}

std::optional<scene::SurfaceAnchor> EditSession::resolve(std::size_t i) {
  const scene::Placement& p = frame_.placements[i];
  const scene::Anchor& a = p.anchor;
  if (a.surface) return a.surface;
  if (!a.pixel || !resolver_) return std::nullopt;
  if (!sameCamera(resolvedCamera_, doc_.camera)) {
    pixelCache_.clear();
    resolvedCamera_ = doc_.camera;
  }
  // A drawn region's seed is a pixel of the region's own camera when it names one.
  const Camera& camera = p.region.camera ? *p.region.camera : doc_.camera;
  const Vec2 px(a.pixel->x, a.pixel->y);
  if (const PixelHit* h = cachedPixel(camera, px)) return h->anchor.face < 0 ? std::nullopt : std::optional(h->anchor);
  const auto s = resolver_(engine().base(), camera, *a.pixel);
  pixelCache_.push_back({camera, px, s ? *s : scene::SurfaceAnchor{-1, Vec3(0)}});
  return s;
}

scene::SurfaceAnchor EditSession::anchorOf(std::size_t i) const {
  const scene::Placement& p = frame_.placements[i];
  const scene::Anchor& a = p.anchor;
  if (a.surface) return *a.surface;
  if (a.pixel)
    if (const PixelHit* h = cachedPixel(p.region.camera ? *p.region.camera : doc_.camera, Vec2(a.pixel->x, a.pixel->y)))
      return h->anchor;
  return {-1, Vec3(0)};
}

void EditSession::evaluateFrame() { frame_ = valuesAt(doc_, engine().base(), time_); }

void EditSession::setTime(double t) {
  t = std::max(0.0, t);
  if (t == time_) return;
  endGesture();
  setDraft(std::nullopt);
  time_ = t;
  readouts_.clear();
  cut(std::nullopt);
}

EditSession::CutInputs EditSession::cutInputs(std::optional<std::size_t> skip,
                                              const std::vector<PlacementState>& before) {
  CutInputs in;
  for (std::size_t i = 0; i < frame_.placements.size(); ++i) {
    if (!frame_.visible[i]) {
      states_[i].hidden = true;
      states_[i].message = "hidden at t = " + pattern::formatNumber(time_) + " s";
      continue;
    }
    if (skip && *skip == i) {
      if (i < before.size()) {  // its plane and partner stay known while it moves
        states_[i].plane = before[i].plane;
        states_[i].partnerAnchor = before[i].partnerAnchor;
      }
      states_[i].message = "being edited";
      continue;
    }
    // A drawn region (§4.2): its strokes become dense samples on the base mesh first, as
    // `jianzhi apply` resolves them (render/stroke_resolver.h).
    scene::Placement rp = frame_.placements[i];
    if (rp.region.mode != scene::RegionMode::Circle) {
      try {
        scene::Scene one;
        one.camera = doc_.camera;
        one.placements = {rp};
        if (!strokes_) throw Error(ErrorCode::InvalidArgument, "drawn regions need a stroke resolver");
        strokes_(engine().base(), one);
        rp = one.placements[0];
      } catch (const Error& e) {
        if (!e.isUserError()) throw;
        states_[i].message = e.reason();
        continue;
      }
    }
    auto a = resolve(i);
    if (!a && !rp.anchor.pixel && !rp.anchor.surface && !rp.region.samples.empty())
      a = baseLocator_->locate(rp.region.samples.front());  // a strip without anchor: its first point
    if (!a) {
      std::ostringstream os;
      if (rp.anchor.pixel)
        os << "pixel (" << rp.anchor.pixel->x << ", " << rp.anchor.pixel->y << ") is on the background, not on the model";
      else
        os << "no anchor on the model";
      states_[i].message = os.str();
      continue;
    }
    in.index.push_back(i);
    in.anchors.push_back(*a);
    in.resolved.push_back(std::move(rp));
  }
  return in;
}

scene::Scene EditSession::stillDocument(const CutInputs& in, const std::vector<std::size_t>& which) const {
  scene::Scene s = doc_;
  s.animation = {};
  s.placements.clear();
  for (std::size_t k : which) s.placements.push_back(in.resolved[k]);
  return s;
}

void EditSession::applyCuts(const CutInputs& in) {
  auto subDoc = [&](const std::vector<std::size_t>& which) { return stillDocument(in, which); };
  auto subAnchors = [&](const std::vector<std::size_t>& which) {
    std::vector<scene::SurfaceAnchor> a;
    for (std::size_t k : which) a.push_back(in.anchors[k]);
    return a;
  };
  std::vector<std::size_t> all(in.index.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  try {
    cutter_->apply(subDoc(all), subAnchors(all));
    const auto st = cutter_->documentStatus();
    for (std::size_t k = 0; k < in.index.size() && k < st.size(); ++k) {
      PlacementState& s = states_[in.index[k]];
      s.cut = st[k].cut;
      s.message = st[k].cut ? "" : st[k].error;
      s.report = st[k].report;
      s.partnerReport = st[k].partnerReport;
      s.plane = st[k].plane;
      s.partnerAnchor = st[k].partnerAnchor;
      s.laidOut = st[k].laidOut;
      s.partnerLaidOut = st[k].partnerLaidOut;
    }
  } catch (const Error& e) {
    // An engine that stops at the first failure: add the placements one at a time, keeping
    // those that cut (the engine stays at its last good document when one fails).
    if (!e.isUserError()) throw;
    std::vector<std::size_t> accepted;
    for (std::size_t k = 0; k < in.index.size(); ++k) {
      std::vector<std::size_t> trial = accepted;
      trial.push_back(k);
      try {
        cutter_->apply(subDoc(trial), subAnchors(trial));
        accepted = trial;
        const auto st = cutter_->documentStatus();
        states_[in.index[k]].cut = true;
        states_[in.index[k]].report = st.back().report;
        states_[in.index[k]].partnerReport = st.back().partnerReport;
        states_[in.index[k]].plane = st.back().plane;
        states_[in.index[k]].partnerAnchor = st.back().partnerAnchor;
      } catch (const Error& e2) {
        if (!e2.isUserError()) throw;
        states_[in.index[k]].message = e2.reason();
      }
    }
    if (accepted.size() != in.index.size() && !accepted.empty() &&
        cutter_->documentStatus().size() != accepted.size())
      cutter_->apply(subDoc(accepted), subAnchors(accepted));
    if (accepted.empty()) cutter_->apply(subDoc({}), {});
  }
}

void EditSession::cut(std::optional<std::size_t> skip) {
  dropPreviewJob();  // a worker reads the live mesh: it must be done before the engine edits it
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<PlacementState> before = states_;
  evaluateFrame();
  states_.assign(doc_.placements.size(), {});
  applyCuts(cutInputs(skip, before));
  lastCutMs_ = msSince(t0);
  rebuildFailedOverlay();
}

std::vector<std::pair<scene::Placement, scene::SurfaceAnchor>> EditSession::cutsOf(
    const scene::Placement& p, const scene::SurfaceAnchor& baseAnchor) const {
  // The plain placements an entry is cut as: itself, and its mirror partner when it has one
  // that can be made (scene/scene_cutter.h, the expansion `jianzhi apply` uses).
  scene::Scene one = doc_;
  one.animation = {};
  one.placements = {p};
  std::vector<std::optional<Error>> errors;
  const scene::ExpandedScene x = scene::expandMirrorsEach(one, engine().base(), {baseAnchor}, &errors);
  std::vector<std::pair<scene::Placement, scene::SurfaceAnchor>> out;
  for (std::size_t k = 0; k < x.scene.placements.size(); ++k) out.push_back({x.scene.placements[k], x.anchors[k]});
  return out;
}

scene::Placement EditSession::withSamples(const scene::Placement& p) {
  // A drawn region's strokes as dense samples (what placement reads), as cut() resolves them;
  // kept for the last region resolved (a drag or a slider asks again each frame).
  if (p.region.mode == scene::RegionMode::Circle || !p.region.samples.empty()) return p;
  scene::Placement out = p;
  if (lastSampled_ && lastSampled_->first.curve == p.region.curve && lastSampled_->first.boundary == p.region.boundary &&
      lastSampled_->first.mode == p.region.mode) {
    out.region.samples = lastSampled_->second;
    return out;
  }
  scene::Scene one;
  one.camera = doc_.camera;
  one.placements = {p};
  if (scene::hasPixelCurves(one)) {
    if (!strokes_) throw Error(ErrorCode::InvalidArgument, "drawn regions need a stroke resolver");
    strokes_(engine().base(), one);
  } else {
    scene::resolveSurfaceCurves(engine().base(), one);
  }
  out.region.samples = one.placements[0].region.samples;
  scene::RegionSpec key = p.region;
  key.samples.clear();
  lastSampled_ = std::make_pair(key, out.region.samples);
  return out;
}

void EditSession::rebuildFailedOverlay() {
  failed_ = {};
  // A drawn region whose pattern cannot be laid out: the surface along what was drawn is
  // marked instead (the status bar says why).
  auto markStroke = [&](const scene::Placement& q) {
    PatternOverlay o;
    const double half = q.region.mode == scene::RegionMode::Strip && q.region.width > 0 ? q.region.width / 2
                                                                                        : 0.005 * modelDiagonal_;
    o.soup = makeStrokeMarker(engine().live(), liveLocator(), q.region.samples, half);
    o.faceOfTriangle.assign(o.soup.triangles.size(), surface::FaceId(-1));
    append(failed_, o);
  };
  auto drawnRegion = [](const scene::Placement& q) {
    return q.region.mode != scene::RegionMode::Circle && !q.region.samples.empty();
  };
  for (std::size_t i = 0; i < doc_.placements.size() && i < states_.size(); ++i) {
    if (states_[i].cut || states_[i].hidden || (gesture_ && *gesture_ == i)) continue;
    const scene::SurfaceAnchor a = anchorOf(i);
    if (a.face < 0) continue;
    try {
      const auto cuts = cutsOf(withSamples(frame_.placements[i]), a);
      for (std::size_t c = 0; c < cuts.size(); ++c) {
        const auto& [q, qa] = cuts[c];
        // The engine could not lay it out on this mesh: neither can the overlay (it would
        // only pay the same refusal again).
        if (!(c == 0 ? states_[i].laidOut : states_[i].partnerLaidOut)) {
          if (drawnRegion(q)) markStroke(q);
          continue;
        }
        const auto la = liveAnchor(engine().base(), engine().live(), liveLocator(), qa);
        if (!la) continue;
        try {
          const auto prep = scene::preparePlacement(engine().live(), q, *la, placeOptions());
          append(failed_, makePatternOverlay(engine().live(), prep));
        } catch (const Error& e) {
          if (!e.isUserError()) throw;
          if (drawnRegion(q))
            markStroke(q);
          else
            log::info("placement ", i, ": no marker drawn: ", e.what());  // the status bar says why
        }
      }
    } catch (const Error& e) {
      log::info("placement ", i, ": no marker drawn: ", e.what());
    }
  }
  ++overlayRevision_;
  ++failedRevision_;
}

void EditSession::commit(scene::Scene next, const std::string& what) {
  setDraft(std::nullopt);
  undo_.push_back(doc_);
  redo_.clear();
  doc_ = std::move(next);
  dirty_ = true;
  readouts_.clear();
  cut(std::nullopt);
  std::string m = what;
  for (std::size_t i = 0; i < states_.size(); ++i)
    if (!states_[i].cut && !states_[i].hidden) {
      m += "; placement " + std::to_string(i) + " (" + doc_.placements[i].pattern +
           ") is not cut: " + states_[i].message;
      break;
    }
  // What a cut made anyway wants known: the check's findings, a region over a quarter.
  // (for the placements this edit added or changed).
  const scene::Scene& before = undo_.back();
  for (std::size_t i = 0; i < states_.size(); ++i)
    if (states_[i].cut && (i >= before.placements.size() || !samePlacement(before.placements[i], doc_.placements[i])))
      m += cutWarnings(states_[i], i);
  setMessage(m);
}

bool EditSession::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(doc_);
  doc_ = undo_.back();
  undo_.pop_back();
  dirty_ = true;
  readouts_.clear();
  cut(std::nullopt);
  setMessage("undone");
  return true;
}

bool EditSession::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(doc_);
  doc_ = redo_.back();
  redo_.pop_back();
  dirty_ = true;
  readouts_.clear();
  cut(std::nullopt);
  setMessage("redone");
  return true;
}

void EditSession::beginGesture(std::size_t i) {
  if (gesture_) endGesture();
  JZ_ASSERT(i < doc_.placements.size(), "gesture on a placement that does not exist");
  gesture_ = i;
  gestureStart_ = doc_;
  gestureStartShown_ = frame_.placements[i];
  cut(i);  // the placement leaves the cut mesh while it moves
  updateGesture(frame_.placements[i]);
}

void EditSession::updateGesture(const scene::Placement& p,
                                const std::optional<scene::SurfaceAnchor>& liveHint) {
  if (!gesture_) return;
  // The document is the gesture's start with this change (keyed at time_ where animated).
  doc_ = gestureStart_;
  writeShown(doc_, *gesture_, time_, gestureStartShown_, p);
  frame_.placements[*gesture_] = p;
  const scene::SurfaceAnchor a = anchorOf(*gesture_);
  std::optional<scene::SurfaceAnchor> la = liveHint;
  if (!la && a.face >= 0) la = liveAnchor(engine().base(), engine().live(), liveLocator(), a);
  if (!la) {
    dropPreviewJob();
    preview_ = {};
    ++overlayRevision_;
    setMessage("the anchor lies in a hole cut by another placement");
    return;
  }
  (void)liveLocator();  // built here, on this thread, if the live mesh changed
  scene::Placement resolved;
  try {
    resolved = withSamples(p);  // on this thread: pixel strokes need the renderer
  } catch (const Error& e) {
    if (!e.isUserError()) throw;
    dropPreviewJob();
    preview_ = {};
    ++overlayRevision_;
    states_[*gesture_].message = e.reason();
    setMessage("preview: " + states_[*gesture_].message);
    return;
  }
  if (asyncPreview_) {
    if (previewJob_.valid())
      pendingPreview_ = PreviewRequest{resolved, *la, a};  // the newest request waits for the worker
    else
      startPreview(resolved, *la, a);
    return;
  }
  showPreview(computePreview(resolved, *la, a));
}

EditSession::PreviewJob EditSession::computePreview(const scene::Placement& p, const scene::SurfaceAnchor& la,
                                                    const scene::SurfaceAnchor& baseAnchor) const {
  // Reads the live mesh and the live locator only (no member is written: a worker runs it).
  const auto t0 = std::chrono::steady_clock::now();
  PreviewJob job;
  try {
    const auto cuts = p.mirror ? cutsOf(p, baseAnchor)
                               : std::vector<std::pair<scene::Placement, scene::SurfaceAnchor>>{{p, baseAnchor}};
    const surface::Mesh& live = engine().live();
    const scene::PlaceOptions options = placeOptions();
    std::optional<scene::SurfaceLayout> original;  // the entry's layout: its partner shows it reflected
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      // The entry at the live anchor it was given; its partner found on the live mesh.
      std::optional<scene::SurfaceAnchor> at = la;
      if (k > 0) at = liveAnchor(engine().base(), live, *liveLocator_, cuts[k].second);
      if (!at) continue;
      const scene::Placement& q = cuts[k].first;
      auto prep = scene::preparePlacement(live, q, *at, options);
      if (k == 0 && cuts.size() > 1) {
        original = scene::liftLayout(live, prep.chart, prep.patternInChart);
        original->anchor = live.pointAt(at->face, at->bary);
        original->patternArea = prep.report.patternArea;
      } else if (k > 0 && original && q.mirrorOf) {
        // As the engine cuts it: the mirror image of the entry's layout (scene/mirror_layout.h).
        std::vector<surface::FaceId> read;
        scene::useMirrorImage(live, *original, q.mirrorOf->point, q.mirrorOf->normal, *at, options.up,
                              q.region.mode == scene::RegionMode::Circle, options.chartLimits, prep, read);
      }
      append(job.overlay, makePatternOverlay(live, prep));
      if (k == 0) job.report = prep.report;
    }
  } catch (const Error& e) {
    if (!e.isUserError()) throw;
    job.error = e.reason();
  }
  job.ms = msSince(t0);
  return job;
}

void EditSession::showPreview(PreviewJob job) {
  if (!gesture_) return;
  preview_ = std::move(job.overlay);
  ++overlayRevision_;
  ++previewsShown_;
  if (job.error.empty()) {
    states_[*gesture_].report = job.report;
    states_[*gesture_].message.clear();
  } else {
    states_[*gesture_].message = job.error;
    setMessage("preview: " + job.error);
  }
  lastPreviewMs_ = job.ms;
}

void EditSession::startPreview(const scene::Placement& p, const scene::SurfaceAnchor& la,
                               const scene::SurfaceAnchor& baseAnchor) {
  previewJob_ = std::async(std::launch::async,
                           [this, p, la, baseAnchor] { return computePreview(p, la, baseAnchor); });
}

void EditSession::setAsyncPreview(bool on) {
  settlePreview();
  asyncPreview_ = on;
}

bool EditSession::pollPreview() {
  if (!previewJob_.valid() ||
      previewJob_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return false;
  PreviewJob job = previewJob_.get();  // rethrows what the worker threw (not a user error)
  if (pendingPreview_) {
    const PreviewRequest next = *pendingPreview_;
    pendingPreview_.reset();
    startPreview(next.p, next.live, next.base);
  }
  showPreview(std::move(job));
  return true;
}

void EditSession::settlePreview() {
  while (previewJob_.valid()) {
    previewJob_.wait();
    pollPreview();
  }
}

void EditSession::dropPreviewJob() {
  pendingPreview_.reset();
  if (previewJob_.valid()) {
    previewJob_.wait();
    try {
      (void)previewJob_.get();
    } catch (const std::exception& e) {
      log::info("preview dropped: ", e.what());
    }
  }
}

void EditSession::endGesture() {
  if (!gesture_) return;
  dropPreviewJob();
  const std::size_t i = *gesture_;
  gesture_.reset();
  preview_ = {};
  ++overlayRevision_;
  const bool changed = !samePlacement(gestureStart_.placements[i], doc_.placements[i]) ||
                       !sameAnimation(gestureStart_.animation, doc_.animation);
  if (changed) {
    undo_.push_back(gestureStart_);
    redo_.clear();
    dirty_ = true;
    readouts_.clear();
  }
  cut(std::nullopt);
  if (!changed) return;
  std::ostringstream os;
  os << "placement " << i << " (" << doc_.placements[i].pattern << ") ";
  if (states_[i].cut)
    os << "cut in " << std::lround(lastCutMs_) << " ms" << cutWarnings(states_[i]);
  else if (states_[i].hidden)
    os << "changed (hidden at this time)";
  else
    os << "is not cut: " << states_[i].message;
  setMessage(os.str());
}

surface::Mesh EditSession::documentMesh() {
  // What `jianzhi apply` does with the document: a fresh cutter, the placements in order, the
  // anchors and strokes resolved as cut() resolves them (apply's resolvers, render/). A fresh
  // engine's vertex order is apply's; the live one's follows the edits made.
  endGesture();
  const std::vector<PlacementState> keep = states_;
  const CutInputs in = cutInputs(std::nullopt, keep);
  states_ = keep;  // cutInputs notes what it cannot resolve: already known
  std::vector<std::size_t> all(in.index.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  scene::EngineOptions options;
  options.keepGoing = true;  // as apply --keep-going: a placement that cannot be cut is left out
  return scene::applyResolved(engine().base(), stillDocument(in, all), in.anchors, options).result.mesh;
}

const Readout& EditSession::readout(std::size_t i) {
  readouts_.resize(doc_.placements.size());
  auto& slot = readouts_[i];
  if (slot && samePlacement(slot->first, frame_.placements[i])) return slot->second;
  Readout r;
  const scene::SurfaceAnchor a = anchorOf(i);
  if (a.face < 0)
    r.error = "no anchor on the model";
  else
    r = readoutOf(frame_.placements[i], a);
  slot = std::make_pair(frame_.placements[i], r);
  return slot->second;
}

Readout EditSession::readoutOf(const scene::Placement& p, const scene::SurfaceAnchor& a) {
  Readout r;
  try {
    const surface::Mesh& base = engine().base();
    const auto prep = scene::preparePlacement(base, withSamples(p), a, placeOptions());
    r.regionFaces = prep.report.regionFaces;
    r.k = prep.report.k;
    const PatternOverlay o = makePatternOverlay(base, prep);
    r.distortion = chartDistortion(base, prep.chart, o.chartFaces);
    double regionArea = 0, total = 0;
    for (surface::FaceId f : prep.chart.faces) regionArea += base.faceArea(f);
    for (std::size_t f = 0; f < base.faceCount(); ++f) total += base.faceArea(surface::FaceId(f));
    r.regionShare = total > 0 ? regionArea / total : 0;
  } catch (const Error& e) {
    if (!e.isUserError()) throw;
    r.error = e.reason();
  }
  return r;
}

void EditSession::setDraft(const std::optional<scene::Placement>& p) {
  // A region being drawn: shown as the preview (gold) while no gesture is on, with a readout.
  if (gesture_) return;
  dropPreviewJob();
  preview_ = {};
  ++overlayRevision_;
  draft_.reset();
  if (!p) return;
  Readout r;
  const scene::SurfaceAnchor a = p->anchor.surface.value_or(scene::SurfaceAnchor{-1, Vec3(0)});
  if (a.face < 0) {
    r.error = "no anchor on the model";
  } else {
    r = readoutOf(*p, a);
    if (r.error.empty()) {
      try {
        const auto la = liveAnchor(engine().base(), engine().live(), liveLocator(), a);
        if (!la) throw Error(ErrorCode::InvalidArgument, "the region's anchor lies in a hole cut by another placement");
        const auto prep = scene::preparePlacement(engine().live(), withSamples(*p), *la, placeOptions());
        preview_ = makePatternOverlay(engine().live(), prep);
      } catch (const Error& e) {
        if (!e.isUserError()) throw;
        r.error = e.reason();
      }
    }
  }
  draft_ = r;
}

}  // namespace jz::app
