// Track evaluation (animate/interpolate.h, animate/evaluate.h): keys hit exactly, step / linear /
// smooth between keys, clamping outside the key range, no overshoot of scalar parameters,
// moving anchors stay on the surface, hidden placements leave the document.
#include <gtest/gtest.h>

#include <cmath>

#include "animate/evaluate.h"
#include "animate/interpolate.h"
#include "animate/surface_point.h"
#include "core/error.h"
#include "surface/primitives.h"
#include "surface/triangle_geometry.h"

using namespace jz;
using scene::Interpolation;

namespace {

scene::Track scalarTrack(Interpolation mode, std::vector<std::pair<double, double>> keys,
                         scene::TrackKind kind = scene::TrackKind::Scale) {
  scene::Track t;
  t.kind = kind;
  t.placement = 0;
  t.interpolation = mode;
  for (auto [time, v] : keys) {
    scene::TrackKey k;
    k.t = time;
    k.value = Vec3(v, 0, 0);
    t.keys.push_back(k);
  }
  return t;
}

scene::Scene oneFlower() {
  scene::Scene s;
  s.meshPath = "x.obj";
  scene::Placement p;
  p.pattern = "flower";
  p.anchor.surface = scene::SurfaceAnchor{0, Vec3(1.0 / 3)};
  s.placements.push_back(p);
  return s;
}

}  // namespace

TEST(AnimTracks, KeysAreHitExactlyInEveryMode) {
  const std::vector<std::pair<double, double>> keys = {{0, 0.1}, {0.7, 0.35}, {1.3, 0.2}, {2.9, 0.8}};
  for (auto mode : {Interpolation::Step, Interpolation::Linear, Interpolation::Smooth}) {
    const scene::Track tr = scalarTrack(mode, keys);
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const animate::Sample s = animate::sampleTrack(tr, keys[k].first);
      EXPECT_EQ(s.value.x, keys[k].second) << "mode " << int(mode) << " key " << k;
      EXPECT_EQ(s.exactKey, int(k));
    }
  }
}

TEST(AnimTracks, StepHoldsTheLastKey) {
  const scene::Track tr = scalarTrack(Interpolation::Step, {{0, 1}, {1, 2}, {2, 5}});
  EXPECT_EQ(animate::sampleTrack(tr, 0.999).value.x, 1);
  EXPECT_EQ(animate::sampleTrack(tr, 1.5).value.x, 2);
  EXPECT_EQ(animate::sampleTrack(tr, std::nextafter(2.0, 0.0)).value.x, 2);
}

TEST(AnimTracks, LinearIsStraightBetweenKeys) {
  const scene::Track tr = scalarTrack(Interpolation::Linear, {{1, 2}, {3, 6}, {4, 0}});
  for (double t = 1; t <= 3; t += 0.125) EXPECT_NEAR(animate::sampleTrack(tr, t).value.x, 2 + 2 * (t - 1), 1e-12);
  EXPECT_NEAR(animate::sampleTrack(tr, 3.25).value.x, 4.5, 1e-12);
  EXPECT_EQ(animate::sampleTrack(tr, 2).exactKey, -1);
}

TEST(AnimTracks, ClampedOutsideTheKeyRange) {
  for (auto mode : {Interpolation::Step, Interpolation::Linear, Interpolation::Smooth}) {
    const scene::Track tr = scalarTrack(mode, {{1, 2}, {3, 6}});
    EXPECT_EQ(animate::sampleTrack(tr, -5).value.x, 2);
    EXPECT_EQ(animate::sampleTrack(tr, 0.5).value.x, 2);
    EXPECT_EQ(animate::sampleTrack(tr, 3.5).value.x, 6);
    EXPECT_EQ(animate::sampleTrack(tr, 1e9).value.x, 6);
  }
  const scene::Track single = scalarTrack(Interpolation::Smooth, {{2, 7}});
  EXPECT_EQ(animate::sampleTrack(single, 0).value.x, 7);
  EXPECT_EQ(animate::sampleTrack(single, 9).value.x, 7);
}

TEST(AnimTracks, SmoothTwoKeysIsSmoothstep) {
  // Zero tangents at the end keys: the cubic Hermite of two keys is 3s^2 - 2s^3.
  const scene::Track tr = scalarTrack(Interpolation::Smooth, {{0, 1}, {2, 3}});
  for (double s = 0; s <= 1; s += 0.0625)
    EXPECT_NEAR(animate::sampleTrack(tr, 2 * s).value.x, 1 + 2 * (3 * s * s - 2 * s * s * s), 1e-12);
}

