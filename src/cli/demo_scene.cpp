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
  // left in this view) mirrored to the other side (scene/mirror.h). The bull turns its head,
  // so the body's principal planes are not the head's plane of symmetry: the plane is given,
  // the one that bisects the two eyes as they were placed by hand before.
  scene::Placement p;
  p.pattern = "eye1";
  p.anchor.pixel = scene::PixelAnchor{585, 285};
  p.scale = 0.075;
  p.params = {{"l_w", 0.13}, {"r_e", 0.12}};  // bolder than the defaults: read at a distance
  p.mirror = scene::MirrorSpec{scene::MirrorPlaneKind::Given, 0, Vec3(-0.3451, 0.1924, 0.2307), Vec3(0.5524, 0.1167, 0.8254)};
  s.placements.push_back(p);
  return s;
}

}  // namespace jz::cli
