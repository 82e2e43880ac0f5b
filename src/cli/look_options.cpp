#include "cli/look_options.h"

#include <cmath>

#include "cli/choice_option.h"
#include "cli/stroke_overlay.h"
#include "core/error.h"
#include "io/gltf_writer.h"
#include "io/mesh_io.h"
#include "io/png.h"
#include "render/look.h"
#include "trim/paper_shell.h"

namespace jz::cli {

void LookOptions::add(CLI::App& cmd, const std::string& thicknessHelp) {
  cmd.add_option("--look", style, "paper (rims outlined, a distinct inside) | flat2d (flat paper "
                                  "red over a background, holes show it) | shaded");
  cmd.add_option("--background", background, "PNG behind the model and seen through holes");
  cmd.add_flag("--outline", outline, "Draw the rims of holes (default for --look paper)");
  cmd.add_flag("--no-outline", noOutline, "Do not draw the rims of holes");
  cmd.add_flag("--silhouette", silhouette,
               "Outline the model where it meets the background (default for --look flat2d with "
               "--outline, where it outlines the cuts too)");
  cmd.add_flag("--no-silhouette", noSilhouette, "Do not outline the model against the background");
  cmd.add_option("--thickness", thickness, thicknessHelp);
  cmd.add_option("--crease", creaseDeg, "Smooth-shading crease angle in degrees (default: the scene look's, else 40)");
}

Look LookOptions::resolve(const Look& fromScene) const {
  Look look = fromScene;
  if (!style.empty()) {
    const auto s = lookStyleFromString(style);
    if (!s)
      throw Error(ErrorCode::InvalidArgument, notOneOf("--look", style, {"paper", "flat2d", "shaded"}));
    look.style = *s;
  }
  if (!background.empty()) look.background = background;
  if (outline && noOutline)
    throw Error(ErrorCode::InvalidArgument, "--outline and --no-outline: choose one");
  if (outline) look.outline = true;
  if (noOutline) look.outline = false;
  if (silhouette && noSilhouette)
    throw Error(ErrorCode::InvalidArgument, "--silhouette and --no-silhouette: choose one");
  if (silhouette) look.silhouette = true;
  if (noSilhouette) look.silhouette = false;
  // A negative value is refused, not read as "unset": an option given is never ignored.
  if (thickness) {
    if (!(*thickness >= 0 && std::isfinite(*thickness)))
      throw Error(ErrorCode::InvalidArgument, "--thickness: must be a finite number >= 0");
    look.thickness = *thickness;
  }
  if (creaseDeg) {
    if (!(*creaseDeg >= 0 && *creaseDeg <= 180))
      throw Error(ErrorCode::InvalidArgument, "--crease: must be in [0, 180]");
    look.creaseDeg = *creaseDeg;
  }
  return look;
}

std::string LookOptions::drawingOnlyOptionGiven() const {
  if (!style.empty()) return "--look";
  if (!background.empty()) return "--background";
  if (outline) return "--outline";
  if (noOutline) return "--no-outline";
  if (silhouette) return "--silhouette";
  if (noSilhouette) return "--no-silhouette";
  return "";
}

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

void uploadLook(Gpu& gpu, const surface::Mesh& mesh, const Look& look) {
  const TriangleSoup surfaceSoup = mesh.toSoup();
  render::UploadOptions upload = render::uploadOptionsFor(look);
  if (look.thickness <= 0) {
    gpu.renderer().upload(surfaceSoup, upload);
  } else {
    // The shell, drawn with its inner layer turned back to the surface's orientation: seen
    // through a hole, the walls are lit paper and the inner layer shows as the inside (back
    // faces), as on the surface alone. The rims are the surface's.
    TriangleSoup soup = trim::paperShell(mesh, {look.thickness}).toSoup();
    const std::size_t f = surfaceSoup.triangles.size();
    for (std::size_t i = f; i < 2 * f; ++i) std::swap(soup.triangles[i].y, soup.triangles[i].z);
    upload.rimSource = &surfaceSoup;
    gpu.renderer().upload(soup, upload);
  }
}

void renderUploadedLook(Gpu& gpu, const Camera& camera, const Look& look,
                        const std::shared_ptr<const render::BackgroundImage>& background,
                        render::Frame& frame) {
  render::RenderOptions opt = render::renderOptionsFor(look, camera.height);
  opt.parts.depth = false;
  opt.parts.triangleId = false;
  opt.backgroundImage = background;
  gpu.renderer().renderInto(camera, opt, frame);
}

render::Frame renderLook(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera,
                         const Look& look,
                         const std::shared_ptr<const render::BackgroundImage>& background) {
  uploadLook(gpu, mesh, look);
  render::Frame f;
  renderUploadedLook(gpu, camera, look, background, f);
  return f;
}

void renderLookToPng(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                     const std::shared_ptr<const render::BackgroundImage>& background,
                     const std::filesystem::path& png, const StrokeMarks* marks) {
  render::Frame f = renderLook(gpu, mesh, camera, look, background);
  if (marks) drawStrokeMarks(f, camera, *marks);
  io::writePng(png, f.width, f.height, f.rgba);
}

void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh, double thickness,
                  double creaseDeg) {
  const std::string ext = path.extension().string();
  const bool gltf = ext == ".gltf" || ext == ".glb";
  if (!gltf && ext != ".obj" && ext != ".ply")
    throw Error(ErrorCode::InvalidArgument,
                path.string() + ": output mesh must end in .obj, .ply, .gltf or .glb");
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

}  // namespace jz::cli
