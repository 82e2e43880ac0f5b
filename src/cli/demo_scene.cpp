#include "cli/demo_scene.h"

namespace jz::cli {

scene::Scene demoScene(const std::filesystem::path& examplesDir) {
  scene::Scene s;
  s.meshPath = std::filesystem::absolute(examplesDir / "cgal_bull.obj");
  Camera& c = s.camera;
  c.width = 1280;
  c.height = 720;
  c.fovYDeg = 30;
  c.eye = {-0.9553, 0.2511, 1.0237};  // in front of the bull's face, slightly above
  c.target = {-0.3, 0.12, 0.15};
  c.up = {0, 1, 0};
  c.nearPlane = 0.2;
  c.farPlane = 3.0;
  // The two eyes on either side of the forehead: one placement (the bull's right eye, on the
  // left in this view) mirrored in the bull's plane of symmetry (scene/mirror.h).
  scene::Placement p;
  p.pattern = "eye1";
  p.anchor.pixel = scene::PixelAnchor{585, 285};
  p.scale = 0.075;
  p.params = {{"l_w", 0.13}, {"r_e", 0.12}};  // bolder than the defaults: read at a distance
  p.mirror = scene::MirrorSpec{};              // "auto": the most symmetric principal plane
  s.placements.push_back(p);
  return s;
}

}  // namespace jz::cli
