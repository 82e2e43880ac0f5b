#include "output/look_frame.h"

#include <utility>

#include "core/error.h"
#include "io/png.h"
#include "render/look_settings.h"
#include "surface/paper_shell.h"

namespace jz::output {

std::shared_ptr<const render::BackgroundImage> loadBackground(const Look& look, const std::string& origin) {
  if (look.background.empty()) return nullptr;
  auto img = std::make_shared<render::BackgroundImage>();
  try {
    img->rgba = io::readPng(look.background, &img->width, &img->height);
  } catch (const Error& e) {
    throw Error(e.code(), origin + ": " + e.what());
  }
  return img;
}

void uploadLook(render::LazyGpu& gpu, const surface::Mesh& mesh, const Look& look) {
  const TriangleSoup surfaceSoup = mesh.toSoup();
  render::UploadOptions upload = render::uploadOptionsFor(look);
  if (look.thickness <= 0) {
    gpu.renderer().upload(surfaceSoup, upload);
    return;
  }
  // The shell, drawn with its inner layer turned back to the surface's orientation: seen
  // through a hole, the walls are lit paper and the inner layer shows as the inside (back
  // faces), as on the surface alone. The rims are the surface's.
  TriangleSoup soup = surface::paperShell(mesh, {look.thickness}).toSoup();
  const std::size_t f = surfaceSoup.triangles.size();
  for (std::size_t i = f; i < 2 * f; ++i) std::swap(soup.triangles[i].y, soup.triangles[i].z);
  upload.rimSource = &surfaceSoup;
  gpu.renderer().upload(soup, upload);
}

void renderUploadedLook(render::LazyGpu& gpu, const Camera& camera, const Look& look,
                        const std::shared_ptr<const render::BackgroundImage>& background, render::Frame& frame) {
  render::RenderOptions opt = render::renderOptionsFor(look, camera.height);
  opt.parts.depth = false;
  opt.parts.triangleId = false;
  opt.backgroundImage = background;
  gpu.renderer().renderInto(camera, opt, frame);
}

render::Frame renderLook(render::LazyGpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                         const std::shared_ptr<const render::BackgroundImage>& background) {
  uploadLook(gpu, mesh, look);
  render::Frame f;
  renderUploadedLook(gpu, camera, look, background, f);
  return f;
}

}  // namespace jz::output
