// The viewer's preview of a mirrored entry during a gesture shows its partner as the engine
// will cut it: the mirror image of the entry's layout (scene/mirror_layout.h). On a sheet whose
// halves are mirror images in shape but not in faces, a filled region's partner laid out in its
// own region gets another count of crescents; the preview's partner has the entry's count.
#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <tuple>

#include "app/edit_session.h"
#include "render/stroke_resolver.h"
#include "uneven_sheet.h"

using namespace jz;

namespace {

// Pieces of the overlay (triangles joined through corners at the same place) whose centre
// lies left of x = 0, and right of it.
std::pair<int, int> piecesLeftAndRight(const app::PatternOverlay& o) {
  const auto& pos = o.soup.positions;
  std::vector<std::size_t> parent(pos.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::map<std::tuple<long, long, long>, std::size_t> at;
  for (std::size_t v = 0; v < pos.size(); ++v) {
    const auto key = std::make_tuple(std::lround(pos[v].x * 1e6), std::lround(pos[v].y * 1e6), std::lround(pos[v].z * 1e6));
    const auto [it, fresh] = at.emplace(key, v);
    if (!fresh) parent[find(v)] = find(it->second);
  }
  for (const auto& t : o.soup.triangles) {
    parent[find(t.y)] = find(t.x);
    parent[find(t.z)] = find(t.x);
  }
  std::map<std::size_t, std::pair<double, int>> xs;  // per piece: sum of x, corners
  for (const auto& t : o.soup.triangles)
    for (const unsigned v : {t.x, t.y, t.z}) {
      auto& [sum, n] = xs[find(v)];
      sum += pos[v].x;
      ++n;
    }
  int left = 0, right = 0;
  for (const auto& [root, s] : xs) (s.first / s.second < 0 ? left : right) += 1;
  return {left, right};
}

}  // namespace

TEST(ViewerMirrorPreview, APartnersPreviewIsTheMirrorImageOfItsOriginal) {
  const surface::Mesh m = test::unevenSheet();
  scene::Scene doc;
  doc.camera = Camera::framing(m.bounds(), {0, 0, 1}, 640, 480);
  scene::Placement p = test::filledRegion(m);
  p.mirror = test::planeX();
  doc.placements = {p};
  auto strokes = [](const surface::Mesh& base, scene::Scene& s) { render::resolveStrokes(nullptr, base, s); };
  app::EditSession session(doc, m, nullptr, strokes);
  ASSERT_EQ(session.states().size(), 1u);
  ASSERT_TRUE(session.states()[0].cut) << session.states()[0].message;
  ASSERT_TRUE(session.states()[0].partnerReport.has_value());
  const std::size_t cutLoops = session.states()[0].report.patternLoops;
  EXPECT_EQ(session.states()[0].partnerReport->patternLoops, cutLoops);

  session.beginGesture(0);
  session.updateGesture(session.doc().placements[0]);  // unchanged: the preview of what is cut
  session.settlePreview();
  const auto [left, right] = piecesLeftAndRight(session.previewOverlay());
  EXPECT_GE(left, 12);
  EXPECT_EQ(right, left) << "the partner's preview is not the image of its original's layout";
  session.endGesture();
}
