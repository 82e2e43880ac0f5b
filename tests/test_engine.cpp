// The incremental engine (scene/engine.h): after any sequence of edits (add, change, move,
// scale, delete, reorder; failures included) the live mesh is the mesh a from-scratch run of
// the same document gives, triangle for triangle with bit-identical positions; it stays a
// 2-manifold with the expected boundary loops after every edit; a failed strict edit leaves
// the engine exactly as it was; edits away from a placement do not re-cut it.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <optional>
#include <random>

#include "core/error.h"
#include "geom2/polygon.h"
#include "io/mesh_io.h"
#include "param/lscm.h"
#include "pattern/pattern_registry.h"
#include "cow_strokes.h"
#include "mesh_checks.h"
#include "placements.h"
#include "scene/engine.h"
#include "scene/curve_resolution.h"
#include "scene/recompute.h"
#include "surface/mesh_impl.h"  // surface::staleRotations
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

struct Doc {
  scene::Scene scene;
  std::vector<scene::SurfaceAnchor> anchors;
};

std::vector<test::FaceKey> keys(const surface::Mesh& m) { return test::faceKeys(m); }

// Empty when equal; else how many faces each side has that the other has not.
std::string difference(const surface::Mesh& a, const surface::Mesh& b) {
  const auto ka = keys(a), kb = keys(b);
  if (ka == kb) return {};
  std::vector<test::FaceKey> onlyA, onlyB;
  std::set_difference(ka.begin(), ka.end(), kb.begin(), kb.end(), std::back_inserter(onlyA));
  std::set_difference(kb.begin(), kb.end(), ka.begin(), ka.end(), std::back_inserter(onlyB));
  return std::to_string(onlyA.size()) + " faces only in the engine's mesh, " +
         std::to_string(onlyB.size()) + " only in the fresh one (" + std::to_string(ka.size()) +
         " / " + std::to_string(kb.size()) + " faces)";
}

// A face near anchor face f: a few rings out, so an edit lands on or next to a placement.
surface::FaceId nearFace(const surface::Mesh& m, surface::FaceId f, int rings, std::mt19937& rng) {
  for (int r = 0; r < rings; ++r) {
    const auto n = m.faceNeighbors(f);
    const surface::FaceId g = n[rng() % 3];
    if (g != surface::kInvalid) f = g;
  }
  return f;
}

scene::SurfaceAnchor randomAnchor(std::mt19937& rng, surface::FaceId f) {
  std::uniform_real_distribution<double> u(0.05, 1);
  Vec3 b(u(rng), u(rng), u(rng));
  return {f, b / (b.x + b.y + b.z)};
}

// One random edit of the document; about half land on or next to an existing placement.
Doc edit(const Doc& d, const surface::Mesh& base, std::mt19937& rng, double diag) {
  Doc e = d;
  auto& ps = e.scene.placements;
  const int op = ps.empty() ? 0 : int(rng() % 6);
  std::uniform_real_distribution<double> u(0, 1);
  if (op == 0 || (op == 5 && ps.size() < 2)) {
    const bool near = !ps.empty() && u(rng) < 0.5;
    const surface::FaceId f = near ? nearFace(base, e.anchors[rng() % e.anchors.size()].face, 6, rng)
                                   : surface::FaceId(rng() % base.faceCount());
    const std::size_t at = rng() % (ps.size() + 1);
    ps.insert(ps.begin() + long(at), test::randomPlacement(rng, diag, 0.02, 0.05));
    e.anchors.insert(e.anchors.begin() + long(at), randomAnchor(rng, f));
    return e;
  }
  const std::size_t i = rng() % ps.size();
  switch (op) {
    case 1:  // move a little
      e.anchors[i] = randomAnchor(rng, nearFace(base, e.anchors[i].face, 2, rng));
      break;
    case 2:
      ps[i].scale *= u(rng) < 0.5 ? 1.1 : 1 / 1.1;
      break;
    case 3:  // one parameter, or the rotation
      if (ps[i].pattern == "eye1" || ps[i].pattern == "eye2")
        ps[i].params["l_w"] = 0.08 + 0.1 * u(rng);
      else
        ps[i].rotationDeg += 15;
      break;
    case 4:
      ps.erase(ps.begin() + long(i));
      e.anchors.erase(e.anchors.begin() + long(i));
      break;
    case 5: {
      const std::size_t j = (i + 1 + rng() % (ps.size() - 1)) % ps.size();
      std::swap(ps[i], ps[j]);
      std::swap(e.anchors[i], e.anchors[j]);
      break;
    }
  }
  return e;
}

