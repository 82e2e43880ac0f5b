#include "render/reverse_projection.h"

#include "core/error.h"

namespace jz::render {

std::optional<SurfacePick> pickPixel(const Frame& frame, const Camera& camera, int col,
                                     int row) {
  const std::size_t n = std::size_t(frame.width) * std::size_t(frame.height);
  if (frame.depth.size() != n || frame.triangleId.size() != n)
    throw Error(ErrorCode::InvalidArgument, "pickPixel needs the depth and triangle-ID buffers");
  if (camera.width != frame.width || camera.height != frame.height)
    throw Error(ErrorCode::InvalidArgument, "pickPixel: camera and frame sizes differ");
  if (!frame.contains(col, row)) return std::nullopt;
  const std::size_t i = frame.index(col, row);
  const std::uint32_t id = frame.triangleId[i];
  const double depth = frame.depth[i];
  if (id == kBackgroundId || depth >= 1.0) return std::nullopt;
  return SurfacePick{id, camera.unproject(col, row, depth), depth};
}

}  // namespace jz::render
