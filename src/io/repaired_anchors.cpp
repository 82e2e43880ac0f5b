#include "io/repaired_anchors.h"

#include <optional>

#include "core/log.h"
#include "io/mesh_io.h"
#include "scene/mirror.h"

namespace jz::io {
namespace {

// bary (weights of from's face f's vertices) as weights of to's face g's vertices, when g has
// f's three positions (in any order): repair keeps faces' positions, it may rotate or reverse.
std::optional<Vec3> reorder(const surface::Mesh& from, surface::FaceId f, const Vec3& bary, const surface::Mesh& to,
                            surface::FaceId g) {
  const auto pf = from.facePositions(f), pg = to.facePositions(g);
  Vec3 out(0);
  for (int i = 0; i < 3; ++i) {
    int j = 0;
    while (j < 3 && pg[std::size_t(i)] != pf[std::size_t(j)]) ++j;
    if (j == 3) return std::nullopt;
    out[i] = bary[j];
  }
  return out;
}

scene::SurfaceAnchor carry(const surface::Mesh& from, const surface::Mesh& to, const std::vector<int>& map,
                           const scene::SurfaceAnchor& a) {
  if (a.face < 0 || std::size_t(a.face) >= from.faceCount()) return a;
  if (const int g = map[std::size_t(a.face)]; g >= 0)
    if (const auto b = reorder(from, a.face, a.bary, to, g)) return {g, *b};
  return scene::closestSurfacePoint(to, from.pointAt(a.face, a.bary));
}

template <typename F>
void forEachAnchor(scene::Scene& doc, F&& f) {
  for (auto& p : doc.placements) {
    if (p.anchor.surface) p.anchor.surface = f(*p.anchor.surface);
    for (auto* curve : {&p.region.curve, &p.region.boundary})
      for (auto& q : *curve)
        if (q.surface) q.surface = f(*q.surface);
  }
  for (auto& t : doc.animation.tracks)
    if (t.kind == scene::TrackKind::Anchor)
      for (auto& k : t.keys) k.anchor = f(k.anchor);
}

}  // namespace

FaceRenumbering::FaceRenumbering(surface::Mesh fileMesh, surface::Mesh repaired, std::vector<int> faceOrigin)
    : file_(std::move(fileMesh)), repaired_(std::move(repaired)), origin_(std::move(faceOrigin)) {
  image_.assign(file_.faceCount(), -1);
  for (std::size_t g = 0; g < origin_.size(); ++g)
    if (origin_[g] >= 0 && std::size_t(origin_[g]) < image_.size() && image_[std::size_t(origin_[g])] < 0)
      image_[std::size_t(origin_[g])] = int(g);
}

scene::SurfaceAnchor FaceRenumbering::toRepaired(const scene::SurfaceAnchor& a) const {
  return carry(file_, repaired_, image_, a);
}

scene::SurfaceAnchor FaceRenumbering::toFile(const scene::SurfaceAnchor& a) const {
  return carry(repaired_, file_, origin_, a);
}

void FaceRenumbering::toRepaired(scene::Scene& doc) const {
  forEachAnchor(doc, [&](const scene::SurfaceAnchor& a) { return toRepaired(a); });
}

void FaceRenumbering::toFile(scene::Scene& doc) const {
  forEachAnchor(doc, [&](const scene::SurfaceAnchor& a) { return toFile(a); });
}

surface::Mesh readSceneMesh(const std::filesystem::path& meshPath, scene::Scene& doc, bool repair,
                            std::shared_ptr<const FaceRenumbering>* renumbering) {
  if (renumbering) renumbering->reset();
  MeshReadInfo info;
  MeshReadOptions ro;
  ro.repair = repair;
  surface::Mesh mesh = readMesh(meshPath, &info, ro);
  if (!repair || !info.repair.changed()) return mesh;
  ro.repair = false;
  ro.log = false;
  auto map = std::make_shared<const FaceRenumbering>(readMesh(meshPath, nullptr, ro), mesh, info.repair.faceOrigin);
  map->toRepaired(doc);
  if (renumbering) *renumbering = std::move(map);
  return mesh;
}

}  // namespace jz::io