// keepGoing: placements that cannot be cut are skipped (by the engine and by the fresh run
// alike), so overlapping placements stay in the document and the replay exercises the
// re-cutting of neighbours far more than the strict mode, where most overlaps are refused.
void replay(const std::string& file, unsigned seed, int steps, bool keepGoing = false) {
  SCOPED_TRACE(file + " seed " + std::to_string(seed) + (keepGoing ? " keepGoing" : " strict"));
  const surface::Mesh base = io::readMesh(test::dataPath(file));
  const double diag = base.bounds().diagonal();
  const auto before = surface::analyzeTopology(base);
  scene::EngineOptions options;
  options.keepGoing = keepGoing;
  scene::Engine engine(base, options);
  std::mt19937 rng(seed);
  Doc doc;
  int succeeded = 0, failed = 0, kept = 0, neighboursRecut = 0, withCuts = 0;
  for (int step = 0; step < steps; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    const Doc next = edit(doc, base, rng, diag);
    const auto liveBefore = keys(engine.exportMesh());
    try {
      const std::size_t changed = next.scene.placements.size();  // at most
      const scene::UpdateStats st = engine.update(next.scene, next.anchors);
      doc = next;
      ++succeeded;
      kept += int(st.kept);
      // More cuts taken back than placements changed: neighbours were re-cut too.
      neighboursRecut += st.undone > 1 && st.kept + 2 <= changed;
    } catch (const Error& e) {
      ASSERT_TRUE(e.isUserError()) << e.what();
      ++failed;
      // A failed edit leaves everything as it was.
      ASSERT_TRUE(keys(engine.exportMesh()) == liveBefore);
      ASSERT_EQ(engine.document().placements, doc.scene.placements);
      continue;
    }
    // The same document from scratch.
    scene::Engine fresh(base, options);
    fresh.update(doc.scene, doc.anchors);
    const surface::Mesh cut = engine.exportMesh();
    const surface::Mesh freshCut = fresh.exportMesh();
    ASSERT_EQ(difference(cut, freshCut), "");
    ASSERT_EQ(cut.vertexCount(), freshCut.vertexCount());
    // The rotations stored per face (surface/mesh_impl.h) still match the positions after the
    // engine's deletions and re-additions and after compaction.
    ASSERT_EQ(surface::staleRotations(engine.live()), 0u);
    ASSERT_EQ(surface::staleRotations(cut), 0u);
    ASSERT_EQ(engine.status().size(), fresh.status().size());
    for (std::size_t i = 0; i < fresh.status().size(); ++i) {
      ASSERT_EQ(engine.status()[i].cut, fresh.status()[i].cut) << "placement " << i;
      // Failures too, kept (not tried again) or not: the same message as from scratch.
      ASSERT_EQ(engine.status()[i].error(), fresh.status()[i].error()) << "placement " << i;
    }
    const auto topo = surface::analyzeTopology(cut);
    ASSERT_TRUE(topo.isManifold());
    std::size_t loops = 0;
    for (const auto& s : engine.status()) loops += s.cut ? s.report.patternLoops : 0;
    ASSERT_EQ(topo.boundaryLoops, before.boundaryLoops + loops);
    withCuts += loops > 0;
    // The face sources name base faces that contain the faces.
    const auto src = engine.exportFaceSource();
    ASSERT_EQ(src.size(), cut.faceCount());
    for (std::size_t f = 0; f < src.size(); f += 7)
      ASSERT_TRUE(src[f] >= 0 && std::size_t(src[f]) < base.faceCount());
  }
  // The replay must have exercised the engine, not only its error path.
  EXPECT_GE(succeeded, steps / 2) << failed << " edits failed";
  // ...and updates that cut something (keepGoing succeeds with every placement refused).
  EXPECT_GE(withCuts * 4, succeeded * 3) << withCuts << " of " << succeeded << " updates had a cut";
  EXPECT_GT(kept, 0) << "no edit ever left a placement alone";
  if (keepGoing) {
    EXPECT_GT(neighboursRecut, 0) << "no edit ever re-cut a neighbour";
  }
}

}  // namespace

