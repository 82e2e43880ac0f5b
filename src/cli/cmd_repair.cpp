// jianzhi repair MESH -o OUT.{obj,ply} [--json]: repair a mesh's defects (surface/mesh_repair.h)
// and write the result, atomically and never over the input. Prints what was changed (-v:
// where, in the input file's numbers) and what is left.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/log.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "surface/input_mesh.h"

namespace jz::cli {
namespace {

nlohmann::json countsJson(const surface::MeshRepairReport& r) {
  return {{"faces_with_repeated_vertex_removed", r.repeatedVertexFaces},
          {"duplicate_faces_removed", r.duplicateFaces},
          {"zero_area_faces_removed", r.zeroAreaFaces},
          {"faces_reoriented", r.reorientedFaces},
          {"non_manifold_edges_cut", r.edgesCut},
          {"non_manifold_vertices_split", r.verticesSplit},
          {"vertex_copies", r.vertexCopies},
          {"border_edges_stitched", r.edgesStitched},
          {"vertices_welded", r.verticesWelded},
          {"vertices_dropped", r.verticesDropped},
          {"faces_removed", r.facesRemoved},
          {"faces_added", r.facesAdded}};
}

nlohmann::json defectsJson(const surface::MeshDefects& d) {
  return {{"non_manifold_edges", d.nonManifoldEdges.size()},
          {"non_manifold_vertices", d.nonManifoldVertices.size()},
          {"degenerate_faces", d.degenerateFaces.size()},
          {"duplicate_faces", d.duplicateFaces.size()},
          {"zero_area_faces", d.zeroAreaFaces.size()}};
}

}  // namespace

void addRepairCommand(CLI::App& app) {
  struct Opts {
    std::string mesh, out;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "repair", "Repair a mesh's defects (duplicate and zero-area faces, non-manifold edges and vertices, "
                "orientation, open seams) and write the result; a clean mesh is written unchanged");
  cmd->add_option("mesh", o->mesh, "Mesh file (.obj .ply .off .stl)")->required();
  cmd->add_option("-o,--out", o->out, "Repaired mesh (.obj or .ply); never the input")->required();
  cmd->add_flag("--json", o->json, "Print the report as JSON");
  cmd->callback([o] {
    io::OutputSet outs({o->mesh});
    const std::size_t out = outs.add(o->out, {".obj", ".ply"}, "-o");
    io::MeshReadInfo info;
    io::MeshReadOptions ro;
    ro.repair = true;
    ro.log = false;
    const surface::Mesh mesh = io::readMesh(o->mesh, &info, ro);
    io::writeMesh(outs.temporary(out), mesh);
    outs.commit();
    const surface::MeshRepairReport& r = info.repair;
    std::vector<Vec3> positions;
    std::vector<std::array<int, 3>> tris;
    surface::weldedGeometry(mesh, positions, tris);
    // -v: where each repair was and what is left, on stdout with the summary line it details
    // (stderr only with --json, whose stdout is the JSON alone).
    const bool where = log::level() <= log::Level::Info;
    const std::string repairs =
        r.changed() ? o->mesh + ": repairs (vertex and face numbers of the input, from 1):\n" + r.listing() : "";
    const std::string left = info.defects.empty() ? ""
                                                  : o->out + ": left (vertex and face numbers of the output, from 1):\n" +
                                                        r.leftListing(positions, tris);
    auto detail = [](const std::string& text) {
      if (text.empty()) return;
      std::cout << text << (text.back() == '\n' ? "" : "\n");
    };
    if (o->json) {
      if (!repairs.empty()) log::info(repairs);
      if (!left.empty()) log::info(left);
      const nlohmann::json j = {{"file", o->mesh},
                                {"out", o->out},
                                {"changed", r.changed()},
                                {"repaired", countsJson(r)},
                                {"left", defectsJson(info.defects)},
                                {"vertices", {{"in", info.inputVertices}, {"out", positions.size()}}},
                                {"faces", {{"in", info.inputFaces}, {"out", tris.size()}}}};
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << o->mesh << ": " << r.summary() << (r.changed() && !where ? " (-v lists where)" : "") << "\n";
    if (where) detail(repairs);
    if (info.defects.empty())
      std::cout << "left: no defect\n";
    else
      std::cout << "left: " << info.defects.summary() << " (a cut that touches them is refused"
                << (where ? ")" : "; -v lists where)") << "\n";
    if (where) detail(left);
    std::cout << "wrote " << o->out << " (" << positions.size() << " vertices, " << tris.size() << " faces)\n";
  });
}

}  // namespace jz::cli
