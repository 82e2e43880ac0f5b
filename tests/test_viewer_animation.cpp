// Animation in the viewer without a window (paper §6): keys set, moved and removed as the
// timeline and the key buttons make them (app/animation_edit.h), and the edit session cutting
// the document as it is at its time, as `jianzhi animate` cuts a frame (animate::Animator).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "animate/evaluate.h"
#include "app/animation_edit.h"
#include "app/edit_commands.h"
#include "app/edit_context.h"
#include "app/edit_session.h"
#include "app/face_locator.h"
#include "app/timeline_panel.h"
#include "pattern/pattern_registry.h"
#include "scene/scene_cutter.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

using scene::TrackKind;

scene::Placement circularAt(const surface::Mesh& grid, const Vec3& p, double scale) {
  scene::Placement pl;
  pl.pattern = "circular";
  pl.scale = scale;
  pl.anchor.surface = *app::FaceLocator(grid).locate(p);
  return pl;
}

// The mesh's triangles as corner positions, each rotated to start at its least corner, sorted:
// the same for two meshes with the same triangles in any vertex and face order.
std::vector<std::array<Vec3, 3>> triangles(const surface::Mesh& m) {
  std::vector<std::array<Vec3, 3>> out;
  auto less = [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    if (m.isDeleted(surface::FaceId(f))) continue;
    const auto p = m.facePositions(surface::FaceId(f));
    std::array<Vec3, 3> t = {p[0], p[1], p[2]};
    const auto first = std::min_element(t.begin(), t.end(), less);
    std::rotate(t.begin(), first, t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
  });
  return out;
}

}  // namespace

TEST(ViewerAnimation, KeysAreSetMovedAndRemoved) {
  const surface::Mesh grid = surface::makeGrid(20, 4.0);
  scene::Scene doc;
  doc.placements = {circularAt(grid, {-0.8, 0, 0}, 0.3), circularAt(grid, {0.8, 0, 0}, 0.3)};
  const app::TrackTarget lw{TrackKind::Param, 1, "l_w"};
  scene::Placement p = doc.placements[1];
  // A parameter not given has its default in the first key; a new track is linear.
  std::size_t tr = app::setKey(doc, lw, 0, p);
  ASSERT_EQ(doc.animation.tracks.size(), 1u);
  EXPECT_EQ(doc.animation.tracks[tr].interpolation, scene::Interpolation::Linear);
  EXPECT_EQ(doc.animation.tracks[tr].keys[0].value.x, pattern::findParam(pattern::patternInfo("circular"), "l_w")->defaultValue);
  p.params["l_w"] = 0.2;
  app::setKey(doc, lw, 2, p);
  p.params["l_w"] = 0.15;
  app::setKey(doc, lw, 1, p);  // between: in time order
  p.params["l_w"] = 0.25;
  app::setKey(doc, lw, 2, p);  // at a key's time: replaces it
  const auto& keys = doc.animation.tracks[tr].keys;
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_EQ(keys[1].t, 1);
  EXPECT_EQ(keys[1].value.x, 0.15);
  EXPECT_EQ(keys[2].value.x, 0.25);
  EXPECT_EQ(app::trackIndex(doc, lw), int(tr));
  // Moved past another key: the keys stay in time order; onto one: it replaces it.
  EXPECT_EQ(app::moveKey(doc, tr, 0, 1.5), 1u);
  EXPECT_EQ(doc.animation.tracks[tr].keys[0].t, 1);
  EXPECT_EQ(doc.animation.tracks[tr].keys[1].t, 1.5);
  app::moveKey(doc, tr, 0, 2);
  ASSERT_EQ(doc.animation.tracks[tr].keys.size(), 2u);
  app::removeKey(doc, tr, 0);
  app::removeKey(doc, tr, 0);
  EXPECT_TRUE(doc.animation.tracks.empty()) << "a track without keys is removed";
  // Visibility keyed at t > 0 starts shown at 0, and steps.
  app::setVisible(doc, 0, 1.0, false);
  ASSERT_EQ(doc.animation.tracks.size(), 1u);
  EXPECT_EQ(doc.animation.tracks[0].interpolation, scene::Interpolation::Step);
  ASSERT_EQ(doc.animation.tracks[0].keys.size(), 2u);
  EXPECT_EQ(doc.animation.tracks[0].keys[0].value.x, 1);
  EXPECT_EQ(doc.animation.tracks[0].keys[1].value.x, 0);
  const app::FrameValues v = app::valuesAt(doc, grid, 1.5);
  EXPECT_FALSE(v.visible[0]);
  EXPECT_TRUE(v.visible[1]);
  EXPECT_EQ(v.placements.size(), 2u) << "hidden placements have their values too";
  // The timeline's rows: the selected placement's tracks, or every one named by placement.
  app::setKey(doc, lw, 0.5, p);
  EXPECT_EQ(app::timelineRows(doc, 1).size(), 1u);
  EXPECT_EQ(app::timelineRows(doc, 1)[0].label, "l_w");
  const auto all = app::timelineRows(doc, std::nullopt);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].label, "0: visible");
  EXPECT_EQ(all[1].keys, std::vector<double>{0.5});
  EXPECT_EQ(app::timelineEnd(doc, 4), 4);
  EXPECT_EQ(app::timelineEnd(doc, 0), 1);
  // Removing placement 0 drops its tracks and renumbers the later ones.
  doc.placements.erase(doc.placements.begin());
  app::dropPlacementTracks(doc, 0);
  ASSERT_EQ(doc.animation.tracks.size(), 1u);
  EXPECT_EQ(doc.animation.tracks[0].placement, 0);
  EXPECT_EQ(doc.animation.tracks[0].param, "l_w");
}