TEST(Engine, RandomEditsEqualFromScratchOnBunny) { replay("npm_bunny.obj", 1, 30); }
TEST(Engine, RandomEditsEqualFromScratchOnCow) { replay("cgal_cow.obj", 2, 30); }
TEST(Engine, RandomEditsEqualFromScratchOnElephantWithHoles) {
  replay("cgal_elephant-with-holes.obj", 3, 25);
}
TEST(Engine, RandomEditsEqualFromScratchOnHead) { replay("cgal_head.obj", 4, 25); }
TEST(Engine, RandomEditsEqualFromScratchOnThreeComponents) { replay("cgal_blobby_3cc.obj", 5, 25); }
TEST(Engine, OverlappingEditsEqualFromScratchOnBunny) { replay("npm_bunny.obj", 6, 40, true); }
TEST(Engine, OverlappingEditsEqualFromScratchOnCow) { replay("cgal_cow.obj", 7, 40, true); }
TEST(Engine, OverlappingEditsEqualFromScratchOnPig) { replay("cgal_pig.obj", 8, 40, true); }

// Placements far apart: changing one does not re-cut the other, and the other's faces are the
// very same live faces (same ids) afterwards.
TEST(Engine, AnEditFarAwayLeavesAPlacementAlone) {
  const surface::Mesh sphere = surface::makeIcosphere(4);  // 5120 faces, radius 1
  scene::Engine engine(sphere);
  Doc d;
  auto at = [&](const Vec3& dir) { return scene::SurfaceAnchor{test::nearestFace(sphere, dir), Vec3(1.0 / 3)}; };
  scene::Placement p;
  p.pattern = "circular";
  p.scale = 0.15;
  d.scene.placements = {p, p};
  d.anchors = {at({0, 0, 1}), at({0, 0, -1})};
  engine.update(d.scene, d.anchors);
  std::vector<surface::FaceId> owned;
  for (std::size_t f = 0; f < engine.live().faceCount(); ++f)
    if (engine.ownerOf(surface::FaceId(f)) == 1) owned.push_back(surface::FaceId(f));
  ASSERT_FALSE(owned.empty());
  d.scene.placements[0].scale *= 1.1;
  const scene::UpdateStats st = engine.update(d.scene, d.anchors);
  EXPECT_EQ(st.recut, 1u);
  EXPECT_EQ(st.undone, 1u);
  for (surface::FaceId f : owned) EXPECT_EQ(engine.ownerOf(f), 1);
  // Placement 0 moved onto placement 1: in document order 0 is cut first, so it is
  // placement 1 that no longer fits; the failed edit leaves the mesh as it was.
  const auto beforeKeys = keys(engine.exportMesh());
  d.anchors[0] = at({0, 0.05, -1});
  try {
    engine.update(d.scene, d.anchors);
    FAIL() << "a circular pattern over another one's holes must be refused";
  } catch (const Error& e) {
    EXPECT_TRUE(e.isUserError());
    EXPECT_NE(std::string(e.what()).find("placement 1"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(keys(engine.exportMesh()) == beforeKeys);
}

// keepGoing: a placement that cannot be cut is reported and the others are cut.
TEST(Engine, KeepGoingCutsWhatCanBeCut) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::EngineOptions o;
  o.keepGoing = true;
  scene::Engine engine(sphere, o);
  scene::Placement ok;
  ok.pattern = "eye1";
  ok.scale = 0.2;
  scene::Placement huge = ok;
  huge.scale = 50;
  scene::Scene s;
  s.placements = {ok, huge};
  engine.update(s, {{10, Vec3(1.0 / 3)}, {2000, Vec3(1.0 / 3)}});
  ASSERT_EQ(engine.status().size(), 2u);
  EXPECT_TRUE(engine.status()[0].cut);
  EXPECT_FALSE(engine.status()[1].cut);
  EXPECT_NE(engine.status()[1].error().find("larger than the model"), std::string::npos)
      << engine.status()[1].error();
  EXPECT_EQ(surface::analyzeTopology(engine.exportMesh()).boundaryLoops,
            engine.status()[0].report.patternLoops);
}

namespace {

using test::anchorToward;

scene::Placement eye(double scale) { return test::placementOf("eye1", scale); }

}  // namespace

// keepGoing: a placement that fails on its own is not tried again while the edits stay away
// from the surface it read, or are cuts of placements after it; a cut before it that reaches
// that surface makes it tried again. After every edit the statuses and the mesh are those of
// a from-scratch run.
TEST(Engine, AFailureIsTriedAgainOnlyWhenACutBeforeItReachesIt) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::EngineOptions o;
  o.keepGoing = true;
  scene::Engine engine(sphere, o);
  const auto top = anchorToward(sphere, {0, 0, 1}), bottom = anchorToward(sphere, {0, 0, -1});
  scene::Scene s;
  std::vector<scene::SurfaceAnchor> anchors;
  auto update = [&] {
    const scene::UpdateStats st = engine.update(s, anchors);
    scene::Engine fresh(sphere, o);
    fresh.update(s, anchors);
    EXPECT_EQ(difference(engine.exportMesh(), fresh.exportMesh()), "");
    for (std::size_t i = 0; i < s.placements.size(); ++i) {
      EXPECT_EQ(engine.status()[i].cut, fresh.status()[i].cut) << i;
      EXPECT_EQ(engine.status()[i].error(), fresh.status()[i].error()) << i;
    }
    return st;
  };
  // 0 is cut at the top; 1 (anchored at the bottom) is larger than the model.
  s.placements = {eye(0.3), eye(50)};
  anchors = {top, bottom};
  EXPECT_EQ(update().failedKept, 0u);
  ASSERT_TRUE(engine.status()[0].cut);
  ASSERT_FALSE(engine.status()[1].cut);
  const std::string why = engine.status()[1].error();
  // An edit of 0, far from 1's anchor: 1 is left alone.
  s.placements[0].scale *= 1.1;
  scene::UpdateStats st = update();
  EXPECT_EQ(st.failedKept, 1u);
  EXPECT_EQ(st.recut, 1u);
  EXPECT_EQ(engine.status()[1].error(), why);
  // A cut after 1 over 1's anchor: from scratch 1 is tried before it, so 1 is still kept.
  s.placements.push_back(eye(0.3));
  anchors.push_back(bottom);
  st = update();
  EXPECT_EQ(st.failedKept, 1u);
  EXPECT_TRUE(engine.status()[2].cut) << engine.status()[2].error();
  // A change of that later cut (its old cut taken back, a new one made, over 1's anchor): kept.
  s.placements[2].scale *= 1.1;
  st = update();
  EXPECT_EQ(st.failedKept, 1u);
  EXPECT_EQ(st.undone, 1u);
  // A cut before 1 over its anchor: 1 is tried again, and now its anchor lies in that hole.
  s.placements.insert(s.placements.begin() + 1, eye(0.5));
  anchors.insert(anchors.begin() + 1, bottom);
  st = update();
  EXPECT_EQ(st.failedKept, 0u);
  ASSERT_TRUE(engine.status()[1].cut) << engine.status()[1].error();
  EXPECT_NE(engine.status()[2].error(), why);
  EXPECT_NE(engine.status()[2].error().find("hole of placement 1"), std::string::npos) << engine.status()[2].error();
}

// A placement that an earlier cut keeps from being cut names that placement (status and
// message); one that fails on its own names none.
TEST(Engine, NamesTheEarlierPlacementInTheWay) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::EngineOptions o;
  o.keepGoing = true;
  scene::Engine engine(sphere, o);
  scene::Scene s;
  // 0: an eye whose pupil (radius 0.05) holds the anchor of 1; 2 is larger than the model;
  // 3 overlaps 0's crescents but fits on the uncut sphere.
  s.placements = {eye(0.5), eye(0.1), eye(50), eye(0.3)};
  const std::vector<scene::SurfaceAnchor> anchors = {anchorToward(sphere, {0, 0, 1}), anchorToward(sphere, {0, 0, 1}),
                                                     anchorToward(sphere, {0, 0, -1}), anchorToward(sphere, {0.25, 0, 1})};
  engine.update(s, anchors);
  const auto& st = engine.status();
  ASSERT_EQ(st.size(), 4u);
  EXPECT_TRUE(st[0].cut);
  ASSERT_FALSE(st[1].cut);
  EXPECT_EQ(st[1].blockedBy, std::vector<int>{0});
  EXPECT_NE(st[1].error().find("hole of placement 0 (eye1)"), std::string::npos) << st[1].error();
  ASSERT_FALSE(st[2].cut);
  EXPECT_TRUE(st[2].blockedBy.empty()) << st[2].error();
  ASSERT_FALSE(st[3].cut) << "placement 3 was meant to overlap placement 0";
  EXPECT_EQ(st[3].blockedBy, std::vector<int>{0}) << st[3].error();
  EXPECT_NE(st[3].error().find("uncut mesh"), std::string::npos) << st[3].error();
  // Without 0, 1 and 3 are cut: the blame was right.
  scene::Scene without = s;
  without.placements.erase(without.placements.begin());
  scene::Engine alone(sphere, o);
  alone.update(without, {anchors.begin() + 1, anchors.end()});
  EXPECT_TRUE(alone.status()[0].cut) << alone.status()[0].error();
  EXPECT_TRUE(alone.status()[2].cut) << alone.status()[2].error();
  // Strict mode: the message names both placements.
  scene::Engine strict(sphere);
  s.placements.resize(2);
  try {
    strict.update(s, {anchors[0], anchors[1]});
    FAIL() << "an anchor in an earlier hole must be refused";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("placement 1 (eye1): ", 0), 0u) << m;
    EXPECT_NE(m.find("hole of placement 0 (eye1)"), std::string::npos) << m;
  }
}

