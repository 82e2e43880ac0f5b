// jianzhi pick MESH --pixel X,Y [camera options]: reverse projection of one pixel through the
// depth buffer; prints triangle, world point and depth.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/camera_options.h"
#include "cli/commands.h"
#include "cli/pipeline.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "render/reverse_projection.h"
#include "surface/triangle_geometry.h"

namespace jz::cli {

void addPickCommand(CLI::App& app) {
  struct Opts {
    std::string mesh, pixel;
    CameraOptions camera;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("pick", "Print the surface point under a pixel (depth-buffer reverse projection)");
  cmd->add_option("mesh", o->mesh, "Mesh file")->required();
  cmd->add_option("--pixel", o->pixel, "Pixel X,Y (column, row from the top)")->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  o->camera.add(*cmd);
  cmd->callback([o] {
    const surface::Mesh mesh = io::readMesh(o->mesh);
    const Camera cam = o->camera.resolve(mesh);
    std::istringstream is(o->pixel);
    double x = 0, y = 0;
    char c = 0;
    if (!(is >> x >> c >> y) || c != ',' || !is.eof())
      throw Error(ErrorCode::InvalidArgument, "--pixel: expected X,Y, got '" + o->pixel + "'");
    if (x < 0 || y < 0 || x >= cam.width || y >= cam.height)
      throw Error(ErrorCode::InvalidArgument, "--pixel: (" + o->pixel + ") is outside the " +
                                                  std::to_string(cam.width) + "x" + std::to_string(cam.height) + " viewport");
    Gpu gpu;
    gpu.renderer().upload(mesh.toSoup());
    render::RenderOptions ropt;
    ropt.parts.color = false;
    const render::Frame f = gpu.renderer().render(cam, ropt);
    const auto pick = render::pickPixel(f, cam, int(x), int(y));
    if (!pick)
      throw Error(ErrorCode::PixelOnBackground,
                  o->mesh + ": pixel (" + o->pixel + ") is on the background, not on the model");
    const auto p = mesh.facePositions(surface::FaceId(pick->triangle));
    Vec3 bary;
    surface::closestPointOnTriangle(pick->world, p[0], p[1], p[2], &bary);
    std::cout << std::setprecision(9);
    // Paste-ready for a scene file's "anchor", a curve point or a region's "seed".
    const std::string anchor = io::surfaceAnchorToJson({surface::FaceId(pick->triangle), bary}).dump();
    if (o->json) {
      std::cout << "{\"triangle\": " << pick->triangle << ", \"world\": [" << pick->world.x << ", "
                << pick->world.y << ", " << pick->world.z << "], \"depth\": " << pick->depth
                << ", \"barycentric\": [" << bary.x << ", " << bary.y << ", " << bary.z
                << "], \"anchor\": " << anchor << "}\n";
    } else {
      std::cout << "triangle " << pick->triangle << "\nworld " << pick->world.x << " " << pick->world.y
                << " " << pick->world.z << "\ndepth " << pick->depth << "\nbarycentric " << bary.x
                << " " << bary.y << " " << bary.z << "\nanchor " << anchor << "\n";
    }
  });
}

}  // namespace jz::cli
