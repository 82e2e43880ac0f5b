#include "app/stroke_tool.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/segment_distance.h"
#include "geom2/predicates.h"
#include "pattern/param_schema.h"
#include "pattern/pattern_registry.h"
#include "scene/place_pattern.h"

namespace jz::app {
namespace {

// Freehand points: one per this many frame pixels of travel; at most kMaxPoints kept.
constexpr double kFreehandSpacing = 6;
constexpr std::size_t kMaxPoints = 64;
// A dropped point may lie this share of the 3D chord between the points kept on either side
// from that chord (the surface curve refuses a spline a quarter of it off the model).
constexpr double kDepthTolerance = 0.08;
// Two points drawn a few pixels apart but this many typical steps apart on the model: the
// path went over an edge of what is seen, from one part of the model to another behind it.
constexpr double kJumpFactor = 10;

void douglasPeucker(const std::vector<Vec2>& p, std::size_t i, std::size_t j, double tol, std::vector<bool>& keep) {
  if (j <= i + 1) return;
  double worst = -1;
  std::size_t at = i;
  for (std::size_t k = i + 1; k < j; ++k)
    if (const double d = geom2::pointSegmentDistance(p[k], p[i], p[j]); d > worst) worst = d, at = k;
  if (worst <= tol) return;
  keep[at] = true;
  douglasPeucker(p, i, at, tol, keep);
  douglasPeucker(p, at, j, tol, keep);
}

// Keeps, between kept points i < j (j may be world.size(): the first point again), the
// dropped point farthest from the 3D chord while it is farther than relative * the chord.
void keepDepth(const std::vector<Vec3>& world, std::size_t i, std::size_t j, double relative, std::vector<bool>& keep) {
  if (j <= i + 1) return;
  const Vec3& b = world[j % world.size()];
  const double chord = glm::length(b - world[i]);
  double worst = -1;
  std::size_t at = i;
  for (std::size_t k = i + 1; k < j; ++k)
    if (const double d = pointSegmentDistance(world[k], world[i], b); d > worst) worst = d, at = k;
  if (worst <= relative * chord) return;
  keep[at] = true;
  keepDepth(world, i, at, relative, keep);
  keepDepth(world, at, j, relative, keep);
}

bool inside(const std::vector<Vec2>& poly, const Vec2& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > q.y) != (poly[j].y > q.y) &&
        q.x < poly[j].x + (poly[i].x - poly[j].x) * (q.y - poly[j].y) / (poly[i].y - poly[j].y))
      in = !in;
  return in;
}

double edgeDistance(const std::vector<Vec2>& poly, const Vec2& q) {
  double d = std::numeric_limits<double>::max();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    d = std::min(d, geom2::pointSegmentDistance(q, poly[j], poly[i]));
  return d;
}

}  // namespace

std::vector<std::size_t> simplifyPolyline(const std::vector<Vec2>& points, double tol, bool closed) {
  const std::size_t n = points.size();
  if (n <= 2) {
    std::vector<std::size_t> all(n);
    for (std::size_t k = 0; k < n; ++k) all[k] = k;
    return all;
  }
  std::vector<bool> keep(n, false);
  keep[0] = true;
  if (closed) {
    // The point farthest from the first splits the loop into two open runs.
    std::size_t far = 1;
    for (std::size_t k = 1; k < n; ++k)
      if (glm::length(points[k] - points[0]) > glm::length(points[far] - points[0])) far = k;
    keep[far] = true;
    douglasPeucker(points, 0, far, tol, keep);
    std::vector<Vec2> rest(points.begin() + std::ptrdiff_t(far), points.end());
    rest.push_back(points[0]);
    std::vector<bool> keepRest(rest.size(), false);
    douglasPeucker(rest, 0, rest.size() - 1, tol, keepRest);
    for (std::size_t k = 1; k + 1 < rest.size(); ++k)
      if (keepRest[k]) keep[far + k] = true;
  } else {
    keep[n - 1] = true;
    douglasPeucker(points, 0, n - 1, tol, keep);
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(k);
  return out;
}

std::vector<std::size_t> keepSurfaceShape(const std::vector<Vec3>& world, const std::vector<std::size_t>& kept,
                                          double relative, bool closed) {
  std::vector<bool> keep(world.size(), false);
  for (std::size_t k : kept) keep[k] = true;
  for (std::size_t a = 0; a + 1 < kept.size(); ++a) keepDepth(world, kept[a], kept[a + 1], relative, keep);
  if (closed && !kept.empty()) keepDepth(world, kept.back(), kept.front() + world.size(), relative, keep);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < world.size(); ++k)
    if (keep[k]) out.push_back(k);
  return out;
}