TEST(AnimTracks, SmoothIsCatmullRomInsideAndC1AtKeys) {
  // Vector tracks take the plain Catmull-Rom tangent (p[i+1] - p[i-1]) / (t[i+1] - t[i-1]).
  std::vector<double> t = {0, 1, 3};
  std::vector<Vec3> p = {Vec3(0), Vec3(1, 2, 0), Vec3(5, 0, 1)};
  const Vec3 m1 = (p[2] - p[0]) / 3.0;
  const double h = 1e-6;
  const Vec3 left = (animate::interpolateKeys(t, p, Interpolation::Smooth, 1.0, false).value -
                     animate::interpolateKeys(t, p, Interpolation::Smooth, 1.0 - h, false).value) / h;
  const Vec3 right = (animate::interpolateKeys(t, p, Interpolation::Smooth, 1.0 + h, false).value -
                      animate::interpolateKeys(t, p, Interpolation::Smooth, 1.0, false).value) / h;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(left[c], m1[c], 1e-4);
    EXPECT_NEAR(right[c], m1[c], 1e-4);
  }
  // Not linear between keys (it would be with a wrong basis).
  const Vec3 mid = animate::interpolateKeys(t, p, Interpolation::Smooth, 2.0, false).value;
  EXPECT_GT(glm::length(mid - 0.5 * (p[1] + p[2])), 0.05);
}

TEST(AnimTracks, SmoothScalarsNeverOvershootTheirKeys) {
  // Uneven steps: plain Catmull-Rom overshoots here; the Fritsch-Carlson limit must not.
  const std::vector<std::pair<double, double>> keys = {{0, 0.02}, {0.2, 1.9}, {0.3, 2.0}, {3, 2.0}, {3.1, 0.02}};
  const scene::Track tr = scalarTrack(Interpolation::Smooth, keys, scene::TrackKind::Param);
  std::vector<double> times;
  std::vector<Vec3> values;
  for (auto [a, b] : keys) {
    times.push_back(a);
    values.push_back(Vec3(b, 0, 0));
  }
  double rawMax = 0;
  for (double t = 0; t <= 3.1; t += 0.001) {
    const double v = animate::sampleTrack(tr, t).value.x;
    // Between keys k and k+1 the value stays within their interval.
    std::size_t k = 0;
    while (k + 2 < keys.size() && keys[k + 1].first <= t) ++k;
    const double lo = std::min(keys[k].second, keys[k + 1].second), hi = std::max(keys[k].second, keys[k + 1].second);
    EXPECT_GE(v, lo - 1e-12) << t;
    EXPECT_LE(v, hi + 1e-12) << t;
    rawMax = std::max(rawMax, animate::interpolateKeys(times, values, Interpolation::Smooth, t, false).value.x);
  }
  EXPECT_GT(rawMax, 2.0 + 1e-3);  // the unlimited curve does overshoot: the limit matters
}

TEST(AnimEvaluate, ParamsCameraAndVisibility) {
  scene::Scene s = oneFlower();
  s.placements.push_back(s.placements[0]);
  s.placements[1].pattern = "circular";
  scene::Track lp = scalarTrack(Interpolation::Linear, {{0, 0.1}, {2, 0.5}}, scene::TrackKind::Param);
  lp.param = "l_p";
  scene::Track vis = scalarTrack(Interpolation::Step, {{0, 1}, {1, 0}, {1.5, 1}}, scene::TrackKind::Visible);
  scene::Track fov = scalarTrack(Interpolation::Linear, {{0, 30}, {2, 50}}, scene::TrackKind::CameraFov);
  fov.placement = -1;
  scene::Track eye;
  eye.kind = scene::TrackKind::CameraEye;
  eye.keys = {{0, Vec3(0, 0, 3), {}}, {2, Vec3(3, 0, 0), {}}};
  s.animation.tracks = {lp, vis, fov, eye};
  const animate::Animator a(s);
  const animate::FrameState st = a.at(0.5);
  const scene::Scene& at = st.doc;
  EXPECT_TRUE(at.animation.empty());
  ASSERT_EQ(at.placements.size(), 2u);
  EXPECT_NEAR(at.placements[0].params.at("l_p"), 0.2, 1e-12);
  EXPECT_NEAR(st.view.fovYDeg, 35, 1e-12);
  EXPECT_NEAR(st.view.eye.x, 0.75, 1e-12);
  EXPECT_NEAR(st.view.eye.z, 2.25, 1e-12);
  // The document's own camera still orients the patterns.
  EXPECT_EQ(at.camera.eye, s.camera.eye);
  EXPECT_EQ(at.camera.fovYDeg, s.camera.fovYDeg);
  const animate::FrameState hidden = a.at(1.2);
  ASSERT_EQ(hidden.doc.placements.size(), 1u);
  EXPECT_EQ(hidden.doc.placements[0].pattern, "circular");
  ASSERT_EQ(hidden.sourcePlacement.size(), 1u);
  EXPECT_EQ(hidden.sourcePlacement[0], 1u);
  EXPECT_EQ(a.evaluate(1.5).placements.size(), 2u);
  // The static document is untouched.
  EXPECT_FALSE(a.document().animation.empty());
  EXPECT_EQ(a.document().placements[0].params.count("l_p"), 0u);
}

