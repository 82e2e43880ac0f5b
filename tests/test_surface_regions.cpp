// Regions of §4.2 and geodesic distance: strokes on the surface, strips of constant
// width, the flood fill inside a drawn boundary, geodesic vs Euclidean growth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_set>

#include "core/error.h"
#include "surface/boundary_region.h"
#include "surface/geodesic_distance.h"
#include "surface/primitives.h"
#include "surface/segment_triangle_distance.h"
#include "surface/strip_region.h"
#include "surface/surface_curve.h"
#include "surface/triangle_geometry.h"

using namespace jz;
using surface::FaceId;

namespace {

// The surface point of mesh nearest to p (brute force: tests only).
surface::SurfacePoint nearest(const surface::Mesh& m, const Vec3& p) {
  surface::SurfacePoint best;
  double bd = 1e300;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const auto q = m.facePositions(FaceId(f));
    Vec3 bary;
    const Vec3 c = surface::closestPointOnTriangle(p, q[0], q[1], q[2], &bary);
    if (glm::length(c - p) < bd) bd = glm::length(c - p), best = {FaceId(f), bary, c};
  }
  return best;
}

Vec3 onSphere(double lat, double lon) {
  return {std::cos(lat) * std::cos(lon), std::sin(lat), std::cos(lat) * std::sin(lon)};
}

// A hairpin: a strip of width W folded into a U, two flat arms of length L a gap g apart,
// joined by a half cylinder. Arm A at z = 0, arm B at z = g; far apart along the surface,
// close in space (two fingers, two legs).
surface::Mesh makeHairpin(double L, double W, double g, int nu, int nv) {
  std::vector<Vec3> pos;
  std::vector<std::array<int, 3>> tris;
  const double bend = kPi * g / 2;  // half circle of radius g/2
  const double total = 2 * L + bend;
  for (int i = 0; i <= nu; ++i) {
    const double s = total * i / nu;
    Vec3 c;
    if (s <= L) {
      c = {s, 0, 0};
    } else if (s <= L + bend) {
      const double a = (s - L) / (g / 2);
      c = {L + (g / 2) * std::sin(a), 0, g / 2 - (g / 2) * std::cos(a)};
    } else {
      c = {L - (s - L - bend), 0, g};
    }
    for (int j = 0; j <= nv; ++j) pos.push_back(c + Vec3(0, W * j / nv, 0));
  }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * (nv + 1) + j, b = a + nv + 1;
      tris.push_back({a, b, b + 1});
      tris.push_back({a, b + 1, a + 1});
    }
  return surface::Mesh::fromTriangles(pos, tris);
}


}  // namespace

TEST(SurfaceCurve, SamplesLieOnTheSurfaceAndChainThroughAdjacentFaces) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  std::vector<surface::SurfacePoint> ctrl;
  for (double lon : {0.0, 0.4, 0.9, 1.3}) ctrl.push_back(nearest(sphere, onSphere(0.2 * std::sin(3 * lon), lon)));
  const surface::SurfaceCurve c = surface::sampleSurfaceCurve(sphere, ctrl, false);
  ASSERT_GT(c.samples.size(), 20u);
  EXPECT_EQ(c.samples.front().face, ctrl.front().face);
  EXPECT_EQ(c.samples.back().face, ctrl.back().face);
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const auto& s = c.samples[i];
    const auto p = sphere.facePositions(s.face);
    EXPECT_NEAR(glm::length(s.position - (s.bary.x * p[0] + s.bary.y * p[1] + s.bary.z * p[2])), 0, 1e-12);
    if (i == 0) continue;
    const FaceId a = c.samples[i - 1].face, b = s.face;
    // Same face, faces sharing an edge, or (where the curve runs exactly through a vertex)
    // faces sharing the vertex a sample lies on.
    bool atSharedVertex = false;
    for (const auto* q : {&c.samples[i - 1], &s}) {
      const auto vq = sphere.faceVertices(q->face);
      for (int k = 0; k < 3; ++k)
        if (q->bary[k] > 1 - 1e-9)
          for (surface::VertexId w : sphere.faceVertices(q == &s ? a : b)) atSharedVertex |= (w == vq[k]);
    }
    EXPECT_TRUE(a == b || surface::sharedEdge(sphere, a, b)[0] != surface::kInvalid || atSharedVertex)
        << "samples " << i - 1 << " and " << i << " in faces " << a << ", " << b;
  }
  // The spline interpolates: its length is at least the chord polyline's.
  double chord = 0;
  for (std::size_t i = 1; i < ctrl.size(); ++i) chord += glm::length(ctrl[i].position - ctrl[i - 1].position);
  EXPECT_GE(c.length(), chord * 0.999);
}