std::optional<std::size_t> depthJump(const std::vector<Vec3>& world, double minJump) {
  if (world.size() < 3) return std::nullopt;
  std::vector<double> steps;
  for (std::size_t k = 0; k + 1 < world.size(); ++k) steps.push_back(glm::length(world[k + 1] - world[k]));
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double typical = sorted[sorted.size() / 2];
  std::optional<std::size_t> worst;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k] > std::max(kJumpFactor * typical, minJump) && (!worst || steps[k] > steps[*worst])) worst = k;
  return worst;
}

Vec2 deepestInside(const std::vector<Vec2>& poly) {
  Vec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max()), centroid(0);
  for (const Vec2& p : poly) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    centroid += p / double(poly.size());
  }
  Vec2 best = centroid;
  double bestD = inside(poly, centroid) ? edgeDistance(poly, centroid) : -1;
  // A grid over the bounds, then finer grids about the best point found.
  Vec2 step = (hi - lo) / 24.0;
  Vec2 from = lo;
  for (int round = 0; round < 4 && step.x > 0 && step.y > 0; ++round) {
    for (int i = 0; i <= 24; ++i)
      for (int j = 0; j <= 24; ++j) {
        const Vec2 q = from + Vec2(i * step.x, j * step.y);
        if (!inside(poly, q)) continue;
        if (const double d = edgeDistance(poly, q); d > bestD) bestD = d, best = q;
      }
    from = best - step;
    step /= 12.0;
  }
  return best;
}

bool StrokeTool::dragDraws(const EditContext& ctx) {
  try {
    return drawnRegionOf(ctx.next.pattern) != scene::RegionMode::Circle;
  } catch (const Error&) {
    return false;
  }
}

void StrokeTool::beginFreehand(EditContext& ctx, const Pick& hit, const Vec2& framePx) {
  ctx.session().endGesture();  // (not ctx.finishGestures: this drag is the tools' own)
  ctx.selected.reset();
  reset();
  ctx.session().setDraft(std::nullopt);
  kind_ = drawnRegionOf(ctx.next.pattern) == scene::RegionMode::Strip ? Kind::Strip : Kind::Boundary;
  freehand_ = true;
  points_.push_back(hit.base);
  world_.push_back(anchorPoint(ctx.session().base(), hit.base));
  screen_.push_back(framePx);
  ctx.session().setMessage(kind_ == Kind::Strip ? "drawing a line: let go to place it"
                                                : "drawing a boundary: let go to close it and fill it");
}

void StrokeTool::freehandPoint(EditContext& ctx, const Pick& hit, const Vec2& framePx) {
  if (!freehand_ || glm::length(framePx - screen_.back()) < kFreehandSpacing) return;
  points_.push_back(hit.base);
  world_.push_back(anchorPoint(ctx.session().base(), hit.base));
  screen_.push_back(framePx);
}

