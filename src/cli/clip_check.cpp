#include "cli/clip_check.h"

#include "core/number_text.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace jz::cli {
namespace {

// A point in the camera's frame: x right, y up, z the depth along the view direction.
struct ViewFrame {
  Vec3 eye, right, up, forward;
  double tanX = 0, tanY = 0;
  explicit ViewFrame(const Camera& c)
      : eye(c.eye), right(glm::normalize(glm::cross(c.forward(), c.up))), up(c.screenUp()), forward(c.forward()) {
    tanY = std::tan(glm::radians(c.fovYDeg) / 2);
    tanX = tanY * c.aspect();
  }
  [[nodiscard]] Vec3 operator()(const Vec3& p) const {
    const Vec3 d = p - eye;
    return {glm::dot(d, right), glm::dot(d, up), glm::dot(d, forward)};
  }
};

// Whether the segment a-b, on the plane z = plane, passes through the view window there.
bool segmentInWindow(const Vec3& a, const Vec3& b, double halfW, double halfH) {
  double t0 = 0, t1 = 1;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {-halfW - a.x, -halfH - a.y}, hi[2] = {halfW - a.x, halfH - a.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (lo[k] > 0 || hi[k] < 0) return false;
      continue;
    }
    double u = lo[k] / d[k], v = hi[k] / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

// Whether triangle q (view frame) meets the plane z = plane inside the view window.
bool crossesInView(const std::array<Vec3, 3>& q, double plane, double tanX, double tanY) {
  std::vector<Vec3> hits;
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = q[std::size_t(i)];
    const Vec3& b = q[std::size_t((i + 1) % 3)];
    if ((a.z - plane) * (b.z - plane) > 0 || a.z == b.z) continue;
    const double t = (plane - a.z) / (b.z - a.z);
    hits.push_back(a + t * (b - a));
  }
  if (hits.size() < 2) return false;
  return segmentInWindow(hits[0], hits[1], plane * tanX, plane * tanY);
}

bool inPyramid(const Vec3& v, double tanX, double tanY) {
  return v.z > 0 && std::abs(v.x) <= v.z * tanX && std::abs(v.y) <= v.z * tanY;
}

std::string num(double v) { return formatNumber(v, 3); }

}  // namespace

Camera viewOf(const surface::Mesh& mesh, const Camera& camera, const std::string& what) {
  const Camera c = drawingCamera(camera, mesh);
  if (const std::string why = clipProblem(c, mesh); !why.empty())
    std::cerr << "jianzhi: warning: " << (what.empty() ? "" : what + ": ") << why << "\n";
  return c;
}

Camera drawingCamera(const Camera& camera, const surface::Mesh& mesh) {
  return camera.fitPlanes ? camera.withPlanesFitting(mesh.bounds()) : camera;
}

std::string clipProblem(const Camera& camera, const surface::Mesh& mesh) {
  const ViewFrame view(camera);
  bool nearCut = false, farCut = false;
  double nearest = std::numeric_limits<double>::max(), farthest = 0;  // of what is in view
  for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
    if (mesh.isDeleted(surface::FaceId(f))) continue;
    const auto p = mesh.facePositions(surface::FaceId(f));
    const std::array<Vec3, 3> q = {view(p[0]), view(p[1]), view(p[2])};
    for (const Vec3& v : q)
      if (inPyramid(v, view.tanX, view.tanY)) nearest = std::min(nearest, v.z), farthest = std::max(farthest, v.z);
    if (!nearCut) {
      nearCut = crossesInView(q, camera.nearPlane, view.tanX, view.tanY);
      for (const Vec3& v : q) nearCut |= inPyramid(v, view.tanX, view.tanY) && v.z < camera.nearPlane;
    }
    if (!farCut) {
      farCut = crossesInView(q, camera.farPlane, view.tanX, view.tanY);
      for (const Vec3& v : q) farCut |= inPyramid(v, view.tanX, view.tanY) && v.z > camera.farPlane;
    }
  }
  std::string out;
  if (nearCut)
    out = "the model crosses the camera's near plane (near = " + num(camera.nearPlane) +
          (nearest < camera.nearPlane ? "; its nearest point in view is " + num(nearest) + " from the eye" : "") +
          "): the part nearer than the plane is not drawn; set camera.near below that, or leave "
          "camera.near and camera.far out of the scene to have them fitted to the model";
  if (farCut)
    out += std::string(out.empty() ? "" : "; ") + "the model reaches past the camera's far plane (far = " +
           num(camera.farPlane) +
           (farthest > camera.farPlane ? "; its farthest point in view is " + num(farthest) + " from the eye" : "") +
           "): set camera.far above that, or leave camera.near and camera.far out of the scene";
  return out;
}

}  // namespace jz::cli