TEST(SurfaceCurve, CurveThatLeavesTheSurfaceNamesItsPoints) {
  // Points on the two arms of a hairpin: the spline between them runs through the air.
  const surface::Mesh pin = makeHairpin(1.0, 0.4, 0.1, 120, 12);
  const std::vector<surface::SurfacePoint> ctrl{nearest(pin, {0.2, 0.2, 0}), nearest(pin, {0.5, 0.2, 0}),
                                                nearest(pin, {0.5, 0.2, 0.1})};
  try {
    (void)surface::sampleSurfaceCurve(pin, ctrl, false);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("between points 1 and 2"), std::string::npos) << e.what();
  }
}

TEST(StripRegion, HoldsEveryFaceWithinHalfWidthAndNothingBeyond) {
  const surface::Mesh sphere = surface::makeIcosphere(5);
  const double longest = sphere.longestEdge();
  std::vector<surface::SurfacePoint> ctrl;
  for (double lon : {-0.6, -0.1, 0.3, 0.8}) ctrl.push_back(nearest(sphere, onSphere(0.3 * std::cos(2 * lon), lon)));
  const surface::SurfaceCurve curve = surface::sampleSurfaceCurve(sphere, ctrl, false);
  const std::vector<Vec3> pts = surface::curvePositions(curve);
  for (double w : {0.08, 0.3}) {
    const surface::StripRegion strip =
        surface::growStripRegion(sphere, curve, w, surface::RegionDistance::Euclidean);
    const std::unordered_set<FaceId> in(strip.region.faces.begin(), strip.region.faces.end());
    EXPECT_EQ(in.size(), strip.region.faces.size());
    // Centres every w/2 of arc length.
    for (std::size_t i = 1; i < strip.centres.size(); ++i)
      EXPECT_LE(curve.arcLength[strip.centres[i]] - curve.arcLength[strip.centres[i - 1]], 0.5 * w + 0.02);
    std::size_t within = 0;
    for (std::size_t f = 0; f < sphere.faceCount(); ++f) {
      const auto p = sphere.facePositions(FaceId(f));
      double d = 1e300;
      for (std::size_t s = 0; s + 1 < pts.size(); ++s)
        d = std::min(d, surface::segmentTriangleDistance(pts[s], pts[s + 1], p[0], p[1], p[2]));
      if (d < 0.5 * w) {
        ++within;
        EXPECT_TRUE(in.count(FaceId(f))) << "face " << f << " at " << d << " from the curve, w = " << w;
      }
      if (in.count(FaceId(f))) {
        EXPECT_LE(d, 0.5 * w + longest);
      }
    }
    EXPECT_GT(within, 50u);
    // Geodesic strip: on a sphere, near the curve, geodesic and Euclidean distances agree to
    // second order, so the two strips differ only at their rims.
    const surface::StripRegion geo =
        surface::growStripRegion(sphere, curve, w, surface::RegionDistance::Geodesic);
    std::size_t common = 0;
    for (FaceId f : geo.region.faces) common += in.count(f);
    EXPECT_GT(double(common), 0.9 * double(in.size()));
    EXPECT_LT(double(geo.region.faces.size()), 1.1 * double(in.size()));
  }
}

