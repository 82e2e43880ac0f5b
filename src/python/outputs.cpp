#include "python/outputs.h"

#include <utility>

#include "core/error.h"
#include "io/gltf_writer.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "render/look.h"
#include "trim/paper_shell.h"

namespace jz::python {

void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh, double thickness, double creaseDeg) {
  const std::string ext = path.extension().string();
  const bool gltf = ext == ".gltf" || ext == ".glb";
  if (!gltf && ext != ".obj" && ext != ".ply")
    throw Error(ErrorCode::InvalidArgument, path.string() + ": output mesh must end in .obj, .ply, .gltf or .glb");
  const surface::Mesh* out = &mesh;
  surface::Mesh shell;
  if (thickness > 0) {
    shell = trim::paperShell(mesh, {thickness});
    out = &shell;
  }
  if (gltf) {
    io::GltfOptions o;
    o.creaseDeg = creaseDeg;
    io::writeGltf(path, *out, o);
  } else {
    io::writeMesh(path, *out);
  }
}

std::shared_ptr<const render::BackgroundImage> loadBackground(const Look& look) {
  if (look.background.empty()) return nullptr;
  auto img = std::make_shared<render::BackgroundImage>();
  try {
    img->rgba = io::readPng(look.background, &img->width, &img->height);
  } catch (const Error& e) {
    throw Error(e.code(), std::string("look.background: ") + e.what());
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
  // Seen through a hole, the shell's walls are lit paper and its inner layer shows as the
  // inside (back faces), as on the surface alone; the rims are the surface's.
  TriangleSoup soup = trim::paperShell(mesh, {look.thickness}).toSoup();
  const std::size_t f = surfaceSoup.triangles.size();
  for (std::size_t i = f; i < 2 * f; ++i) std::swap(soup.triangles[i].y, soup.triangles[i].z);
  upload.rimSource = &surfaceSoup;
  gpu.renderer().upload(soup, upload);
}

render::Frame renderUploadedLook(render::LazyGpu& gpu, const Camera& camera, const Look& look,
                                 const std::shared_ptr<const render::BackgroundImage>& background) {
  render::RenderOptions opt = render::renderOptionsFor(look, camera.height);
  opt.parts.depth = false;
  opt.parts.triangleId = false;
  opt.backgroundImage = background;
  render::Frame frame;
  gpu.renderer().renderInto(camera, opt, frame);
  return frame;
}

}  // namespace jz::python