void StrokeTool::endFreehand(EditContext& ctx, ScreenPicker& picker) {
  if (!freehand_) return;
  EditSession& session = ctx.session();
  const bool strip = kind_ == Kind::Strip;
  // A path that leaves one part of the model for another behind it is no curve on the
  // surface: said as such (the curve's own refusal would ask for a point between two).
  if (const auto jump = depthJump(world_, 0.02 * ctx.modelDiagonal())) {
    const double gap = glm::length(world_[*jump + 1] - world_[*jump]);
    reset();
    session.setMessage(std::string(strip ? "the line drawn" : "the boundary drawn") + " jumps " +
                       pattern::formatNumber(gap) +
                       " model units from one point to the next (it goes over an edge of the model as seen from here, or off it, onto another part): draw it where the surface runs on, or turn the view");
    return;
  }
  // Fewer points, the shape kept (what is drawn within a pixel or two), at most kMaxPoints.
  std::vector<std::size_t> kept;
  for (double tol = 1.0;; tol *= 1.5) {
    kept = simplifyPolyline(screen_, tol, !strip);
    if (kept.size() <= kMaxPoints) break;
  }
  // What is straight on the screen may bend in depth (a line over a rounded back): the
  // surface curve between two kept points must stay near the model, so the points where the
  // drawn path leaves its 3D chord are kept too.
  kept = keepSurfaceShape(world_, kept, kDepthTolerance, !strip);
  std::vector<scene::SurfaceAnchor> points;
  std::vector<Vec2> screen;
  for (std::size_t k : kept) points.push_back(points_[k]), screen.push_back(screen_[k]);
  const std::vector<Vec2> drawn = screen_;
  reset();
  if (points.size() < (strip ? 2u : 3u)) {
    session.setMessage(strip ? "the line is too short: drag along the model to draw it"
                             : "the boundary is too small: drag around the region to fill");
    return;
  }
  scene::Placement p = ctx.next;
  p.anchor = {};
  p.region.curve.clear();
  p.region.boundary.clear();
  if (strip) {
    p.region.mode = scene::RegionMode::Strip;
    p.anchor.surface = points.front();
    for (const auto& a : points) p.region.curve.push_back({std::nullopt, a});
    if (!(p.region.width > 0)) p.region.width = 0.05 * ctx.modelDiagonal();
    place(ctx, std::move(p), "along the line drawn");
    return;
  }
  // The seed: the point inside what was drawn farthest from its edges, on the model.
  const Vec2 in = deepestInside(drawn);
  const auto seed = picker.pickOnFrame(session, in);
  if (!seed) {
    session.setMessage("the inside of the boundary drawn is not on the model: draw it around a part of the model");
    return;
  }
  p.region.mode = scene::RegionMode::Boundary;
  p.anchor.surface = seed->base;
  for (const auto& a : points) p.region.boundary.push_back({std::nullopt, a});
  place(ctx, std::move(p), "in the boundary drawn (" + std::to_string(points.size()) + " points)");
}

scene::RegionMode drawnRegionOf(const std::string& id) {
  const pattern::PatternInfo& info = pattern::patternInfo(id);
  if (info.followsCurve()) return scene::RegionMode::Strip;
  if (info.needsRegion) return scene::RegionMode::Boundary;
  return scene::RegionMode::Circle;
}

void StrokeTool::start(EditContext& ctx) {
  ctx.finishGestures();
  ctx.selected.reset();
  EditSession& session = ctx.session();
  const scene::RegionMode mode = drawnRegionOf(ctx.next.pattern);
  if (mode == scene::RegionMode::Circle) {
    session.setMessage("'" + ctx.next.pattern +
                       "' is not drawn: pick " +
                       pattern::patternList([](const pattern::PatternInfo& i) { return i.followsCurve(); }) +
                       " (a central line) or " +
                       pattern::patternList([](const pattern::PatternInfo& i) { return i.needsRegion; }) + " (a boundary)");
    return;
  }
  reset();
  session.setDraft(std::nullopt);
  kind_ = mode == scene::RegionMode::Strip ? Kind::Strip : Kind::Boundary;
  session.setMessage(mode == scene::RegionMode::Strip ? "drawing a central line: click points along it, Enter to finish, Esc to cancel"
                                     : "drawing a boundary: click points around the region, Enter to close it, Esc to cancel");
}

void StrokeTool::place(EditContext& ctx, scene::Placement p, const std::string& how) {
  scene::Scene next = ctx.session().doc();
  next.placements.push_back(p);
  const std::size_t i = next.placements.size() - 1;
  reset();
  ctx.session().commit(std::move(next), "placed '" + p.pattern + "' " + how + " as placement " + std::to_string(i));
  ctx.selected = i;
}

