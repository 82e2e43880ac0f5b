// jianzhi pick MESH_OR_SCENE --pixel X,Y [--pixel X,Y ...] | --stroke "X,Y X,Y ..." [camera
// options]: reverse projection of pixels through the depth buffer, one render for all of them.
// One pixel prints its triangle, world point, depth and the anchor to paste; several print
// each and the "points" list of surface points to paste into a region's curve or boundary.
// A scene file gives its mesh and camera (camera options replace the camera, as in render).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/camera_options.h"
#include "cli/commands.h"
#include "cli/pipeline.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/scene_json.h"
#include "render/reverse_projection.h"
#include "surface/triangle_geometry.h"

namespace jz::cli {
namespace {

struct Picked {
  Vec2 pixel{0};
  render::SurfacePick pick;
  Vec3 bary{0};
};

Vec2 parsePixel(const std::string& text, const std::string& option, const Camera& cam) {
  std::istringstream is(text);
  double x = 0, y = 0;
  char c = 0;
  if (!(is >> x >> c >> y) || c != ',' || !is.eof() || !std::isfinite(x + y))
    throw Error(ErrorCode::InvalidArgument, option + ": expected X,Y, got '" + text + "'");
  if (x < 0 || y < 0 || x >= cam.width || y >= cam.height)
    throw Error(ErrorCode::InvalidArgument, option + ": (" + text + ") is outside the " + std::to_string(cam.width) +
                                                "x" + std::to_string(cam.height) + " viewport");
  return {x, y};
}

// The pixels of --pixel (each one X,Y) and --stroke (X,Y words, one argument or several).
std::vector<std::pair<std::string, std::string>> pixelWords(const std::vector<std::string>& pixels,
                                                            const std::vector<std::string>& stroke) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& p : pixels) out.emplace_back(p, "--pixel");
  for (const std::string& s : stroke) {
    std::istringstream is(s);
    for (std::string w; is >> w;) out.emplace_back(w, "--stroke");
  }
  return out;
}

}  // namespace

void addPickCommand(CLI::App& app) {
  struct Opts {
    std::string input;
    std::vector<std::string> pixels, stroke;
    CameraOptions camera;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "pick", "Print the surface points under pixels (depth-buffer reverse projection), ready to paste into a scene");
  cmd->add_option("input", o->input, "Mesh file, or a scene file (.json: its mesh and camera)")->required();
  cmd->add_option("--pixel", o->pixels, "Pixel X,Y (column, row from the top); repeat for several");
  cmd->add_option("--stroke", o->stroke, "Pixels X,Y X,Y ... of a stroke, in one argument or several");
  cmd->add_flag("--json", o->json, "Print JSON");
  o->camera.add(*cmd);
  cmd->callback([o, cmd] {
    const std::filesystem::path in = o->input;
    surface::Mesh mesh;
    Camera cam;
    if (io::lowerExtension(in) == ".json") {
      const scene::Scene s = io::readScene(in);
      mesh = io::readMesh(io::existingMeshPath(in, s));
      cam = s.camera;
      if (o->camera.given(*cmd)) cam = o->camera.resolve(mesh);
    } else {
      mesh = io::readMesh(in);
      cam = o->camera.resolve(mesh);
    }
    const auto words = pixelWords(o->pixels, o->stroke);
    if (words.empty()) throw Error(ErrorCode::InvalidArgument, "pick: give --pixel X,Y (repeatable) or --stroke \"X,Y X,Y ...\"");
    std::vector<Vec2> pixels;
    for (const auto& [w, option] : words) pixels.push_back(parsePixel(w, option, cam));
    render::LazyGpu gpu;
    gpu.renderer().upload(mesh.toSoup());
    render::RenderOptions ropt;
    ropt.parts.color = false;
    const render::Frame f = gpu.renderer().render(cam, ropt);
    std::vector<Picked> picked;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const auto pick = render::pickPixel(f, cam, int(pixels[i].x), int(pixels[i].y));
      if (!pick)
        throw Error(ErrorCode::PixelOnBackground,
                    o->input + ": " + (pixels.size() > 1 ? "point " + std::to_string(i) + ", " : "") + "pixel (" +
                        words[i].first + ") is on the background, not on the model");
      Picked p{pixels[i], *pick, Vec3(0)};
      const auto q = mesh.facePositions(surface::FaceId(pick->triangle));
      surface::closestPointOnTriangle(pick->world, q[0], q[1], q[2], &p.bary);
      picked.push_back(p);
    }
    // Paste-ready: a scene file's "anchor" or a region's "seed" for one point, a region's
    // "curve" or "boundary" for several.
    auto anchorOf = [](const Picked& p) {
      return io::surfaceAnchorToJson({surface::FaceId(p.pick.triangle), p.bary});
    };
    nlohmann::json points = nlohmann::json::array();
    for (const Picked& p : picked) points.push_back(anchorOf(p));
    std::cout << std::setprecision(9);
    if (o->json) {
      nlohmann::json all = nlohmann::json::array();
      for (const Picked& p : picked)
        all.push_back({{"pixel", {p.pixel.x, p.pixel.y}},
                       {"triangle", p.pick.triangle},
                       {"world", {p.pick.world.x, p.pick.world.y, p.pick.world.z}},
                       {"depth", p.pick.depth},
                       {"barycentric", {p.bary.x, p.bary.y, p.bary.z}},
                       {"anchor", anchorOf(p)}});
      nlohmann::json j = picked.size() == 1 ? all.front() : nlohmann::json{{"picks", all}, {"points", points}};
      j["camera"] = io::cameraToJson(cam);
      std::cout << j.dump() << "\n";
      return;
    }
    if (picked.size() == 1) {
      const Picked& p = picked.front();
      std::cout << "triangle " << p.pick.triangle << "\nworld " << p.pick.world.x << " " << p.pick.world.y << " "
                << p.pick.world.z << "\ndepth " << p.pick.depth << "\nbarycentric " << p.bary.x << " " << p.bary.y
                << " " << p.bary.z << "\nanchor " << anchorOf(p).dump() << "\n";
      return;
    }
    for (std::size_t i = 0; i < picked.size(); ++i) {
      const Picked& p = picked[i];
      std::cout << "point " << i << ": pixel " << p.pixel.x << "," << p.pixel.y << " triangle " << p.pick.triangle
                << " world " << p.pick.world.x << " " << p.pick.world.y << " " << p.pick.world.z << "\n";
    }
    std::cout << "points " << points.dump() << "\n";
  });
}

}  // namespace jz::cli
