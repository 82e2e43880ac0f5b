#include "geom2/cdt.h"

// The exact path, and the dispatch to the split one (split_cdt.cpp). Crossing pattern and
// chart edges meet at exact intersections (reviewed: with inexact constructions CGAL snaps a
// crossing onto a nearby vertex and reroutes the pattern edge through it, giving holes of the
// wrong shape). The plus_2 hierarchy is what CGAL recommends for intersecting constraints,
// and its contexts give us the tags per edge.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <unordered_map>

#include "core/error.h"
#include "geom2/boolean.h"
#include "geom2/split_cdt.h"

namespace jz::geom2 {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
// CGAL default-initializes the info member, which for a plain int leaves it indeterminate
// on vertices made at constraint intersections: wrap it so it starts at -1.
struct VertexInfo {
  int point = -1;  // first input point at this vertex, -1 for an intersection
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;
using CdtPlus = CGAL::Constrained_triangulation_plus_2<Cdt>;

CdtResult exactConstrainedDelaunay(const CdtInput& input) {
  CdtPlus cdt;
  std::vector<CdtPlus::Vertex_handle> handles;
  handles.reserve(input.points.size());
  CdtPlus::Face_handle hint;
  for (std::size_t i = 0; i < input.points.size(); ++i) {
    const Vec2& p = input.points[i];
    CdtPlus::Vertex_handle v = cdt.insert(K::Point_2(p.x, p.y), hint);
    hint = v->face();
    // A duplicate point returns the existing vertex, which keeps the first index.
    if (v->info().point < 0) v->info().point = int(i);
    handles.push_back(v);
  }
  std::map<CdtPlus::Constraint_id, std::uint32_t> tagOf;
  for (std::size_t c = 0; c < input.constraints.size(); ++c) {
    const auto [a, b] = input.constraints[c];
    if (handles[a] == handles[b]) continue;
    const CdtPlus::Constraint_id id = cdt.insert_constraint(handles[a], handles[b]);
    tagOf[id] |= input.tags.empty() ? 0u : input.tags[c];
  }

  CdtResult out;
  std::unordered_map<CdtPlus::Vertex_handle, int> index;
  index.reserve(cdt.number_of_vertices());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    index.emplace(v, int(out.vertices.size()));
    out.vertices.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
    out.sourcePoint.push_back(v->info().point);
  }
  out.pointVertex.reserve(handles.size());
  for (const auto& h : handles) out.pointVertex.push_back(index.at(h));
  out.intact.reserve(input.constraints.size());
  for (const auto& [a, b] : input.constraints)
    out.intact.push_back(handles[a] == handles[b] || cdt.is_edge(handles[a], handles[b]));

  // Parity flood from the outside: crossing a constrained edge toggles the tags of the input
  // constraints it belongs to (odd count per tag).
  auto edgeTags = [&](CdtPlus::Face_handle f, int i) -> std::uint32_t {
    if (!cdt.is_constrained(CdtPlus::Edge(f, i))) return 0;
    const auto va = f->vertex(CdtPlus::cw(i)), vb = f->vertex(CdtPlus::ccw(i));
    std::uint32_t t = 0;
    for (auto it = cdt.contexts_begin(va, vb); it != cdt.contexts_end(va, vb); ++it) {
      auto ctx = *it;
      const auto found = tagOf.find(ctx.id());
      if (found != tagOf.end()) t ^= found->second;
    }
    return t;
  };
  std::unordered_map<CdtPlus::Face_handle, std::uint32_t> parity;
  parity.reserve(cdt.number_of_faces() * 2);
  std::deque<CdtPlus::Face_handle> queue;
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if (cdt.is_infinite(f)) {
      parity.emplace(f, 0u);
      queue.push_back(f);
    }
  while (!queue.empty()) {
    const CdtPlus::Face_handle f = queue.front();
    queue.pop_front();
    const std::uint32_t pf = parity.at(f);
    for (int i = 0; i < 3; ++i) {
      const CdtPlus::Face_handle g = f->neighbor(i);
      if (parity.count(g)) continue;
      parity.emplace(g, pf ^ edgeTags(f, i));
      queue.push_back(g);
    }
  }

  out.triangles.reserve(cdt.number_of_faces());
  out.parity.reserve(cdt.number_of_faces());
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    out.triangles.push_back({index.at(f->vertex(0)), index.at(f->vertex(1)), index.at(f->vertex(2))});
    out.parity.push_back(parity.at(f));
  }
  out.method = CdtMethod::Exact;
  return out;
}

}  // namespace

CdtResult constrainedDelaunay(const CdtInput& input, CdtMethod method) {
  JZ_ASSERT(input.tags.empty() || input.tags.size() == input.constraints.size(),
            "CDT: one tag per constraint");
  for (const Vec2& p : input.points) {
    JZ_ASSERT(std::isfinite(p.x) && std::isfinite(p.y), "CDT: non-finite input point");
    // Same bound as the Booleans' (boolean.h): CGAL's filters overflow beyond it.
    if (!inExactRange(p))
      throw Error(ErrorCode::InvalidArgument, "CDT: point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                                  ") lies too far out to triangulate exactly (" + kExactRangeText + ")");
  }
  for (const auto& [a, b] : input.constraints)
    JZ_ASSERT(a >= 0 && b >= 0 && std::size_t(a) < input.points.size() && std::size_t(b) < input.points.size(),
              "CDT: constraint index out of range");
  if (method != CdtMethod::Exact) {
    if (std::optional<CdtResult> split = splitConstrainedDelaunay(input)) return std::move(*split);
    if (method == CdtMethod::Split) {
      CdtResult refused;
      refused.method = CdtMethod::Split;
      return refused;
    }
  }
  return exactConstrainedDelaunay(input);
}

}  // namespace jz::geom2