TEST(AnimEvaluate, CountsBetweenWholeKeysAreRoundedToWholeNumbers) {
  // The flower's petal count n from 5 to 8 over 3 s: the document of every frame holds a
  // whole count (the nearest, halves away from zero), as a scene file must; a length
  // parameter next to it is not rounded.
  scene::Scene s = oneFlower();
  scene::Track n = scalarTrack(Interpolation::Smooth, {{0, 5}, {3, 8}}, scene::TrackKind::Param);
  n.param = "n";
  scene::Track lp = scalarTrack(Interpolation::Linear, {{0, 0.1}, {3, 0.4}}, scene::TrackKind::Param);
  lp.param = "l_p";
  s.animation.tracks = {n, lp};
  const animate::Animator a(s);
  for (double t = 0; t <= 3.0; t += 0.05) {
    const double v = a.evaluate(t).placements[0].params.at("n");
    EXPECT_EQ(v, std::round(animate::sampleTrack(n, t).value.x)) << t;
    EXPECT_EQ(v, std::floor(v)) << t;
  }
  n.interpolation = Interpolation::Linear;
  s.animation.tracks = {n, lp};
  const animate::Animator lin(s);
  EXPECT_EQ(lin.evaluate(1.5).placements[0].params.at("n"), 7);  // 6.5: away from zero
  EXPECT_EQ(lin.evaluate(1.4).placements[0].params.at("n"), 6);  // 6.4
  EXPECT_NEAR(lin.evaluate(1.5).placements[0].params.at("l_p"), 0.25, 1e-12);
}

TEST(AnimEvaluate, DegenerateCameraIsAnError) {
  scene::Scene s = oneFlower();
  scene::Track eye;
  eye.kind = scene::TrackKind::CameraEye;
  eye.keys = {{0, Vec3(0, 0, 3), {}}, {2, Vec3(0, 0, -3), {}}};  // passes through the target
  s.animation.tracks = {eye};
  EXPECT_NO_THROW((void)animate::evaluate(s, 0.5));
  EXPECT_THROW((void)animate::evaluate(s, 1.0), Error);
}

TEST(AnimEvaluate, MovingAnchorStaysOnTheSurfaceAndHitsItsKeys) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::Scene s = oneFlower();
  scene::Track tr;
  tr.kind = scene::TrackKind::Anchor;
  tr.placement = 0;
  tr.interpolation = Interpolation::Smooth;
  // Keys on faces far apart on the sphere.
  for (int k = 0; k < 3; ++k) {
    scene::TrackKey key;
    key.t = k;
    key.anchor = {surface::FaceId(k * 1500), Vec3(0.2, 0.3, 0.5)};
    tr.keys.push_back(key);
  }
  s.animation.tracks = {tr};
  const animate::Animator a(s, &sphere);
  for (int k = 0; k < 3; ++k) {
    const auto an = *a.evaluate(k).placements[0].anchor.surface;
    EXPECT_EQ(an.face, tr.keys[std::size_t(k)].anchor.face);
    EXPECT_EQ(an.bary, tr.keys[std::size_t(k)].anchor.bary);
  }
  Vec3 previous = animate::anchorPoint(sphere, tr.keys[0].anchor);
  for (double t = 0.05; t < 2; t += 0.05) {
    const auto an = *a.evaluate(t).placements[0].anchor.surface;
    ASSERT_GE(an.face, 0);
    EXPECT_NEAR(an.bary.x + an.bary.y + an.bary.z, 1, 1e-9);
    EXPECT_GE(std::min({an.bary.x, an.bary.y, an.bary.z}), -1e-12);
    const Vec3 p = animate::anchorPoint(sphere, an);
    EXPECT_NEAR(glm::length(p), 1.0, 0.01) << t;  // on the (inscribed) sphere's surface
    EXPECT_LT(glm::length(p - previous), 0.3) << t;  // moves continuously
    previous = p;
  }
}

