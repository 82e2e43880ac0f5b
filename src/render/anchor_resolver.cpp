#include "render/anchor_resolver.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "render/reverse_projection.h"
#include "surface/triangle_geometry.h"

namespace jz::render {

std::vector<scene::SurfaceAnchor> resolveAnchors(MeshRenderer& renderer, const surface::Mesh& base,
                                                 const scene::Scene& s, std::vector<std::string>* errors) {
  std::vector<scene::SurfaceAnchor> out;
  if (errors) errors->assign(s.placements.size(), "");
  std::optional<Frame> frame;
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    const scene::Anchor& a = s.placements[i].anchor;
    if (a.surface) {  // checked by scene::recompute
      out.push_back(*a.surface);
      continue;
    }
    JZ_ASSERT(a.pixel.has_value(), "placement without anchor");
    RenderOptions opt;
    opt.parts.color = false;  // only depth and IDs are needed here
    // A drawn region's own camera holds its seed's pixel too (scene.h: RegionSpec::camera).
    const std::optional<Camera>& own = s.placements[i].region.camera;
    std::optional<Frame> ownFrame;
    if (own) ownFrame = renderer.render(*own, opt);
    else if (!frame) frame = renderer.render(s.camera, opt);
    const Camera& cam = own ? *own : s.camera;
    const int col = int(std::floor(a.pixel->x)), row = int(std::floor(a.pixel->y));
    const auto pick = pickPixel(own ? *ownFrame : *frame, cam, col, row);
    if (!pick) {
      std::ostringstream os;
      os << "pixel (" << a.pixel->x << ", " << a.pixel->y << ") is on the background, not on the model";
      if (!errors) {
        ErrorContext where;
        where.placement = PlacementRef{i, false, {}};
        throw Error(ErrorCode::PixelOnBackground, os.str(), std::move(where));
      }
      (*errors)[i] = os.str();
      out.emplace_back();
      continue;
    }
    const auto p = base.facePositions(surface::FaceId(pick->triangle));
    Vec3 bary;
    surface::closestPointOnTriangle(pick->world, p[0], p[1], p[2], &bary);
    out.push_back({surface::FaceId(pick->triangle), bary});
  }
  return out;
}

}  // namespace jz::render
