#pragma once
// A mesh drawn in a look (view/look.h) on the lazily started GPU, as `render`, `apply --png`,
// `animate` and the Python module's `render` draw it: the surface or the paper shell, the
// look's background read once.
#include <memory>
#include <string>

#include "render/frame.h"
#include "render/lazy_gpu.h"
#include "render/mesh_renderer.h"
#include "surface/mesh.h"
#include "view/camera.h"
#include "view/look.h"

namespace jz::output {

/// The background image of look, or null when it has none. Throws jz::Error(IoError) naming
/// where it came from and the file ("look.background: bg.png: cannot read PNG ...").
std::shared_ptr<const render::BackgroundImage> loadBackground(const Look& look,
                                                              const std::string& origin = "look.background");

/// Uploads mesh to gpu's renderer as look draws it (the paper shell when look.thickness > 0).
void uploadLook(render::LazyGpu& gpu, const surface::Mesh& mesh, const Look& look);

/// Draws what uploadLook uploaded in look at camera into frame (colour only; frame's storage
/// reused). background: loadBackground(look), passed in so repeated frames read the file once.
void renderUploadedLook(render::LazyGpu& gpu, const Camera& camera, const Look& look,
                        const std::shared_ptr<const render::BackgroundImage>& background, render::Frame& frame);

/// uploadLook + renderUploadedLook.
render::Frame renderLook(render::LazyGpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                         const std::shared_ptr<const render::BackgroundImage>& background);

}  // namespace jz::output
