// The viewer's input tools without a window: synthetic input frames through ViewportTools on an
// EditSession over a flat sheet, picking on a frame the test makes on the CPU (what the GPU's
// triangle-ID and depth readback would hold), so placing, moving, scaling, rotating, the wheel
// and drawn regions are checked on the document they make.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/edit_commands.h"
#include "app/edit_context.h"
#include "app/edit_session.h"
#include "app/screen_picker.h"
#include "app/view_camera.h"
#include "app/viewport_tools.h"
#include "core/error.h"
#include "render/mesh_renderer.h"
#include "app/stroke_tool.h"
#include "render/stroke_resolver.h"
#include "surface/primitives.h"
#include "surface/surface_curve.h"
#include "surface/triangle_geometry.h"

using namespace jz;

namespace {

constexpr int kW = 320, kH = 240;

// The frame a GPU would draw of a sheet in the z = 0 plane: per pixel, the live face under the
// pixel centre and its depth; background where the ray misses the paper (off the sheet, or in
// a hole of the cut).
void drawSheet(app::EditSession& session, const Camera& cam, render::Frame& f) {
  f.width = cam.width;
  f.height = cam.height;
  f.depth.assign(std::size_t(f.width) * f.height, 1.0f);
  f.triangleId.assign(f.depth.size(), render::kBackgroundId);
  const surface::Mesh& live = session.live();
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      const Ray r = cam.rayThroughPixel(col, row);
      if (std::abs(r.direction.z) < 1e-12) continue;
      const double t = -r.origin.z / r.direction.z;
      if (t <= 0) continue;
      const Vec3 p = r.origin + t * r.direction;
      const auto a = session.liveLocator().locate(p);
      if (!a || glm::length(app::anchorPoint(live, *a) - p) > 1e-9) continue;
      f.depth[f.index(col, row)] = float(cam.project(p).z);
      f.triangleId[f.index(col, row)] = std::uint32_t(a->face);
    }
}

// A sheet, its session, the context the tools act on, the view, and the frame on screen.
struct Sheet {
  scene::Scene doc;
  std::unique_ptr<app::EditSession> session;
  std::unique_ptr<app::EditContext> ctx;
  std::unique_ptr<app::ViewCamera> view;
  std::unique_ptr<app::ScreenPicker> picker;
  app::ViewportTools tools;
  app::ViewportTools::Clock::time_point now = app::ViewportTools::Clock::now();
  app::InputFrame held;

  explicit Sheet(const std::string& pattern = "circular") {
    surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
    doc.camera = Camera::framing(grid.bounds(), {0, 0, 1}, kW, kH);
    auto strokes = [](const surface::Mesh& m, scene::Scene& s) { render::resolveStrokes(nullptr, m, s); };
    session = std::make_unique<app::EditSession>(doc, std::move(grid), nullptr, strokes);
    ctx = std::make_unique<app::EditContext>(*session, std::vector<app::PatternThumbnail>{});
    ctx->finishGestures = [this] { tools.finishGestures(*ctx); };
    view = std::make_unique<app::ViewCamera>(doc.camera, session->base().bounds());
    picker = std::make_unique<app::ScreenPicker>([this](render::Frame& f) { drawSheet(*session, picker->camera(), f); });
    picker->setWindowSize(kW, kH);
    ctx->choosePattern(pattern);
    redraw();
  }
  // What drawing a frame tells the picker.
  void redraw() { picker->frameDrawn(view->camera(), session->liveRevision()); }
  [[nodiscard]] Vec2 pixelOf(const Vec3& w) const {
    const Vec3 q = view->camera().project(w);
    return {q.x + 0.5, q.y + 0.5};
  }
  [[nodiscard]] Vec3 anchorOf(std::size_t i) const {
    return app::anchorPoint(session->base(), *session->doc().placements[i].anchor.surface);
  }
  void frame(const app::InputFrame& in) {
    tools.handle(*ctx, *picker, *view, in, false, now);
    redraw();
    held = in;
  }
  void moveTo(const Vec2& px) {
    app::InputFrame in = held;
    in.mouse = px;
    in.wheel = 0;
    frame(in);
  }
  void press(int mods = 0) {
    app::InputFrame in = held;
    in.down[0] = true;
    in.mods = mods;
    frame(in);
  }
  void release() {
    app::InputFrame in = held;
    in.down[0] = false;
    frame(in);
  }
  void click(const Vec2& px) {
    moveTo(px);
    press();
    release();
  }
  void drag(const Vec2& from, const Vec2& to, int mods = 0, int steps = 8) {
    moveTo(from);
    press(mods);
    for (int k = 1; k <= steps; ++k) moveTo(from + (to - from) * (double(k) / steps));
    release();
    held.mods = 0;
  }
  void wheel(const Vec2& px, double steps, int mods) {
    app::InputFrame in = held;
    in.mouse = px;
    in.wheel = steps;
    in.mods = mods;
    frame(in);
    held.wheel = 0;
    held.mods = 0;
  }
};