TEST(GeodesicDistance, SphereWithinOnePercentOfGreatCircle) {
  const surface::Mesh sphere = surface::makeIcosphere(6);  // 82k faces
  const surface::SurfacePoint src = nearest(sphere, onSphere(0.3, 0.2));
  const Vec3 c = glm::normalize(src.position);
  const surface::LocalGeodesic geo(sphere, {src}, 1.2);
  EXPECT_LT(geo.patchFaces(), sphere.faceCount());  // local: not the whole sphere
  double worst = 0;
  std::size_t checked = 0;
  for (std::size_t v = 0; v < sphere.vertexCount(); ++v) {
    const Vec3 p = sphere.position(int(v));
    const double gc = std::acos(std::clamp(glm::dot(glm::normalize(p), c), -1.0, 1.0));
    if (gc < 0.2 || gc > 1.0) continue;
    const double d = geo.vertexDistance(int(v));
    ASSERT_TRUE(std::isfinite(d)) << "vertex at " << gc << " outside the patch";
    worst = std::max(worst, std::abs(d - gc) / gc);
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, 0.01) << "worst relative error";
}

TEST(GeodesicDistance, PatchVerticesAreTheFiniteOnesAndRebuildsRepeatTheBits) {
  // The patch's vertex map and face marks are reused between patches (surface/id_marks.h): a
  // patch built after another from elsewhere must hold the same vertices and the same
  // distances, bit for bit, as the first one from the same source.
  const surface::Mesh sphere = surface::makeIcosphere(4);  // 5k faces
  const surface::SurfacePoint src = nearest(sphere, onSphere(0.3, 0.2));
  const surface::SurfacePoint other = nearest(sphere, onSphere(-0.6, 2.0));
  const double radius = 0.5;
  const double h = std::sqrt(16.0 * kPi / (std::sqrt(3.0) * double(sphere.faceCount())));  // mean edge
  const surface::LocalGeodesic first(sphere, {src}, radius);
  const surface::LocalGeodesic elsewhere(sphere, {other}, radius);
  const surface::LocalGeodesic again(sphere, {src}, radius);
  std::size_t finite = 0;
  for (std::size_t v = 0; v < sphere.vertexCount(); ++v) {
    const double d = first.vertexDistance(int(v));
    finite += std::isfinite(d);
    const double e = glm::length(sphere.position(int(v)) - src.position);
    if (e < radius) {
      EXPECT_TRUE(std::isfinite(d)) << "vertex " << v << " within the radius";
    }
    if (e > 2 * radius) {
      EXPECT_FALSE(std::isfinite(d)) << "vertex " << v << " beyond the patch";
    }
    if (std::isfinite(d)) {
      EXPECT_GE(d, e - 2 * h) << "geodesic more than two edges below Euclidean at vertex " << v;
    }
    const double a = again.vertexDistance(int(v));
    EXPECT_TRUE(a == d || (std::isinf(a) && std::isinf(d))) << "vertex " << v << ": " << a << " vs " << d;
  }
  EXPECT_EQ(finite, first.patchVertices());
  EXPECT_EQ(again.patchFaces(), first.patchFaces());
  EXPECT_LT(first.patchFaces(), sphere.faceCount());
  EXPECT_EQ(first.faceDistance(src.face), 0.0);
  EXPECT_TRUE(std::isinf(first.faceDistance(other.face)));
}

TEST(GeodesicDistance, EuclideanGrowthLeaksAcrossAGapGeodesicDoesNot) {
  // Anchor on arm A 0.2 before the bend: the Euclidean ball of radius 0.3 holds the bend and
  // grows over it onto arm B, 0.1 away in space but more than 0.35 along the surface.
  const double g = 0.1;
  const surface::Mesh pin = makeHairpin(1.0, 0.4, g, 160, 16);
  const surface::SurfacePoint a = nearest(pin, {0.8, 0.2, 0});
  const double radius = 0.3;
  auto onArmB = [&](FaceId f) {
    for (const Vec3& p : pin.facePositions(f))
      if (p.z < g * 0.99 || p.x > 0.99) return false;
    return true;
  };
  std::size_t leakedE = 0, leakedG = 0;
  const surface::Region e =
      surface::growRegionByDistance(pin, a, radius, surface::RegionDistance::Euclidean);
  for (FaceId f : e.faces) leakedE += onArmB(f);
  const surface::Region geo =
      surface::growRegionByDistance(pin, a, radius, surface::RegionDistance::Geodesic);
  for (FaceId f : geo.faces) leakedG += onArmB(f);
  EXPECT_GT(leakedE, 50u) << "the Euclidean ball takes in the other arm";
  EXPECT_EQ(leakedG, 0u) << "the geodesic region stays on its arm";
  // And the geodesic region still holds the disk of radius 0.9 r on its own arm.
  const std::unordered_set<FaceId> in(geo.faces.begin(), geo.faces.end());
  for (std::size_t f = 0; f < pin.faceCount(); ++f) {
    const auto p = pin.facePositions(FaceId(f));
    if (onArmB(FaceId(f)) || p[0].z > 1e-9 || p[1].z > 1e-9 || p[2].z > 1e-9) continue;
    if (surface::pointTriangleDistance(a.position, p[0], p[1], p[2]) < 0.9 * radius) {
      EXPECT_TRUE(in.count(FaceId(f))) << "face " << f;
    }
  }
}

