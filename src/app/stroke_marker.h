#pragma once
// The marker of a drawn region (paper §4.2) whose pattern could not be laid out: no chart to
// draw the pattern in, so the surface along the drawn line (or boundary) is marked instead,
// the faces within half the strip's width of its samples, lifted a little along their normals.
#include <vector>

#include "app/face_locator.h"
#include "core/triangle_soup.h"
#include "surface/mesh.h"

namespace jz::app {

/// Faces of mesh within halfWidth of samples (points on or near mesh; locator over mesh).
TriangleSoup makeStrokeMarker(const surface::Mesh& mesh, const FaceLocator& locator,
                              const std::vector<Vec3>& samples, double halfWidth);

}  // namespace jz::app
