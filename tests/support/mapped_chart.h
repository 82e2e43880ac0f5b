#pragma once
// A chart of a whole (flat) test mesh whose uv is a given map of each vertex's position: tests
// build a known embedding, a known linear map or a known squeeze and check what is measured of it.
#include <cstddef>
#include <vector>

#include "param/chart.h"
#include "surface/mesh.h"

namespace jz::test {

/// Every face of `mesh` in one chart, vertex v at uv = map(position(v)); map: Vec3 -> Vec2.
template <typename Map>
param::Chart mappedChart(const surface::Mesh& mesh, Map map) {
  std::vector<surface::FaceId> faces(mesh.faceCount());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = surface::FaceId(f);
  param::Chart chart = param::Chart::fromFaces(mesh, faces);
  chart.uv.resize(chart.vertices.size());
  for (std::size_t v = 0; v < chart.vertices.size(); ++v) chart.uv[v] = map(mesh.position(chart.vertices[v]));
  return chart;
}

}  // namespace jz::test