// One pixel of the frame, in model units on the sheet.
double pixelSize(const Sheet& s) {
  return glm::length(s.view->camera().unproject(kW / 2.0, kH / 2.0, s.view->camera().project(Vec3(0)).z) -
                     s.view->camera().unproject(kW / 2.0 + 1, kH / 2.0, s.view->camera().project(Vec3(0)).z));
}

}  // namespace

TEST(ViewerTools, AClickPlacesTheNextPatternWhereTheFrameShowsTheSheet) {
  Sheet s;
  const Vec3 at(0.4, -0.3, 0);
  s.click(s.pixelOf(at));
  ASSERT_EQ(s.session->doc().placements.size(), 1u) << s.session->message();
  EXPECT_EQ(s.session->doc().placements[0].pattern, "circular");
  EXPECT_LT(glm::length(s.anchorOf(0) - at), 1.5 * pixelSize(s));
  EXPECT_EQ(s.ctx->selected, std::optional<std::size_t>(0));
  EXPECT_TRUE(s.session->states()[0].cut) << s.session->states()[0].message;
  EXPECT_EQ(s.session->message().rfind("placed 'circular' as placement 0", 0), 0u) << s.session->message();
  // A second click on it selects it and places nothing.
  s.ctx->selected.reset();
  s.click(s.pixelOf(at));
  EXPECT_EQ(s.session->doc().placements.size(), 1u);
  EXPECT_EQ(s.ctx->selected, std::optional<std::size_t>(0));
  EXPECT_EQ(s.session->message(), "selected placement 0 (circular)");
  // Off the sheet: nothing placed, and the status line says where and why.
  const Vec2 corner(2, 2);
  ASSERT_FALSE(s.picker->pick(*s.session, corner)) << "the corner is background";
  s.click(corner);
  EXPECT_EQ(s.session->doc().placements.size(), 1u);
  EXPECT_EQ(s.session->message(), "nothing under the cursor at (2, 2): click on the model to place 'circular'");
}

TEST(ViewerTools, ADraggedPlacementFollowsTheCursorAndIsOneUndoStep) {
  Sheet s;
  const Vec3 a(-0.5, 0.2, 0), b(0.6, 0.5, 0);
  s.click(s.pixelOf(a));
  ASSERT_EQ(s.session->doc().placements.size(), 1u);
  s.drag(s.pixelOf(a), s.pixelOf(b));
  EXPECT_FALSE(s.session->gestureIndex()) << "the release ends the gesture";
  ASSERT_EQ(s.session->doc().placements.size(), 1u);
  EXPECT_LT(glm::length(s.anchorOf(0) - b), 1.5 * pixelSize(s));
  EXPECT_TRUE(s.session->states()[0].cut);
  // The whole drag is one undo step: back to where it was placed, still placed.
  ASSERT_TRUE(s.session->undo());
  ASSERT_EQ(s.session->doc().placements.size(), 1u);
  EXPECT_LT(glm::length(s.anchorOf(0) - a), 1.5 * pixelSize(s));
  // A drag that starts off any placement orbits the view and leaves the document alone.
  const Camera before = s.view->camera();
  s.drag(s.pixelOf(Vec3(1.5, -1.5, 0)), s.pixelOf(Vec3(1.2, -1.0, 0)));
  EXPECT_NE(s.view->camera().eye, before.eye);
  EXPECT_LT(glm::length(s.anchorOf(0) - a), 1.5 * pixelSize(s));
}