// An anchor in the hole of a placement that comes *later* in the new document (a reorder):
// from scratch the later one is not cut yet, so the engine undoes it first instead of
// refusing the anchor.
TEST(Engine, AnAnchorInALaterEyesPupilIsCutAsFromScratch) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::EngineOptions o;
  o.keepGoing = true;
  scene::Engine engine(sphere, o);
  const auto top = anchorToward(sphere, {0, 0, 1});
  scene::Scene s;
  s.placements = {eye(0.5)};
  engine.update(s, {top});
  ASSERT_TRUE(engine.status()[0].cut);
  s.placements = {eye(0.1), eye(0.5)};
  engine.update(s, {top, top});
  scene::Engine fresh(sphere, o);
  fresh.update(s, {top, top});
  ASSERT_EQ(engine.status().size(), 2u);
  EXPECT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(engine.status()[i].cut, fresh.status()[i].cut) << i;
  EXPECT_EQ(difference(engine.exportMesh(), fresh.exportMesh()), "");
}

// The share of the model a region covers: its area over the model's, growing with the
// region, past the warning share for a region 1.2 radians wide (a cap of 32% of the sphere).
TEST(Engine, ReportsTheRegionsShareOfTheModel) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::Engine engine(sphere);
  scene::Scene s;
  s.placements = {eye(0.2), eye(0.6)};
  s.placements[1].region.k = 4;  // a region 1.2 radians wide
  engine.update(s, {anchorToward(sphere, {0, 0, 1}), anchorToward(sphere, {0, 0, -1})});
  const double small = engine.status()[0].report.regionShare;
  const double large = engine.status()[1].report.regionShare;
  // A geodesic disk of radius k * R on the unit sphere covers (1 - cos(k R)) / 2.
  const auto& r0 = engine.status()[0].report;
  const double cap = (1 - std::cos(r0.k * r0.patternRadius)) / 2;
  EXPECT_GT(small, 0.5 * cap);
  EXPECT_LT(small, 2.0 * cap);
  EXPECT_LT(small, scene::kCoverageWarning);
  EXPECT_GT(large, scene::kCoverageWarning);
  EXPECT_LT(large, 1.0);
}