namespace {

// The fill never crosses the boundary: seen from a plane the curve is a simple closed polygon;
// no region face lies outside it by more than the longest edge, and every face inside it by
// more than the longest edge is in the region. project maps 3D to that plane.
template <class Project>
void expectFillRespectsBoundary(const surface::Mesh& m, const surface::SurfaceCurve& c,
                                const surface::Region& r, Project project) {
  std::vector<Vec2> poly;
  for (const auto& s : c.samples) poly.push_back(project(s.position));
  const double slack = m.longestEdge();
  auto signedDistance = [&](const Vec2& p) {  // > 0 inside
    bool inside = false;
    double d = 1e300;
    for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
      const Vec2 &a = poly[i], &b = poly[(i + 1) % n];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
      const Vec2 ab = b - a;
      const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
      d = std::min(d, glm::length(p - (a + t * ab)));
    }
    return inside ? d : -d;
  };
  const std::unordered_set<FaceId> in(r.faces.begin(), r.faces.end());
  std::size_t inside = 0;
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const auto p = m.facePositions(FaceId(f));
    double lo = 1e300, hi = -1e300;
    bool visible = true;
    for (const Vec3& q : p) {
      const double d = signedDistance(project(q));
      lo = std::min(lo, d), hi = std::max(hi, d);
      visible &= !std::isnan(project(q).x);
    }
    if (!visible) {
      EXPECT_FALSE(in.count(FaceId(f))) << "face " << f << " on the far side of the model";
      continue;
    }
    if (hi < -slack) {
      EXPECT_FALSE(in.count(FaceId(f))) << "face " << f << " outside the boundary by " << -hi;
    }
    if (lo > slack) {
      ++inside;
      EXPECT_TRUE(in.count(FaceId(f))) << "face " << f << " inside the boundary by " << lo;
    }
  }
  EXPECT_GT(inside, 50u);
  EXPECT_GT(surface::boundaryEdges(m, c).size(), 10u);
  EXPECT_TRUE(surface::regionTopology(m, r).isDisk());
}

}  // namespace

TEST(BoundaryRegion, FloodFillStaysInsideOnAClosedMesh) {
  const surface::Mesh sphere = surface::makeIcosphere(5);
  // A wobbly loop round the north pole at latitude ~ 0.9.
  std::vector<surface::SurfacePoint> ctrl;
  for (int i = 0; i < 7; ++i) {
    const double lon = 2 * kPi * i / 7;
    ctrl.push_back(nearest(sphere, onSphere(0.9 + 0.1 * std::sin(2 * lon), lon)));
  }
  const surface::SurfaceCurve c = surface::sampleSurfaceCurve(sphere, ctrl, true);
  const surface::SurfacePoint seed = nearest(sphere, {0, 1, 0});
  const surface::BoundaryRegion r = surface::fillInsideBoundary(sphere, c, seed.face);
  EXPECT_EQ(r.region.faces.front(), seed.face);
  // Seen from above the north pole (the southern half is never inside).
  expectFillRespectsBoundary(sphere, c, r.region, [](const Vec3& p) {
    return p.y > 0 ? Vec2(p.x, p.z) : Vec2(std::nan(""), 0);
  });
  // Area close to the cap's: 2 pi (1 - sin 0.9) ~ 1.36, give or take a ring of faces.
  double area = 0;
  for (FaceId f : r.region.faces) area += sphere.faceArea(f);
  EXPECT_NEAR(area, 2 * kPi * (1 - std::sin(0.9)), 0.2);
  // A seed on the other side of the loop: its side is the larger one.
  try {
    (void)surface::fillInsideBoundary(sphere, c, nearest(sphere, {0, -1, 0}).face);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
  }
}

