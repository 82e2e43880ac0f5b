#include "app/screen_picker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom2/predicates.h"
#include "render/reverse_projection.h"
#include "surface/triangle_geometry.h"

namespace jz::app {

void ScreenPicker::frameDrawn(const Camera& camera, std::uint64_t revision) {
  camera_ = camera;
  revision_ = revision;
  stale_ = true;
}

void ScreenPicker::setWindowSize(int width, int height) {
  windowWidth_ = width;
  windowHeight_ = height;
}

Vec2 ScreenPicker::toFrame(const Vec2& px) const {
  return {px.x * double(camera_.width) / double(std::max(1, windowWidth_)),
          px.y * double(camera_.height) / double(std::max(1, windowHeight_))};
}

const render::Frame& ScreenPicker::frame() {
  if (stale_) {
    reader_(frame_);
    stale_ = false;
  }
  return frame_;
}

std::optional<Pick> ScreenPicker::pick(EditSession& session, const Vec2& px) {
  return pickOnFrame(session, toFrame(px));
}

std::optional<Pick> ScreenPicker::pickOnFrame(EditSession& session, const Vec2& at) {
  const render::Frame& f = frame();
  if (camera_.width != f.width || camera_.height != f.height) return std::nullopt;
  const auto hit = render::pickPixel(f, camera_, int(std::floor(at.x)), int(std::floor(at.y)));
  if (!hit) return std::nullopt;
  const surface::Mesh& live = session.live();
  Pick p;
  if (hit->triangle < kPreviewIdBase && revision_ == session.liveRevision() &&
      hit->triangle < live.faceCount() && !live.isDeleted(surface::FaceId(hit->triangle))) {
    // The triangle-ID readback names the face (slot i is live face i); the depth gives the
    // point on it.
    const surface::FaceId face = surface::FaceId(hit->triangle);
    const auto q = live.facePositions(face);
    Vec3 bary;
    p.point = surface::closestPointOnTriangle(hit->world, q[0], q[1], q[2], &bary);
    p.live = {face, bary};
  } else {
    // An overlay, or a mesh that changed since the frame was drawn: find the face by point.
    const auto la = session.liveLocator().locate(hit->world);
    if (!la) return std::nullopt;
    p.live = *la;
    p.point = anchorPoint(live, *la);
  }
  const auto b = session.baseLocator().locate(p.point);
  if (!b) return std::nullopt;
  p.base = *b;
  return p;
}

namespace {

// How far the cursor is from a strip's drawn line, in half-widths on screen.
double stripDistance(const EditSession& session, const Camera& cam, const scene::Placement& pl,
                     const Vec3& anchor, const Vec2& cursor) {
  const Vec3 right = glm::normalize(glm::cross(cam.forward(), cam.up));
  const Vec3 q = cam.project(anchor);
  const double half =
      std::max(6.0, glm::length(Vec2(cam.project(anchor + 0.5 * pl.region.width * right)) - Vec2(q)));
  double best = std::numeric_limits<double>::infinity();
  std::optional<Vec2> prev;
  for (const scene::Anchor& c : pl.region.curve) {
    if (!c.surface) break;
    const Vec3 cq = cam.project(anchorPoint(session.base(), *c.surface));
    const Vec2 cur(cq.x, cq.y);
    if (prev) best = std::min(best, geom2::pointSegmentDistance(cursor - Vec2(0.5), *prev, cur) / half);
    prev = cur;
  }
  return best;
}

}  // namespace

std::optional<std::size_t> ScreenPicker::placementAt(const EditContext& ctx, const Vec2& px,
                                                     bool* partner) {
  // A click on a hole of the pattern still selects it, though the depth buffer there shows
  // what lies behind.
  const render::Frame& fr = frame();
  const Camera& cam = camera_;
  if (cam.width != fr.width || cam.height != fr.height) return std::nullopt;
  const EditSession& session = ctx.session();
  const Vec3 f = cam.forward();
  const Vec3 right = glm::normalize(glm::cross(f, cam.up));
  std::optional<std::size_t> best;
  double bestRatio = 1.05;  // within the pattern's radius, with a little slack
  const auto& doc = session.doc();
  if (partner) *partner = false;
  // Each entry, and the partner of a mirrored one (a click on either selects the entry).
  for (std::size_t j = 0; j < 2 * doc.placements.size(); ++j) {
    const std::size_t i = j / 2;
    const bool isPartner = j % 2 == 1;
    if (!session.visible(i)) continue;  // hidden at this time: nothing to grab
    const scene::SurfaceAnchor a = isPartner ? session.states()[i].partnerAnchor.value_or(scene::SurfaceAnchor{-1, Vec3(0)})
                                             : session.anchorOf(i);
    if (a.face < 0) continue;
    double r = session.states()[i].report.patternRadius;
    if (!(r > 0))
      if (const auto unit = ctx.unitRadius(doc.placements[i].pattern)) r = session.shown(i).scale * *unit;
    const Vec3 A = anchorPoint(session.base(), a);
    const Vec3 q = cam.project(A);
    if (!(q.z > 0 && q.z < 1)) continue;
    const int col = int(std::floor(q.x + 0.5)), row = int(std::floor(q.y + 0.5));
    if (fr.contains(col, row)) {
      const double seen = fr.depth[fr.index(col, row)];
      const Vec3 back = cam.project(A - 0.05 * r * f);  // a little towards the eye: depth slack
      if (seen < back.z) continue;  // paper in front of the anchor: it is on the far side
    }
    const double rp = glm::length(Vec2(cam.project(A + r * right)) - Vec2(q));
    if (!(rp > 0)) continue;
    double ratio = glm::length(toFrame(px) - Vec2(q)) / rp;
    const scene::Placement& pl = session.shown(i);
    if (!isPartner && pl.region.mode == scene::RegionMode::Strip && pl.region.curve.size() >= 2)
      ratio = std::min(ratio, stripDistance(session, cam, pl, A, toFrame(px)));
    if (ratio < bestRatio) {
      bestRatio = ratio, best = i;
      if (partner) *partner = isPartner;
    }
  }
  return best;
}

}  // namespace jz::app