// --- drawn regions (strip, boundary: §4.2) --------------------------------------------------

namespace {

scene::Placement drawnStrip(const std::string& pattern, std::vector<scene::Anchor> curve, double width) {
  scene::Placement p;
  p.pattern = pattern;
  p.region.mode = scene::RegionMode::Strip;
  p.region.width = width;
  p.region.curve = std::move(curve);
  p.anchor = p.region.curve.front();
  return p;
}

// The three drawn placements of the cow: crescents along the back, a free line down a leg, a
// drawn region on the flank filled with crescents.
std::vector<scene::Placement> cowDrawn(const surface::Mesh& cow) {
  scene::Placement back = drawnStrip("crescent-bars", test::cowBack(cow), 0.11);
  back.params = {{"count", 7}, {"d_s", 0.05}, {"l_s", 0.07}, {"l_w", 0.012}, {"camber", 0.25}};
  scene::Placement leg = drawnStrip("free-line", test::cowLeg(cow), 0.03);
  leg.params = {{"w_f", 0.012}, {"taper", 0.3}};
  scene::Placement flank;
  flank.pattern = "crescent-region";
  flank.params = {{"d_s", 0.025}, {"l_cs", 0.04}, {"l_w", 0.012}, {"gap", 0.008}, {"camber", 0.3}};
  flank.region.mode = scene::RegionMode::Boundary;
  flank.region.boundary = test::cowFlankLoop(cow);
  flank.anchor = test::cowFlankSeed(cow);
  return {back, leg, flank};
}

std::vector<scene::SurfaceAnchor> docAnchors(const scene::Scene& s) {
  std::vector<scene::SurfaceAnchor> out;
  for (const auto& p : s.placements) out.push_back(*p.anchor.surface);
  return out;
}

// engine (after its edits) against a fresh engine given doc: same mesh, same statuses.
void expectSameAsFresh(const scene::Engine& engine, const surface::Mesh& base, const scene::Scene& doc,
                       const scene::EngineOptions& options) {
  scene::Engine fresh(base, options);
  fresh.update(doc, docAnchors(doc));
  ASSERT_EQ(difference(engine.exportMesh(), fresh.exportMesh()), "");
  ASSERT_EQ(engine.status().size(), fresh.status().size());
  ASSERT_EQ(surface::staleRotations(engine.live()), 0u);
  for (std::size_t i = 0; i < fresh.status().size(); ++i)
    ASSERT_EQ(engine.status()[i].cut, fresh.status()[i].cut)
        << "placement " << i << ": engine '" << engine.status()[i].error() << "', fresh '" << fresh.status()[i].error() << "'";
}

}  // namespace