void StrokeTool::click(EditContext& ctx, const Pick& hit) {
  if (kind_ == Kind::Seed) {
    // The seed is the placement's anchor; the region is flood-filled from it.
    scene::Placement p = ctx.next;
    p.anchor = {};
    p.anchor.surface = hit.base;
    p.region.mode = scene::RegionMode::Boundary;
    p.region.curve.clear();
    p.region.boundary.clear();
    for (const auto& a : points_) p.region.boundary.push_back({std::nullopt, a});
    place(ctx, std::move(p), "in the drawn boundary");
    return;
  }
  points_.push_back(hit.base);
  world_.push_back(anchorPoint(ctx.session().base(), hit.base));
  ctx.session().setMessage(std::to_string(points_.size()) + " point(s); Enter to finish, Esc to cancel");
  updateDraft(ctx);
}

void StrokeTool::finish(EditContext& ctx) {
  EditSession& session = ctx.session();
  if (kind_ == Kind::Boundary) {
    if (points_.size() < 3) {
      session.setMessage("a boundary needs at least 3 points (" + std::to_string(points_.size()) + " so far)");
      return;
    }
    kind_ = Kind::Seed;
    session.setMessage("boundary closed: click the seed inside it");
    updateDraft(ctx);
    return;
  }
  if (kind_ != Kind::Strip) return;
  if (points_.size() < 2) {
    session.setMessage("a central line needs at least 2 points (" + std::to_string(points_.size()) + " so far)");
    return;
  }
  scene::Placement p = ctx.next;
  p.anchor = {};
  p.anchor.surface = points_.front();  // where the curve is looked up
  p.region.mode = scene::RegionMode::Strip;
  p.region.boundary.clear();
  p.region.curve.clear();
  for (const auto& a : points_) p.region.curve.push_back({std::nullopt, a});
  if (!(p.region.width > 0)) p.region.width = 0.05 * ctx.modelDiagonal();
  place(ctx, std::move(p), "along the drawn line");
}

void StrokeTool::cancel(EditContext& ctx) {
  reset();
  ctx.session().setDraft(std::nullopt);
  ctx.session().setMessage("drawing cancelled");
}

std::optional<scene::Placement> StrokeTool::placement(EditContext& ctx) const {
  const bool strip = kind_ == Kind::Strip;
  if (kind_ == Kind::None || points_.size() < (strip ? 2u : 3u)) return std::nullopt;
  scene::Placement p = ctx.next;
  p.anchor = {};
  p.region.curve.clear();
  p.region.boundary.clear();
  if (strip) {
    p.region.mode = scene::RegionMode::Strip;
    p.anchor.surface = points_.front();
    for (const auto& a : points_) p.region.curve.push_back({std::nullopt, a});
    if (!(p.region.width > 0)) p.region.width = 0.05 * ctx.modelDiagonal();
  } else {
    p.region.mode = scene::RegionMode::Boundary;
    Vec3 c(0);
    for (const Vec3& w : world_) c += w;
    c /= double(world_.size());
    EditSession& session = ctx.session();
    auto seed = session.baseLocator().locate(c);
    if (!seed) seed = scene::closestSurfacePoint(session.base(), c);
    p.anchor.surface = *seed;
    for (const auto& a : points_) p.region.boundary.push_back({std::nullopt, a});
  }
  return p;
}

void StrokeTool::updateDraft(EditContext& ctx) {
  // The stroke's pattern shown as the preview while it is drawn, with its readout; why it
  // cannot be placed (yet) goes to the status bar.
  EditSession& session = ctx.session();
  const auto p = placement(ctx);
  session.setDraft(p);
  if (p && session.draft() && !session.draft()->error.empty())
    session.setMessage(std::to_string(points_.size()) + " point(s), not placeable as drawn: " +
                       session.draft()->error + " (Enter, Esc)");
}

}  // namespace jz::app