TEST(BoundaryRegion, FloodFillStaysInsideOnAnOpenMesh) {
  const surface::Mesh grid = surface::makeGrid(60, 2.0, 0.3);
  std::vector<surface::SurfacePoint> ctrl;
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * kPi * i / 6;
    ctrl.push_back(nearest(grid, {0.6 * std::cos(a) + 0.1 * std::cos(3 * a), 0.5 * std::sin(a), 0}));
  }
  const surface::SurfaceCurve c = surface::sampleSurfaceCurve(grid, ctrl, true);
  const surface::BoundaryRegion r = surface::fillInsideBoundary(grid, c, nearest(grid, {0.05, 0, 0}).face);
  expectFillRespectsBoundary(grid, c, r.region, [](const Vec3& p) { return Vec2(p.x, p.y); });
  for (FaceId f : r.region.faces)
    for (const Vec3& p : grid.facePositions(f)) EXPECT_LT(glm::length(p), 0.85);
  // Seed outside: its side reaches the sheet's border and is the larger one.
  EXPECT_THROW((void)surface::fillInsideBoundary(grid, c, nearest(grid, {0.9, 0.9, 0}).face), Error);
}

TEST(BoundaryRegion, BoundaryThatCrossesItselfIsRefused) {
  const surface::Mesh grid = surface::makeGrid(60, 2.0, 0.3);
  // A figure eight.
  std::vector<surface::SurfacePoint> ctrl;
  for (int i = 0; i < 8; ++i) {
    const double t = 2 * kPi * i / 8;
    ctrl.push_back(nearest(grid, {0.7 * std::sin(t), 0.4 * std::sin(2 * t), 0}));
  }
  const surface::SurfaceCurve c = surface::sampleSurfaceCurve(grid, ctrl, true);
  try {
    (void)surface::fillInsideBoundary(grid, c, nearest(grid, {0.35, 0.1, 0}).face);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("crosses itself"), std::string::npos) << e.what();
  }
}

TEST(BoundaryRegion, LoopAroundATorusTubeDoesNotEncloseTheSeed) {
  // A loop round the tube does not separate the torus: the fill reaches both sides.
  const surface::Mesh torus = surface::makeTorus(1.0, 0.35, 64, 24);
  std::vector<surface::SurfacePoint> ctrl;
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * kPi * i / 6;
    ctrl.push_back(nearest(torus, {1.0 + 0.35 * std::cos(a), 0.0, 0.35 * std::sin(a)}));
  }
  const surface::SurfaceCurve c = surface::sampleSurfaceCurve(torus, ctrl, true);
  try {
    (void)surface::fillInsideBoundary(torus, c, nearest(torus, {-1.35, 0, 0}).face);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not close around the seed"), std::string::npos) << e.what();
  }
}

TEST(SurfaceCurve, LocatePolylineFindsSamplesAgainAndRefusesHoles) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  std::vector<surface::SurfacePoint> ctrl{nearest(sphere, onSphere(0, 0)), nearest(sphere, onSphere(0.3, 0.5))};
  const surface::SurfaceCurve c = surface::sampleSurfaceCurve(sphere, ctrl, false);
  std::vector<FaceId> visited;
  const surface::SurfaceCurve again =
      surface::locatePolyline(sphere, ctrl[0].face, surface::curvePositions(c), false, 1e-9, &visited);
  // Every sample found again, in order (the chain may gain located midpoints between them).
  std::size_t j = 0;
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    while (j < again.samples.size() && glm::length(again.samples[j].position - c.samples[i].position) > 1e-9) ++j;
    EXPECT_LT(j, again.samples.size()) << "sample " << i << " not found again";
  }
  EXPECT_LT(visited.size(), sphere.faceCount());  // local
  std::vector<Vec3> off = surface::curvePositions(c);
  off[3] *= 1.05;  // not on the surface
  EXPECT_THROW((void)surface::locatePolyline(sphere, ctrl[0].face, off, false, 1e-9), Error);
}