// A strip drawn across a circle's holes, inserted before the circle: in a fresh run the strip
// is cut first (the circle then fails); the engine, which still has the circle cut, must see
// that the strip's curve runs into the circle's faces and undo the circle first. A failed
// curve placement that did not report the faces it read was kept as failed instead.
TEST(Engine, AStripInsertedBeforeACircleOnItsCurveIsCutAsFromScratch) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::EngineOptions options;
  options.keepGoing = true;
  scene::Engine engine(cow, options);
  scene::Placement circle;
  circle.pattern = "circular";
  circle.scale = 0.04;
  circle.anchor = test::nearestAnchor(cow, {-0.06, 0.2049, 0.011});  // on the back's curve
  scene::Scene doc;
  doc.placements = {circle};
  engine.update(doc, docAnchors(doc));
  ASSERT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
  for (const scene::Placement& drawn : {cowDrawn(cow)[0]}) {
    scene::Scene next = doc;
    next.placements.insert(next.placements.begin(), drawn);
    scene::resolveSurfaceCurves(cow, next);
    engine.update(next, docAnchors(next));
    EXPECT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
    expectSameAsFresh(engine, cow, next, options);
  }
}

// The same for a drawn boundary, with a circle inside it and an eye on its curve: the fill and
// the curve's lookup read both, so both are undone, and all three are cut as from scratch.
TEST(Engine, ABoundaryInsertedBeforeCirclesOnAndInsideItIsCutAsFromScratch) {
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  scene::EngineOptions options;
  options.keepGoing = true;
  scene::Engine engine(cow, options);
  scene::Placement circle;
  circle.pattern = "circular";
  circle.scale = 0.02;
  circle.anchor = test::nearestAnchor(cow, {-0.08, 0.06, 0.14});
  scene::Placement onCurve = circle;
  onCurve.pattern = "eye1";  // one large hole the curve runs into
  onCurve.scale = 0.04;
  onCurve.anchor = test::nearestAnchor(cow, {-0.1391, 0.0939, 0.1301});  // a point of the loop
  scene::Scene doc;
  doc.placements = {circle, onCurve};
  engine.update(doc, docAnchors(doc));
  ASSERT_TRUE(engine.status()[0].cut && engine.status()[1].cut);
  scene::Scene next = doc;
  next.placements.insert(next.placements.begin(), cowDrawn(cow)[2]);
  scene::resolveSurfaceCurves(cow, next);
  const scene::UpdateStats st = engine.update(next, docAnchors(next));
  EXPECT_EQ(st.undone, 2u) << "the boundary reached both circles' faces";
  EXPECT_TRUE(engine.status()[0].cut) << engine.status()[0].error();
  expectSameAsFresh(engine, cow, next, options);
}

// A placement inserted before a circle, its anchor in that circle's hole: in a fresh run the
// hole is not there yet. The engine must undo the circle rather than report the anchor as lost.
TEST(Engine, AnAnchorInALaterPlacementsHoleIsCutAsFromScratch) {
  const surface::Mesh sphere = surface::makeIcosphere(4);
  scene::EngineOptions options;
  options.keepGoing = true;
  scene::Placement circle;
  circle.pattern = "circular";
  circle.scale = 0.3;
  scene::Scene doc;
  doc.placements = {circle};
  const std::vector<scene::SurfaceAnchor> one{{100, Vec3(1.0 / 3)}};
  scene::Engine engine(sphere, options);
  engine.update(doc, one);
  ASSERT_TRUE(engine.status()[0].cut);
  // A base face the cut removed whose centre is in a hole (a placement there fails after it).
  scene::Placement eye;
  eye.pattern = "eye1";
  eye.scale = 0.05;
  scene::Scene next = doc;
  next.placements.push_back(eye);
  std::optional<scene::SurfaceAnchor> inHole;
  for (std::size_t f = 0; f < sphere.faceCount() && !inHole; ++f) {
    if (!engine.live().isDeleted(surface::FaceId(f))) continue;
    scene::Engine probe(sphere, options);
    probe.update(next, {one[0], {surface::FaceId(f), Vec3(1.0 / 3)}});
    if (probe.status()[1].error().find("lies in a hole") != std::string::npos) inHole = {{surface::FaceId(f), Vec3(1.0 / 3)}};
  }
  ASSERT_TRUE(inHole) << "no base face of the circle's cut lies in a hole";
  next.placements = {eye, circle};
  const std::vector<scene::SurfaceAnchor> two{*inHole, one[0]};
  engine.update(next, two);
  scene::Engine fresh(sphere, options);
  fresh.update(next, two);
  EXPECT_TRUE(fresh.status()[0].cut) << fresh.status()[0].error();
  ASSERT_EQ(engine.status()[0].cut, fresh.status()[0].cut) << engine.status()[0].error();
  ASSERT_EQ(engine.status()[1].cut, fresh.status()[1].cut);
  EXPECT_EQ(difference(engine.exportMesh(), fresh.exportMesh()), "");
}