TEST(AnimEvaluate, ClosestSurfacePointIsTheGlobalOneNearby) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  const Vec3 q(0.3, 0.5, 0.9);
  // Brute force over every face.
  double best = 1e9;
  for (std::size_t f = 0; f < sphere.faceCount(); ++f) {
    const auto p = sphere.facePositions(surface::FaceId(f));
    best = std::min(best, surface::pointTriangleDistance(q, p[0], p[1], p[2]));
  }
  // Seed at the face nearest to the point's direction, radius generous.
  surface::FaceId seed = 0;
  double d = 1e9;
  for (std::size_t f = 0; f < sphere.faceCount(); ++f) {
    const auto p = sphere.facePositions(surface::FaceId(f));
    const double e = glm::length(glm::normalize(q) - (p[0] + p[1] + p[2]) / 3.0);
    if (e < d) {
      d = e;
      seed = surface::FaceId(f);
    }
  }
  const auto an = animate::closestSurfacePoint(sphere, q, {seed}, glm::length(q) - 0.9);
  const Vec3 p = animate::anchorPoint(sphere, an);
  EXPECT_NEAR(glm::length(q - p), best, 1e-12);
}

TEST(AnimEvaluate, TrackOutsideTheDocumentNamesItsKeyPath) {
  scene::Scene s = oneFlower();
  scene::Track tr = scalarTrack(Interpolation::Linear, {{0, 1}, {1, 2}});
  tr.placement = 3;
  s.animation.tracks = {tr};
  try {
    animate::Animator a(s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("animation.tracks[0].target"), std::string::npos) << e.what();
  }
  const surface::Mesh grid = surface::makeGrid(2, 1);
  scene::Track an;
  an.kind = scene::TrackKind::Anchor;
  an.placement = 0;
  an.keys = {{0, Vec3(0), {0, Vec3(1.0 / 3)}}, {1, Vec3(0), {99, Vec3(1.0 / 3)}}};
  s.animation.tracks = {an};
  try {
    animate::Animator a(s, &grid);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("animation.tracks[0].keys[1].face"), std::string::npos) << e.what();
  }
}

TEST(AnimEvaluate, FrameTimes) {
  const auto t = animate::frameTimes(0, 5, 24);
  ASSERT_EQ(t.size(), 121u);
  EXPECT_EQ(t.front(), 0);
  EXPECT_NEAR(t.back(), 5, 1e-12);
  EXPECT_NEAR(t[1], 1.0 / 24, 1e-15);
  EXPECT_EQ(animate::frameTimes(1, 1, 30).size(), 1u);
  EXPECT_EQ(animate::frameTimes(0, 0.1, 30).size(), 4u);  // 0, 1/30, 2/30, 3/30 (= 0.1)
  EXPECT_THROW((void)animate::frameTimes(0, 1, 0), Error);
  EXPECT_THROW((void)animate::frameTimes(2, 1, 24), Error);
}

TEST(AnimEvaluate, SameCutSeesPlacementChangesOnly) {
  scene::Scene s = oneFlower();
  scene::Track eye;
  eye.kind = scene::TrackKind::CameraEye;
  eye.keys = {{0, Vec3(0, 0, 3), {}}, {2, Vec3(3, 0, 0), {}}};
  scene::Track lp = scalarTrack(Interpolation::Step, {{0, 0.1}, {1, 0.5}}, scene::TrackKind::Param);
  lp.param = "l_p";
  s.animation.tracks = {eye, lp};
  const animate::Animator a(s);
  EXPECT_TRUE(animate::sameCut(a.evaluate(0.2), a.evaluate(0.9)));   // only the camera moved
  EXPECT_FALSE(animate::sameCut(a.evaluate(0.9), a.evaluate(1.0)));  // l_p stepped
  scene::Scene moved = a.evaluate(1.0);
  moved.placements[0].anchor.surface->bary.x += 1e-9;
  EXPECT_FALSE(animate::sameCut(moved, a.evaluate(1.0)));
  moved = a.evaluate(1.0);
  moved.camera.up = Vec3(1, 0, 0);  // turns the patterns
  EXPECT_FALSE(animate::sameCut(moved, a.evaluate(1.0)));
}