TEST(ViewerTools, CtrlDragScalesAndShiftDragRotatesFromTheGrabbedValue) {
  Sheet s;
  const Vec3 a(0.1, 0.1, 0);
  s.click(s.pixelOf(a));
  const double s0 = s.session->doc().placements[0].scale;
  const Vec3 placed = s.anchorOf(0);
  const Vec2 p = s.pixelOf(a);
  s.drag(p, p + Vec2(75, 0), app::kModCtrl);  // e^(75/150)
  EXPECT_NEAR(s.session->doc().placements[0].scale / s0, std::exp(0.5), 1e-9);
  EXPECT_LT(glm::length(s.anchorOf(0) - placed), 1e-12) << "scaling keeps the anchor";
  s.drag(p, p + Vec2(40, 0), app::kModShift);  // -0.5 degree per pixel
  EXPECT_NEAR(s.session->doc().placements[0].rotationDeg, -20.0, 1e-9);
  s.drag(p, p + Vec2(-440, 0), app::kModShift);  // +220 degrees from -20: wraps into [-180, 180]
  EXPECT_NEAR(s.session->doc().placements[0].rotationDeg, -160.0, 1e-9);
  EXPECT_NEAR(s.session->doc().placements[0].scale / s0, std::exp(0.5), 1e-9);
  // Pure functions of the start value and the travel.
  scene::Placement q;
  q.scale = 2;
  q.rotationDeg = 170;
  using T = app::ScaleRotateTool;
  EXPECT_NEAR(T::dragged(q, T::Mode::Scale, -150).scale, 2 / std::exp(1.0), 1e-12);
  EXPECT_NEAR(T::dragged(q, T::Mode::Rotate, -40).rotationDeg, -170.0, 1e-12);
}

TEST(ViewerTools, WheelStepsOnTheSelectedPlacementAreOneGestureUntilTheWheelPauses) {
  Sheet s;
  const Vec3 a(-0.2, 0.3, 0);
  s.click(s.pixelOf(a));
  const double s0 = s.session->doc().placements[0].scale;
  const bool undoBefore = s.session->canUndo();
  s.wheel(s.pixelOf(a), 1, app::kModCtrl);
  s.wheel(s.pixelOf(a), 2, app::kModCtrl);
  EXPECT_TRUE(s.tools.scaleRotate().wheelActive());
  EXPECT_EQ(s.session->gestureIndex(), std::optional<std::size_t>(0)) << "a gesture while the wheel turns";
  EXPECT_FALSE(s.tools.scaleRotate().wheelPaused(s.now + std::chrono::milliseconds(300)));
  EXPECT_TRUE(s.tools.scaleRotate().wheelPaused(s.now + std::chrono::milliseconds(500)));
  s.tools.endWheelGesture(*s.ctx);
  EXPECT_FALSE(s.session->gestureIndex());
  EXPECT_NEAR(s.session->doc().placements[0].scale / s0, 1.1 * 1.1 * 1.1, 1e-9);
  EXPECT_TRUE(s.session->states()[0].cut);
  // Three steps, one undo step.
  ASSERT_TRUE(undoBefore);
  ASSERT_TRUE(s.session->undo());
  EXPECT_NEAR(s.session->doc().placements[0].scale, s0, 1e-12);
  ASSERT_TRUE(s.session->redo());
  // Shift turns it: +5 degrees a step.
  s.wheel(s.pixelOf(a), -3, app::kModShift);
  s.tools.endWheelGesture(*s.ctx);
  EXPECT_NEAR(s.session->doc().placements[0].rotationDeg, -15.0, 1e-9);
  // Without Ctrl or Shift (or with nothing selected) the wheel zooms the view instead.
  const Camera before = s.view->camera();
  const double scale = s.session->doc().placements[0].scale;
  s.wheel(s.pixelOf(a), 1, 0);
  EXPECT_LT(glm::length(s.view->camera().eye - s.view->camera().target), glm::length(before.eye - before.target));
  s.ctx->selected.reset();
  s.wheel(s.pixelOf(a), 1, app::kModCtrl);
  EXPECT_FALSE(s.tools.scaleRotate().wheelActive());
  EXPECT_EQ(s.session->doc().placements[0].scale, scale);
}

