#include "geom2/cdt.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <unordered_map>

#include "core/error.h"

namespace jz::geom2 {
namespace {

// Exact predicates decide orientation and in-circle tests exactly; intersection points of
// crossing constraints are constructed in double precision (Exact_predicates_tag), which is
// all the precision the mesh can store anyway.
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// CGAL default-initializes the info member, which for a plain int leaves it indeterminate
// on vertices made at constraint intersections: wrap it so it starts at -1.
struct VertexInfo {
  int point = -1;  // first input point at this vertex, -1 for an intersection
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

CdtResult constrainedDelaunay(const CdtInput& input) {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  handles.reserve(input.points.size());
  Cdt::Face_handle hint;
  for (std::size_t i = 0; i < input.points.size(); ++i) {
    const Vec2& p = input.points[i];
    JZ_ASSERT(std::isfinite(p.x) && std::isfinite(p.y), "CDT: non-finite input point");
    Cdt::Vertex_handle v = cdt.insert(K::Point_2(p.x, p.y), hint);
    hint = v->face();
    // A duplicate point returns the existing vertex, which keeps the first index.
    if (v->info().point < 0) v->info().point = int(i);
    handles.push_back(v);
  }
  for (const auto& [a, b] : input.constraints) {
    JZ_ASSERT(a >= 0 && b >= 0 && std::size_t(a) < handles.size() && std::size_t(b) < handles.size(),
              "CDT: constraint index out of range");
    if (handles[a] != handles[b]) cdt.insert_constraint(handles[a], handles[b]);
  }
  CdtResult out;
  std::unordered_map<Cdt::Vertex_handle, int> index;
  index.reserve(cdt.number_of_vertices());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    index.emplace(v, int(out.vertices.size()));
    out.vertices.emplace_back(v->point().x(), v->point().y());
    out.sourcePoint.push_back(v->info().point);
  }
  out.pointVertex.reserve(handles.size());
  for (const auto& h : handles) out.pointVertex.push_back(index.at(h));
  out.triangles.reserve(cdt.number_of_faces());
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    out.triangles.push_back({index.at(f->vertex(0)), index.at(f->vertex(1)), index.at(f->vertex(2))});
  return out;
}

}  // namespace jz::geom2
