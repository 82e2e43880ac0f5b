// A mirror partner is the mirror image of its original's laid-out pattern (scene/mirror_layout.h):
// on a sheet whose shape is symmetric about x = 0 but whose triangulation is not (the right
// half's vertices are moved within the surface), a partner laid out again in its own region
// would fill a differently shaped region (other faces along its border) and chart it a little
// differently; the mirror image has the same holes at the mirrored places, for a filled
// boundary region, a strip of crescent-bars and a circle pattern. The engine re-cuts the
// partner when its original is re-cut, and agrees with a from-scratch run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "cow_strokes.h"
#include "uneven_sheet.h"
#include "mesh_checks.h"
#include "scene/curve_resolution.h"
#include "scene/engine.h"
#include "scene/mirror.h"
#include "scene/recompute.h"
#include "surface/boundary_edges.h"

using namespace jz;

namespace {

using test::filledRegion;
using test::height;
using test::kH;
using test::kM;
using test::onSheet;
using test::planeX;
using test::unevenSheet;

struct Hole {
  Vec3 centre{0};  // of its rim, by length
  double length = 0;
};

// The holes of a cut sheet: its rims (boundary loops) away from the sheet's border.
std::vector<Hole> holes(const surface::Mesh& cut) {
  const TriangleSoup soup = cut.toSoup();
  const auto edges = surface::boundaryEdges(soup);
  std::vector<std::uint32_t> parent(soup.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& e : edges) parent[find(e.a)] = find(e.b);
  std::map<std::uint32_t, Hole> byRoot;
  std::map<std::uint32_t, bool> onBorder;
  for (const auto& e : edges) {
    const Vec3 a = soup.positions[e.a], b = soup.positions[e.b];
    const std::uint32_t r = find(e.a);
    Hole& h = byRoot[r];
    const double l = glm::length(b - a);
    h.centre += l * 0.5 * (a + b);
    h.length += l;
    if (std::abs(a.x) > 1 - 1e-9 || std::abs(a.y) > kM * kH - 1e-9) onBorder[r] = true;
  }
  std::vector<Hole> out;
  for (auto& [r, h] : byRoot)
    if (!onBorder[r]) {
      h.centre /= h.length;
      out.push_back(h);
    }
  return out;
}

// Largest distance from a reflected hole left of the plane to the nearest hole right of it
// (centres, and rim lengths relative to the hole's), both ways.
struct Mismatch {
  std::size_t left = 0, right = 0;
  double centre = 0, length = 0;
};
Mismatch mismatch(const std::vector<Hole>& hs) {
  std::vector<Hole> l, r;
  for (const Hole& h : hs) (h.centre.x < 0 ? l : r).push_back(h);
  Mismatch m{l.size(), r.size(), 0, 0};
  auto oneWay = [&](const std::vector<Hole>& from, const std::vector<Hole>& to) {
    for (const Hole& h : from) {
      const Vec3 q{-h.centre.x, h.centre.y, h.centre.z};
      const Hole* best = nullptr;
      double d = 1e300;
      for (const Hole& t : to)
        if (glm::length(t.centre - q) < d) d = glm::length(t.centre - q), best = &t;
      m.centre = std::max(m.centre, d);
      if (best) m.length = std::max(m.length, std::abs(best->length - h.length) / h.length);
    }
  };
  oneWay(l, r);
  oneWay(r, l);
  return m;
}


scene::Placement crescentStrip(const surface::Mesh& m) {
  scene::Placement p;
  p.pattern = "crescent-bars";
  p.params = {{"count", 6}, {"d_s", 0.09}, {"l_s", 0.1}, {"l_w", 0.02}, {"camber", 0.3}};
  p.region.mode = scene::RegionMode::Strip;
  p.region.width = 0.16;
  p.region.curve = {onSheet(m, -0.85, -0.3), onSheet(m, -0.6, -0.2), onSheet(m, -0.3, -0.35)};
  p.anchor = p.region.curve.front();
  return p;
}

scene::Placement circlePattern(const surface::Mesh& m) {
  scene::Placement p;
  p.pattern = "eye1";
  p.params = {{"l_w", 0.13}, {"r_e", 0.12}};
  p.scale = 0.35;
  p.rotationDeg = 20;
  p.anchor = onSheet(m, -0.45, 0.05);
  return p;
}


struct Cut {
  scene::ExpandedScene x;
  std::vector<scene::PlacementStatus> status;
  surface::Mesh mesh;
};

// p mirrored in x = 0, cut; relaidOut: the partner laid out again in its own region (what a
// partner did before it was the original's mirror image) instead.
Cut cutMirrored(const surface::Mesh& m, const scene::Placement& p, bool relaidOut = false) {
  scene::Scene doc;
  doc.camera = Camera::framing(m.bounds(), {0, 0, 1}, 640, 480);
  doc.placements = {p};
  doc.placements[0].mirror = planeX();
  scene::resolveSurfaceCurves(m, doc);
  Cut c;
  c.x = scene::expandMirrors(doc, m, {*p.anchor.surface});
  if (relaidOut) {
    c.x.scene.placements[0].hasPartner = false;
    c.x.scene.placements[1].mirrorOf.reset();
  }
  scene::Engine engine(m);
  engine.update(c.x.scene, c.x.anchors);
  c.status = engine.status();
  c.mesh = engine.exportMesh();
  return c;
}

}  // namespace