TEST(ViewerTools, TheStrokeToolClosesABoundaryAndItsSeedPlacesTheRegion) {
  Sheet s("crescent-region");
  app::StrokeTool& stroke = s.tools.stroke();
  const std::vector<Vec3> ring = {{-0.6, -0.5, 0}, {0.6, -0.5, 0}, {0.6, 0.5, 0}, {-0.6, 0.5, 0}};
  stroke.start(*s.ctx);
  ASSERT_EQ(stroke.kind(), app::StrokeTool::Kind::Boundary) << s.session->message();
  s.click(s.pixelOf(ring[0]));
  s.click(s.pixelOf(ring[1]));
  EXPECT_TRUE(s.session->doc().placements.empty()) << "clicks while drawing add points";
  ASSERT_EQ(stroke.points().size(), 2u);
  stroke.finish(*s.ctx);  // too few to close
  EXPECT_EQ(stroke.kind(), app::StrokeTool::Kind::Boundary);
  EXPECT_EQ(s.session->message(), "a boundary needs at least 3 points (2 so far)");
  s.click(s.pixelOf(ring[2]));
  s.click(s.pixelOf(ring[3]));
  ASSERT_TRUE(s.session->draft().has_value()) << "the region is previewed while it is drawn";
  stroke.finish(*s.ctx);
  EXPECT_EQ(stroke.kind(), app::StrokeTool::Kind::Seed);
  EXPECT_TRUE(stroke.closed());
  EXPECT_EQ(s.session->message(), "boundary closed: click the seed inside it");
  const Vec3 seed(0.05, 0.02, 0);
  s.click(s.pixelOf(seed));
  EXPECT_FALSE(stroke.active());
  ASSERT_EQ(s.session->doc().placements.size(), 1u);
  const scene::Placement& p = s.session->doc().placements[0];
  EXPECT_EQ(p.pattern, "crescent-region");
  EXPECT_EQ(p.region.mode, scene::RegionMode::Boundary);
  ASSERT_EQ(p.region.boundary.size(), ring.size());
  for (std::size_t k = 0; k < ring.size(); ++k) {
    ASSERT_TRUE(p.region.boundary[k].surface.has_value());
    EXPECT_LT(glm::length(app::anchorPoint(s.session->base(), *p.region.boundary[k].surface) - ring[k]), 1.5 * pixelSize(s));
  }
  EXPECT_LT(glm::length(s.anchorOf(0) - seed), 1.5 * pixelSize(s)) << "the seed is the anchor";
  EXPECT_EQ(s.ctx->selected, std::optional<std::size_t>(0));
  // Esc drops a stroke and its draft.
  stroke.start(*s.ctx);
  s.click(s.pixelOf(Vec3(1.2, 1.2, 0)));
  stroke.cancel(*s.ctx);
  EXPECT_FALSE(stroke.active());
  EXPECT_FALSE(s.session->draft().has_value());
  EXPECT_EQ(s.session->doc().placements.size(), 1u);
}

TEST(ViewerTools, TheStrokeToolMakesAStripAlongAFinishedLine) {
  Sheet s("free-line");
  app::StrokeTool& stroke = s.tools.stroke();
  stroke.start(*s.ctx);
  ASSERT_EQ(stroke.kind(), app::StrokeTool::Kind::Strip);
  EXPECT_FALSE(stroke.closed());
  s.click(s.pixelOf(Vec3(-0.8, 0, 0)));
  stroke.finish(*s.ctx);
  EXPECT_EQ(s.session->message(), "a central line needs at least 2 points (1 so far)");
  s.click(s.pixelOf(Vec3(0, 0.3, 0)));
  s.click(s.pixelOf(Vec3(0.8, 0, 0)));
  stroke.finish(*s.ctx);
  ASSERT_EQ(s.session->doc().placements.size(), 1u);
  const scene::Placement& p = s.session->doc().placements[0];
  EXPECT_EQ(p.region.mode, scene::RegionMode::Strip);
  EXPECT_EQ(p.region.curve.size(), 3u);
  EXPECT_NEAR(p.region.width, 0.05 * s.ctx->modelDiagonal(), 1e-12) << "an unset width: 5% of the model";
  EXPECT_EQ(*p.anchor.surface, *p.region.curve.front().surface) << "the curve is looked up at its first point";
  // A pattern that is not drawn says so and starts nothing.
  s.ctx->choosePattern("eye1");
  stroke.start(*s.ctx);
  EXPECT_FALSE(stroke.active());
  EXPECT_NE(s.session->message().find("'eye1' is not drawn"), std::string::npos) << s.session->message();
}