// Random edits of a document with strip and boundary placements among circles (added near the
// drawn curves, moved, scaled, deleted, reordered; strips widened): after every edit the
// engine's mesh is a fresh engine's.
void replayDrawn(unsigned seed, int steps, bool keepGoing) {
  SCOPED_TRACE("seed " + std::to_string(seed) + (keepGoing ? " keepGoing" : " strict"));
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const double diag = cow.bounds().diagonal();
  const std::vector<scene::Placement> drawn = cowDrawn(cow);
  scene::EngineOptions options;
  options.keepGoing = keepGoing;
  scene::Engine engine(cow, options);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  scene::Scene doc;
  int succeeded = 0, drawnCut = 0;
  for (int step = 0; step < steps; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    scene::Scene next = doc;
    auto& ps = next.placements;
    const int op = ps.empty() ? 0 : int(rng() % 6);
    if (op <= 1) {  // add a drawn placement, or a circle on or near a drawn curve
      const scene::Placement& d = drawn[rng() % drawn.size()];
      scene::Placement p = d;
      if (op == 1 || std::count(ps.begin(), ps.end(), d) > 0) {
        const auto& curve = d.region.mode == scene::RegionMode::Strip ? d.region.curve : d.region.boundary;
        p = test::randomPlacement(rng, diag, 0.02, 0.05);
        p.scale *= 0.5;
        p.anchor.surface = randomAnchor(rng, nearFace(cow, curve[rng() % curve.size()].surface->face, 3, rng));
      }
      ps.insert(ps.begin() + long(rng() % (ps.size() + 1)), p);
    } else {
      const std::size_t i = rng() % ps.size();
      scene::Placement& p = ps[i];
      if (op == 2) {
        if (p.region.mode == scene::RegionMode::Strip)
          p.region.width *= u(rng) < 0.5 ? 1.15 : 1 / 1.15;
        else if (p.region.mode == scene::RegionMode::Circle)
          p.anchor.surface = randomAnchor(rng, nearFace(cow, p.anchor.surface->face, 2, rng));
        else
          p.params["d_s"] = 0.022 + 0.006 * u(rng);
      } else if (op == 3) {
        p.scale *= u(rng) < 0.5 ? 1.1 : 1 / 1.1;
      } else if (op == 4) {
        ps.erase(ps.begin() + long(i));
      } else if (ps.size() > 1) {
        std::swap(ps[i], ps[(i + 1) % ps.size()]);
      }
    }
    scene::resolveSurfaceCurves(cow, next);
    try {
      engine.update(next, docAnchors(next));
    } catch (const Error& e) {
      ASSERT_TRUE(e.isUserError()) << e.what();
      ASSERT_EQ(engine.document().placements, doc.placements);
      continue;
    }
    doc = next;
    ++succeeded;
    expectSameAsFresh(engine, cow, doc, options);
    const auto topo = surface::analyzeTopology(engine.exportMesh());
    ASSERT_TRUE(topo.isManifold());
    std::size_t loops = 0;
    for (std::size_t i = 0; i < doc.placements.size(); ++i) {
      const auto& st = engine.status()[i];
      loops += st.cut ? st.report.patternLoops : 0;
      drawnCut += st.cut && doc.placements[i].region.mode != scene::RegionMode::Circle;
    }
    ASSERT_EQ(topo.boundaryLoops, loops);
  }
  EXPECT_GE(succeeded, steps / 2);
  EXPECT_GT(drawnCut, 0) << "no drawn placement was ever cut";
}