TEST(MirrorLayout, TheSheetIsSymmetricInShapeOnly) {
  const surface::Mesh m = unevenSheet();
  // A reflected vertex lies within a cell of a vertex of the other half, and most lie off
  // every vertex: the faces of the two halves are not mirror images.
  scene::MirrorPlane plane;
  EXPECT_LT(scene::symmetryError(m, plane), 0.5 * kH);
  EXPECT_GT(scene::symmetryError(m, plane), 0.05 * kH);
}

TEST(MirrorLayout, AFilledRegionsPartnerHasItsOriginalsCrescentsMirrored) {
  const surface::Mesh m = unevenSheet();
  const Cut c = cutMirrored(m, filledRegion(m));
  ASSERT_TRUE(c.status[0].cut && c.status[1].cut) << (c.status[1].failure ? c.status[1].error() : "");
  const std::size_t loops = c.status[0].report.patternLoops;
  EXPECT_GE(loops, 12u);
  EXPECT_EQ(c.status[1].report.patternLoops, loops);
  const Mismatch mm = mismatch(holes(c.mesh));
  EXPECT_EQ(mm.left, loops);
  EXPECT_EQ(mm.right, loops);
  EXPECT_LT(mm.centre, 0.001);
  EXPECT_LT(mm.length, 0.002);
  // Laid out again in its own region, the partner fills it otherwise.
  const Cut again = cutMirrored(m, filledRegion(m), true);
  ASSERT_TRUE(again.status[1].cut);
  const Mismatch ma = mismatch(holes(again.mesh));
  EXPECT_TRUE(ma.left != ma.right || ma.centre > 0.01)
      << ma.left << " " << ma.right << " " << ma.centre << " " << ma.length;
}

TEST(MirrorLayout, AStripsPartnerHasItsOriginalsBarsMirrored) {
  const surface::Mesh m = unevenSheet();
  const Cut c = cutMirrored(m, crescentStrip(m));
  ASSERT_TRUE(c.status[0].cut && c.status[1].cut) << (c.status[1].failure ? c.status[1].error() : "");
  EXPECT_EQ(c.status[1].report.patternLoops, c.status[0].report.patternLoops);
  const Mismatch mm = mismatch(holes(c.mesh));
  EXPECT_EQ(mm.left, 6u);
  EXPECT_EQ(mm.right, 6u);
  EXPECT_LT(mm.centre, 0.001);
  EXPECT_LT(mm.length, 3e-4);
}

TEST(MirrorLayout, ACirclePatternsPartnerIsItsOriginalMirrored) {
  const surface::Mesh m = unevenSheet();
  const Cut c = cutMirrored(m, circlePattern(m));
  ASSERT_TRUE(c.status[0].cut && c.status[1].cut) << (c.status[1].failure ? c.status[1].error() : "");
  EXPECT_EQ(c.status[1].report.patternLoops, c.status[0].report.patternLoops);
  const Mismatch mm = mismatch(holes(c.mesh));
  EXPECT_EQ(mm.left, mm.right);
  EXPECT_GE(mm.left, 2u);
  EXPECT_LT(mm.centre, 0.001);
  EXPECT_LT(mm.length, 3e-4);
  // Laid out again, on the bump, in a region of other faces: its rims are a tenth of a
  // percent longer or shorter than the original's.
  const Mismatch ma = mismatch(holes(cutMirrored(m, circlePattern(m), true).mesh));
  EXPECT_GT(ma.length, 4 * mm.length) << ma.length << " " << mm.length;
}

// The partner is the image of its original's layout as it is now: an edit before the pair
// that re-cuts the original (its region reads the edited cut) re-cuts the partner too, and the
// result is the from-scratch one.
TEST(MirrorLayout, AReCutOriginalReCutsItsPartnerAsFromScratch) {
  const surface::Mesh m = unevenSheet();
  scene::Scene doc;
  doc.camera = Camera::framing(m.bounds(), {0, 0, 1}, 640, 480);
  scene::Placement near;  // left of the original, inside its region, away from its pattern
  near.pattern = "circle";
  near.scale = 0.03;
  near.anchor = onSheet(m, -0.62, 0.05);
  scene::Placement eye = circlePattern(m);
  eye.mirror = planeX();
  doc.placements = {near, eye};
  auto expand = [&](const scene::Scene& d) {
    return scene::expandMirrors(d, m, {*d.placements[0].anchor.surface, *d.placements[1].anchor.surface});
  };
  scene::Engine engine(m);
  const scene::ExpandedScene x = expand(doc);
  engine.update(x.scene, x.anchors);
  ASSERT_TRUE(engine.status()[0].cut && engine.status()[1].cut && engine.status()[2].cut)
      << engine.status()[0].error() << engine.status()[1].error() << engine.status()[2].error();
  scene::Scene edited = doc;
  edited.placements[0].scale = 0.04;
  const scene::ExpandedScene y = expand(edited);
  ASSERT_EQ(y.scene.placements[2], x.scene.placements[2]) << "the partner's entry did not change";
  const scene::UpdateStats st = engine.update(y.scene, y.anchors);
  EXPECT_EQ(st.recut, 3u) << "the edited circle, the original whose region reads it, and its partner";
  EXPECT_TRUE(engine.status()[2].cut) << engine.status()[2].error();
  const scene::RecomputeResult fresh = scene::recompute(m, y.scene, y.anchors);
  EXPECT_TRUE(test::faceKeys(engine.exportMesh()) == test::faceKeys(fresh.mesh))
      << "the incremental cut differs from the from-scratch one";
}