TEST(ViewerAnimation, AnEditAtATimeKeysWhatIsAnimatedAndChangesTheRest) {
  const surface::Mesh grid = surface::makeGrid(20, 4.0);
  scene::Scene doc;
  doc.placements = {circularAt(grid, {0, 0, 0}, 0.3)};
  app::setKey(doc, {TrackKind::Scale, 0, ""}, 0, doc.placements[0]);
  const scene::Placement before = app::valuesAt(doc, grid, 1).placements[0];
  scene::Placement after = before;
  after.scale = 0.5;          // animated: a key at t = 1
  after.rotationDeg = 20;     // not: the document's value
  app::writeShown(doc, 0, 1, before, after);
  ASSERT_EQ(doc.animation.tracks[0].keys.size(), 2u);
  EXPECT_EQ(doc.animation.tracks[0].keys[1].t, 1);
  EXPECT_EQ(doc.animation.tracks[0].keys[1].value.x, 0.5);
  EXPECT_EQ(doc.placements[0].rotationDeg, 20);
  EXPECT_EQ(doc.placements[0].scale, 0.3) << "an animated value's own is left alone";
  EXPECT_EQ(app::valuesAt(doc, grid, 1).placements[0].scale, 0.5) << "a key is hit exactly";
  EXPECT_DOUBLE_EQ(app::valuesAt(doc, grid, 0.5).placements[0].scale, 0.4);
}

// The session at a time cuts what `jianzhi animate` cuts for that frame: the document
// evaluated then (animate::Animator) cut afresh has the same triangles as the live mesh.
TEST(ViewerAnimation, TheSessionCutsTheDocumentAsItIsAtItsTime) {
  surface::Mesh grid = surface::makeGrid(40, 4.0, 0.2);
  scene::Scene doc;
  doc.camera = Camera::framing(grid.bounds(), {0, 0, 1}, 320, 240);
  doc.placements = {circularAt(grid, {-0.8, 0, 0}, 0.3), circularAt(grid, {0.8, 0.4, 0}, 0.3)};
  const surface::Mesh base = grid;
  app::EditSession s(doc, std::move(grid), nullptr);
  app::EditContext ctx(s, {});
  // Keys as the buttons make them: l_w at 0, then at 1 with another value (an edit at t = 1
  // of a keyed value keys it).
  app::keyValue(ctx, 1, {TrackKind::Param, 1, "l_w"});
  s.setTime(1);
  scene::Placement p = s.shown(1);
  s.beginGesture(1);
  p.params["l_w"] = 0.12;
  s.updateGesture(p);
  s.endGesture();
  ASSERT_EQ(s.doc().animation.tracks.size(), 1u);
  ASSERT_EQ(s.doc().animation.tracks[0].keys.size(), 2u);
  EXPECT_EQ(s.doc().animation.tracks[0].keys[1].value.x, 0.12);
  EXPECT_EQ(s.doc().placements[1].params.count("l_w"), 0u) << "the edit keyed the value, not the document's";
  // A visibility track hides placement 0 from 0.75 on.
  s.setTime(0.75);
  app::setPlacementVisible(ctx, 0, false);
  for (double t : {0.0, 0.5, 1.0}) {
    SCOPED_TRACE(t);
    s.setTime(t);
    EXPECT_EQ(s.states()[0].hidden, t >= 0.75);
    EXPECT_TRUE(s.states()[1].cut) << s.states()[1].message;
    const scene::Scene frame = animate::evaluate(s.doc(), t, &base);
    EXPECT_NEAR(s.shown(1).params.at("l_w"), frame.placements.back().params.at("l_w"), 0);
    std::vector<scene::SurfaceAnchor> anchors;
    for (const auto& q : frame.placements) anchors.push_back(*q.anchor.surface);
    scene::EngineOptions o;
    const scene::AppliedScene fresh = scene::applyResolved(base, frame, anchors, o);
    EXPECT_EQ(triangles(s.live()), triangles(fresh.result.mesh)) << "the cut at t is animate's frame";
    // Export: the document at t cut afresh, vertex for vertex as apply writes it.
    const surface::Mesh exported = s.documentMesh();
    EXPECT_EQ(exported.positions(), fresh.result.mesh.positions());
    EXPECT_EQ(exported.triangles(), fresh.result.mesh.triangles());
  }
  // One undo step per edit; time is not one.
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.doc().animation.tracks.size(), 1u) << "the visibility track is undone";
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.doc().animation.tracks[0].keys.size(), 1u) << "the key at 1 is undone";
}