TEST(Engine, RandomEditsWithDrawnRegionsEqualFromScratch) { replayDrawn(11, 16, false); }
TEST(Engine, OverlappingEditsWithDrawnRegionsEqualFromScratch) { replayDrawn(12, 20, true); }

// A placement inserted before one that is already cut, its holes inside that one's region but
// its own region clear of that one's holes: its cut reads none of the later placement's faces,
// yet a fresh run cuts it first, and the later placement's region then holds its holes (its
// chart, and so its cut, change). The engine must re-cut the later one: the rule that undoes
// later placements whose regions read faces a cut replaced.
TEST(Engine, ACutInsideALaterPlacementsRegionReCutsThatPlacementAsFromScratch) {
  const surface::Mesh sphere = surface::makeIcosphere(5);
  scene::EngineOptions options;
  options.keepGoing = true;
  scene::Engine engine(sphere, options);
  scene::Placement small = eye(0.06), wide = eye(0.1);
  wide.region.k = 6;  // its region reaches 0.3 from its anchor, its holes 0.05
  const Vec3 at(0, 0, 1);
  auto near = [&](double dx) { return anchorToward(sphere, at + Vec3(dx, 0, 0)); };
  scene::Scene doc;
  doc.placements = {wide};
  std::vector<scene::SurfaceAnchor> anchors = {near(0)};
  engine.update(doc, anchors);
  ASSERT_TRUE(engine.status()[0].cut);
  // Inserted 0.2 away: its holes in the wide region, its own region clear of the wide holes.
  doc.placements.insert(doc.placements.begin(), small);
  anchors.insert(anchors.begin(), near(0.2));
  const scene::UpdateStats st = engine.update(doc, anchors);
  ASSERT_TRUE(engine.status()[0].cut && engine.status()[1].cut) << engine.status()[1].error();
  EXPECT_EQ(st.undone, 1u) << "the wide placement read faces the inserted one replaced";
  scene::Engine fresh(sphere, options);
  fresh.update(doc, anchors);
  EXPECT_EQ(difference(engine.exportMesh(), fresh.exportMesh()), "");
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(engine.status()[i].cut, fresh.status()[i].cut) << i;
}

// Charts large enough for CHOLMOD (param/lscm.h: from kCholmodMinVertices free vertices on,
// through BLAS): the incremental run and a fresh one must still agree bit for bit, edit
// after edit, as on the small charts of the replays above.
TEST(Engine, LargeChartsThroughCholmodEqualFromScratch) {
  if (!param::cholmodAvailable()) GTEST_SKIP() << "built without CHOLMOD (libsuitesparse-dev)";
  const surface::Mesh sphere = surface::makeIcosphere(6);  // 82k faces
  pattern::PatternInput unit;
  const double r1 = geom2::radiusAboutOrigin(pattern::buildPattern("circular", unit));
  scene::Placement big;
  big.pattern = "circular";
  big.scale = 0.5 / r1;  // radius 0.5: a region of about 10k faces at k = 1.5
  scene::Engine engine(sphere);
  scene::Scene doc;
  std::vector<scene::SurfaceAnchor> anchors;
  std::mt19937 rng(23);
  std::size_t largest = 0;
  for (int step = 0; step < 5; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    if (step == 0) {
      doc.placements = {big};
      anchors = {anchorToward(sphere, Vec3(0.1, 0.2, 1))};
    } else if (step == 1) {  // a second one far away
      doc.placements.push_back(big);
      anchors.push_back(anchorToward(sphere, Vec3(0.2, -0.1, -1)));
    } else if (step == 2) {
      anchors[0] = {nearFace(sphere, anchors[0].face, 3, rng), anchors[0].bary};
    } else if (step == 3) {
      doc.placements[1].scale *= 1.1;
    } else {
      doc.placements[0].rotationDeg += 17;
    }
    engine.update(doc, anchors);
    scene::Engine fresh(sphere);
    fresh.update(doc, anchors);
    ASSERT_EQ(difference(engine.exportMesh(), fresh.exportMesh()), "");
    ASSERT_EQ(engine.exportMesh().vertexCount(), fresh.exportMesh().vertexCount());
    for (std::size_t i = 0; i < doc.placements.size(); ++i) {
      ASSERT_TRUE(engine.status()[i].cut) << engine.status()[i].error();
      largest = std::max(largest, engine.status()[i].report.regionFaces);
    }
  }
  // About two faces per vertex: the charts went through CHOLMOD.
  EXPECT_GT(largest, std::size_t(3 * param::kCholmodMinVertices));
}
