#pragma once
// What a session writes and draws, composed from io/, trim/ and render/ the way the command
// line's apply and render compose them: the cut mesh by extension (optionally the paper shell)
// and a frame of the mesh in a look.
#include <filesystem>
#include <memory>

#include "core/camera.h"
#include "core/look.h"
#include "render/frame.h"
#include "render/lazy_gpu.h"
#include "render/mesh_renderer.h"
#include "surface/mesh.h"

namespace jz::python {

/// .obj/.ply (io/mesh_io.h) or .gltf/.glb (io/gltf_writer.h); thickness > 0: the paper shell.
/// Throws jz::Error(InvalidArgument) for another extension.
void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh, double thickness, double creaseDeg);

/// The look's background image, or null without one. Throws jz::Error naming look.background.
std::shared_ptr<const render::BackgroundImage> loadBackground(const Look& look);

/// Uploads mesh as look draws it: the surface, or the paper shell (look.thickness > 0) with
/// its inner layer turned to the surface's orientation and the surface's rims.
void uploadLook(render::LazyGpu& gpu, const surface::Mesh& mesh, const Look& look);

/// Draws what uploadLook uploaded at camera (colour only).
render::Frame renderUploadedLook(render::LazyGpu& gpu, const Camera& camera, const Look& look,
                                 const std::shared_ptr<const render::BackgroundImage>& background);

}  // namespace jz::python
