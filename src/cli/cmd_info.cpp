// jianzhi info MESH [--json]: the topology report of a mesh file as read (surface/topology.h
// over the file's own face list, defects from surface/mesh_defects.h).
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "io/mesh_io.h"
#include "surface/input_mesh.h"
#include "surface/topology.h"

namespace jz::cli {

void addInfoCommand(CLI::App& app) {
  struct Opts {
    std::string mesh;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("info", "Print a mesh's topology report: counts, defects, bounding box");
  cmd->add_option("mesh", o->mesh, "Mesh file (.obj .ply .off .stl)")->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o] {
    io::MeshReadInfo info;
    const surface::Mesh mesh = io::readMesh(o->mesh, &info);
    // The report is about the file: split copies welded back first.
    std::vector<Vec3> positions;
    std::vector<std::array<int, 3>> tris;
    surface::weldedGeometry(mesh, positions, tris);
    const surface::TopologyReport t = surface::analyzeTopology(tris);
    const std::size_t inward = info.inwardComponents;
    const Box3 b = mesh.bounds();
    const auto& d = info.defects;
    if (o->json) {
      nlohmann::json j;
      j["file"] = o->mesh;
      j["vertices"] = info.inputVertices;
      j["faces"] = info.inputFaces;
      j["boundary_loops"] = t.boundaryLoops;
      j["components"] = t.components;
      j["non_manifold_edges"] = d.nonManifoldEdges.size();
      j["non_manifold_vertices"] = d.nonManifoldVertices.size();
      j["degenerate_faces"] = d.degenerateFaces.size();
      j["duplicate_faces"] = d.duplicateFaces.size();
      j["zero_area_faces"] = d.zeroAreaFaces.size();
      j["inward_components"] = inward;
      j["bounding_box"] = {{"min", {b.lo.x, b.lo.y, b.lo.z}}, {"max", {b.hi.x, b.hi.y, b.hi.z}}};
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << o->mesh << "\n"
              << "  vertices              " << info.inputVertices << "\n"
              << "  faces                 " << info.inputFaces << " (triangles)\n"
              << "  boundary loops        " << t.boundaryLoops << "\n"
              << "  components            " << t.components << "\n"
              << "  non-manifold edges    " << d.nonManifoldEdges.size() << "\n"
              << "  non-manifold vertices " << d.nonManifoldVertices.size() << "\n"
              << "  degenerate faces      " << d.degenerateFaces.size() << " (repeated vertex)\n"
              << "  duplicate faces       " << d.duplicateFaces.size() << "\n"
              << "  zero-area faces       " << d.zeroAreaFaces.size() << "\n"
              << "  inside-out components " << inward
              << (inward ? " (closed, faces wound clockwise seen from outside: normals point in; flip them)\n" : "\n")
              << "  bounding box          [" << b.lo.x << ", " << b.lo.y << ", " << b.lo.z << "] - ["
              << b.hi.x << ", " << b.hi.y << ", " << b.hi.z << "]\n";
  });
}

}  // namespace jz::cli
