#pragma once
// Whether a camera's near and far planes cut into the model it draws: a model nearer than the
// near plane shows as a rimless dark hole where it is clipped, which looks like a cutting bug.
// Scenes that leave the planes out have them fitted to the model (Camera::fitPlanes); scenes
// that give them are warned about, naming the frame.
#include <string>

#include "surface/mesh.h"
#include "view/camera.h"

namespace jz::cli {

/// camera as mesh is drawn with it: planes fitted to mesh's bounds from its eye when the
/// scene did not give them (camera.fitPlanes), else as given.
Camera drawingCamera(const Camera& camera, const surface::Mesh& mesh);

/// Why part of mesh in view is not drawn at camera: "the model crosses the camera's near
/// plane (near = 2.12; its nearest point in view is 1.05 from the eye): ...", the same for
/// the far plane; empty when nothing in view is clipped. A triangle counts when it meets the
/// view pyramid between the eye and the near plane, or beyond the far plane.
std::string clipProblem(const Camera& camera, const surface::Mesh& mesh);

/// drawingCamera, with a clipProblem warned about on stderr ("jianzhi: warning: WHAT: ...";
/// WHAT names the frame or output, may be empty).
Camera viewOf(const surface::Mesh& mesh, const Camera& camera, const std::string& what);

}  // namespace jz::cli