TEST(ViewerTools, AFreehandLineStraightOnTheScreenKeepsThePointsWhereItBendsInDepth) {
  // A meridian over a sphere seen from +z: straight on the screen, a half circle in depth.
  const surface::Mesh sphere = surface::makeIcosphere(4);
  std::vector<Vec3> world;
  std::vector<Vec2> screen;
  for (int i = 0; i <= 60; ++i) {
    const double a = (-80 + 160.0 * i / 60) * M_PI / 180;
    world.push_back(surface::locateNear(sphere, 0, Vec3(std::sin(a), 0, std::cos(a)), 3).position);
    screen.push_back(Vec2(200 * world.back().x, 200 * world.back().y));
  }
  const std::vector<std::size_t> onScreen = app::simplifyPolyline(screen, 1.0, false);
  ASSERT_EQ(onScreen.size(), 2u) << "straight on the screen";
  const std::vector<std::size_t> kept = app::keepSurfaceShape(world, onScreen, 0.08, false);
  EXPECT_GT(kept.size(), 3u);
  EXPECT_LT(kept.size(), 20u) << "no more than the bend needs";
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), world.size() - 1);
  auto controls = [&](const std::vector<std::size_t>& idx) {
    std::vector<surface::SurfacePoint> c;
    for (std::size_t k : idx) c.push_back(surface::locateNear(sphere, 0, world[k], 3));
    return c;
  };
  // The surface curve through the screen's two points cuts through the sphere; through the
  // points kept it stays on it.
  try {
    (void)surface::sampleSurfaceCurve(sphere, controls(onScreen), false);
    ADD_FAILURE() << "the chord between the ends should leave the surface";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("leaves the surface"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)surface::sampleSurfaceCurve(sphere, controls(kept), false));
  // A path straight in 3D as well keeps only its ends; a closed one also checks its closing chord.
  std::vector<Vec3> flat;
  for (int i = 0; i <= 10; ++i) flat.push_back(Vec3(0.1 * i, 0, 0));
  EXPECT_EQ(app::keepSurfaceShape(flat, {0, 10}, 0.08, false), (std::vector<std::size_t>{0, 10}));
  std::vector<Vec3> loop;
  for (int i = 0; i < 40; ++i) loop.push_back(Vec3(std::cos(i * M_PI / 20), std::sin(i * M_PI / 20), 0));
  const std::vector<std::size_t> ring = app::keepSurfaceShape(loop, {0, 20}, 0.08, true);
  EXPECT_GT(ring.size(), 6u);
  EXPECT_TRUE(std::any_of(ring.begin(), ring.end(), [](std::size_t k) { return k > 20; })) << "the closing half too";
}

TEST(ViewerTools, AFreehandPathThatJumpsOntoAPartBehindIsFound) {
  // Along a shoulder, over its edge as seen, onto the flank behind: one step ten times the others.
  std::vector<Vec3> path;
  for (int i = 0; i < 15; ++i) path.push_back(Vec3(0.01 * i, 0, 0));
  for (int i = 0; i < 5; ++i) path.push_back(Vec3(0.3 + 0.01 * i, 0, -0.4));
  const auto jump = app::depthJump(path, 0.02);
  ASSERT_TRUE(jump.has_value());
  EXPECT_EQ(*jump, 14u);
  EXPECT_FALSE(app::depthJump(path, 1.0).has_value()) << "a step under the least jump is no jump";
  path.resize(15);
  EXPECT_FALSE(app::depthJump(path, 0.02).has_value()) << "a path that runs on";
  // Steps that vary as a hand's speed does are no jump.
  std::vector<Vec3> uneven;
  double x = 0;
  for (int i = 0; i < 30; ++i) uneven.push_back(Vec3(x += 0.01 * (1 + i % 4), 0, 0));
  EXPECT_FALSE(app::depthJump(uneven, 0.02).has_value());
}

