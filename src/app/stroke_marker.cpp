#include "app/stroke_marker.h"

#include <algorithm>
#include <deque>
#include <unordered_set>

#include "core/segment_distance.h"

namespace jz::app {

TriangleSoup makeStrokeMarker(const surface::Mesh& mesh, const FaceLocator& locator,
                              const std::vector<Vec3>& samples, double halfWidth) {
  TriangleSoup soup;
  if (samples.empty() || !(halfWidth > 0)) return soup;
  // Distance from a point to the sampled line (segments between consecutive samples).
  auto distance = [&](const Vec3& p) {
    double best = glm::length(p - samples.front());
    for (std::size_t k = 0; k + 1 < samples.size(); ++k)
      best = std::min(best, pointSegmentDistance(p, samples[k], samples[k + 1]));
    return best;
  };
  // Grown from the faces under the samples through neighbours that stay within halfWidth.
  std::unordered_set<int> seen;
  std::deque<surface::FaceId> todo;
  for (const Vec3& s : samples)
    if (const auto a = locator.locate(s); a && seen.insert(a->face).second) todo.push_back(surface::FaceId(a->face));
  std::vector<surface::FaceId> faces;
  while (!todo.empty() && faces.size() < 200000) {
    const surface::FaceId f = todo.front();
    todo.pop_front();
    faces.push_back(f);
    for (const surface::FaceId g : mesh.faceNeighbors(f)) {
      if (int(g) < 0 || mesh.isDeleted(g) || !seen.insert(int(g)).second) continue;
      const auto q = mesh.facePositions(g);
      if (distance((q[0] + q[1] + q[2]) / 3.0) <= halfWidth) todo.push_back(g);
    }
  }
  const double lift = 0.02 * halfWidth;
  for (const surface::FaceId f : faces) {
    const auto q = mesh.facePositions(f);
    const Vec3 n = mesh.faceNormal(f);
    const auto base = std::uint32_t(soup.positions.size());
    for (const Vec3& p : q) soup.positions.push_back(glm::vec3(p + lift * n));
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  return soup;
}

}  // namespace jz::app