TEST(ViewerTools, DeleteMirrorAndUndoActOnTheSelection) {
  Sheet s;
  app::EditContext& ctx = *s.ctx;
  app::removeSelected(ctx);
  EXPECT_EQ(s.session->message(), "select a placement first (click on it)");
  s.click(s.pixelOf(Vec3(0.5, 0.5, 0)));
  app::toggleMirror(ctx);
  ASSERT_TRUE(s.session->doc().placements[0].mirror.has_value());
  EXPECT_EQ(s.session->message().rfind("mirrored placement 0 (circular)", 0), 0u) << s.session->message();
  app::toggleMirror(ctx);
  EXPECT_FALSE(s.session->doc().placements[0].mirror.has_value());
  ctx.selected.reset();
  app::toggleMirror(ctx);  // nothing selected: the next placement is mirrored
  EXPECT_TRUE(ctx.next.mirror.has_value());
  EXPECT_FALSE(s.session->doc().placements[0].mirror.has_value());
  ctx.selected = 0;
  app::removeSelected(ctx);
  EXPECT_TRUE(s.session->doc().placements.empty());
  EXPECT_FALSE(ctx.selected.has_value());
  app::undo(ctx);
  EXPECT_EQ(s.session->doc().placements.size(), 1u);
  app::redo(ctx);
  app::redo(ctx);
  EXPECT_EQ(s.session->message(), "nothing to redo");
}

// A drawn region's pixel seed is a pixel of the region's own camera (RegionSpec::camera), as
// `jianzhi apply` reads it (render/anchor_resolver.h), not of the scene camera: the viewer's
// session asks its resolver at that camera and cuts where that camera sees the pixel.
TEST(ViewerTools, ARegionsOwnCameraHoldsItsPixelSeed) {
  surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
  scene::Scene doc;
  doc.camera = Camera::framing(grid.bounds(), {0, 0, 1}, kW, kH);
  // The region's camera looks at (1, 0.5) on the sheet: its centre pixel is there.
  Camera own = doc.camera;
  own.eye += Vec3(1, 0.5, 0);
  own.target += Vec3(1, 0.5, 0);
  const Vec3 seedPoint(1, 0.5, 0);
  auto onSheet = [&](const surface::Mesh& m, const Vec3& p) {
    surface::FaceId best = 0;
    Vec3 bestBary(1.0 / 3);
    double bestD = 1e300;
    for (std::size_t f = 0; f < m.faceCount(); ++f) {
      const auto q = m.facePositions(surface::FaceId(f));
      Vec3 bary;
      const double d = glm::length(p - surface::closestPointOnTriangle(p, q[0], q[1], q[2], &bary));
      if (d < bestD) bestD = d, best = surface::FaceId(f), bestBary = bary;
    }
    return scene::SurfaceAnchor{best, bestBary};
  };
  std::vector<Camera> asked;
  auto resolver = [&](const surface::Mesh& m, const Camera& cam, const scene::PixelAnchor& px)
      -> std::optional<scene::SurfaceAnchor> {
    asked.push_back(cam);
    const Ray r = cam.rayThroughPixel(std::floor(px.x), std::floor(px.y));
    const double t = -r.origin.z / r.direction.z;
    return onSheet(m, r.origin + t * r.direction);
  };
  scene::Placement p;
  p.pattern = "circle";
  p.scale = 0.15;
  p.region.mode = scene::RegionMode::Boundary;
  p.region.camera = own;
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * M_PI * k / 8;
    p.region.boundary.push_back({std::nullopt, onSheet(grid, seedPoint + 0.45 * Vec3(std::cos(a), std::sin(a), 0))});
  }
  p.anchor.pixel = scene::PixelAnchor{kW / 2.0, kH / 2.0};
  doc.placements = {p};
  auto strokes = [](const surface::Mesh& m, scene::Scene& s) { render::resolveStrokes(nullptr, m, s); };
  app::EditSession session(doc, std::move(grid), resolver, strokes);
  ASSERT_EQ(session.states().size(), 1u);
  EXPECT_TRUE(session.states()[0].cut) << session.states()[0].message;
  ASSERT_FALSE(asked.empty());
  for (const Camera& c : asked) EXPECT_EQ(c.eye, own.eye) << "the seed was resolved at another camera";
  const scene::SurfaceAnchor a = session.anchorOf(0);
  ASSERT_GE(a.face, 0);
  EXPECT_LT(glm::length(app::anchorPoint(session.base(), a) - seedPoint), 0.05);
}
