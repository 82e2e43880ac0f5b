// The Python module `jianzhi` (pybind11): the scene document and the incremental engine over
// numpy arrays, for scripts and the Blender add-on (blender/jianzhi_blender). Everything here is
// the command line's and the viewer's library; the module adds no format of its own: scenes are
// the scene file's dicts, errors are the command line's.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/output_set.h"
#include "io/pattern_json.h"
#include "io/png.h"
#include "io/scene_json.h"
#include "pattern/pattern_registry.h"
#include "python/python_error.h"
#include "python/scene_input.h"
#include "python/session.h"
#include "render/lazy_gpu.h"
#include "render/reverse_projection.h"
#include "surface/input_mesh.h"
#include "surface/triangle_geometry.h"

namespace py = pybind11;
using namespace jz;
using jz::python::Session;

namespace {

py::object fromJson(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// An RGBA frame as an (h, w, 4) uint8 array that owns the frame's pixels (no copy).
py::array frameArray(render::Frame f) {
  auto* pixels = new std::vector<std::uint8_t>(std::move(f.rgba));
  py::capsule owner(pixels, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
  return py::array_t<std::uint8_t>({py::ssize_t(f.height), py::ssize_t(f.width), py::ssize_t(4)}, pixels->data(),
                                   owner);
}

// Writes f to path (atomic, never over an input), or returns it as an array when path is None.
py::object frameOut(render::Frame f, const std::optional<std::filesystem::path>& path,
                    const std::vector<std::filesystem::path>& inputs) {
  if (!path) return frameArray(std::move(f));
  io::OutputSet outs(inputs);
  const std::size_t i = outs.add(*path, {".png"}, "path");
  io::writePng(outs.temporary(i), f.width, f.height, f.rgba);
  outs.commit();
  return py::none();
}

Vec3 point3(const py::handle& p, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      py::module_::import("numpy").attr("asarray")(p));
  if (!a || a.size() != 3) throw python::keyedError(ErrorCode::InvalidArgument, "", what, "must be 3 numbers");
  return {a.data()[0], a.data()[1], a.data()[2]};
}

std::vector<std::filesystem::path> inputsOf(const python::SceneInput& in) {
  std::vector<std::filesystem::path> v;
  if (in.origin != "scene") v.push_back(in.sceneFile);
  if (in.meshFile) v.push_back(*in.meshFile);
  return v;
}

py::dict pick(const py::handle& scene, const py::handle& pixel) {
  const python::SceneInput in = python::readSceneInput(scene, true);
  return python::withOrigin(in.origin, [&] {
    const surface::Mesh mesh = python::loadBaseMesh(in, scene);
    const Camera& cam = in.doc.camera;
    std::vector<double> xy;
    try {
      xy = pixel.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
    }
    if (xy.size() != 2) throw python::keyedError(ErrorCode::InvalidArgument, in.origin, "pixel", "must be (x, y)");
    const double x = xy[0], y = xy[1];
    char at[64];
    std::snprintf(at, sizeof at, "(%g, %g)", x, y);
    if (!(x >= 0 && y >= 0 && x < cam.width && y < cam.height))
      throw python::keyedError(ErrorCode::InvalidArgument, in.origin, "pixel",
                               std::string(at) + " is outside the camera's " + std::to_string(cam.width) + "x" +
                                   std::to_string(cam.height) + " viewport");
    // As `jianzhi pick`: the depth and triangle-ID readback under the pixel.
    render::LazyGpu gpu;
    gpu.renderer().upload(mesh.toSoup());
    render::RenderOptions ropt;
    ropt.parts.color = false;
    const render::Frame f = gpu.renderer().render(cam, ropt);
    const auto hit = render::pickPixel(f, cam, int(x), int(y));
    if (!hit)
      throw python::keyedError(ErrorCode::PixelOnBackground, in.origin, "",
                               std::string("pixel ") + at + " is on the background, not on the model");
    const auto p = mesh.facePositions(surface::FaceId(hit->triangle));
    Vec3 bary;
    surface::closestPointOnTriangle(hit->world, p[0], p[1], p[2], &bary);
    py::dict d;
    d["triangle"] = hit->triangle;
    d["world"] = py::make_tuple(hit->world.x, hit->world.y, hit->world.z);
    d["depth"] = hit->depth;
    d["barycentric"] = py::make_tuple(bary.x, bary.y, bary.z);
    d["anchor"] = fromJson(io::surfaceAnchorToJson({surface::FaceId(hit->triangle), bary}));
    return d;
  });
}

py::tuple readMesh(const std::filesystem::path& path) {
  const surface::Mesh mesh = python::withOrigin(path.string(), [&] { return io::readMesh(path); });
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;
  surface::weldedGeometry(mesh, positions, triangles);
  py::array_t<double> v({py::ssize_t(positions.size()), py::ssize_t(3)});
  py::array_t<std::int32_t> f({py::ssize_t(triangles.size()), py::ssize_t(3)});
  auto vv = v.mutable_unchecked<2>();
  auto ff = f.mutable_unchecked<2>();
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int c = 0; c < 3; ++c) vv(py::ssize_t(i), c) = positions[i][c];
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) ff(py::ssize_t(t), c) = triangles[t][std::size_t(c)];
  return py::make_tuple(v, f);
}

// The pattern's motif loops before composition (what the Blender tool draws while placing):
// pattern units, +y screen up at the anchor.
py::list patternOutline(const std::string& id, const py::handle& params) {
  pattern::ParamValues given;
  if (!params.is_none()) {
    if (!py::isinstance<py::dict>(params))
      throw python::keyedError(ErrorCode::InvalidArgument, "", "params", "must be a dict of parameter values");
    for (auto item : py::reinterpret_borrow<py::dict>(params)) {
      const std::string name = py::str(item.first).cast<std::string>();
      try {
        given[name] = item.second.cast<double>();
      } catch (const py::cast_error&) {
        throw python::keyedError(ErrorCode::InvalidArgument, "", "params." + name, "must be a number");
      }
    }
  }
  // The key each check is about, where the pattern library names none.
  const auto keyed = [](const char* key, const auto& f) {
    try {
      return f();
    } catch (Error& e) {
      if (e.context().keyPath().empty()) e.atKey(key);
      throw;
    }
  };
  const pattern::PatternInfo& info = keyed("pattern", [&]() -> const pattern::PatternInfo& { return pattern::patternInfo(id); });
  pattern::PatternInput in;
  in.params = keyed("params", [&] { return pattern::resolveParams(info, given); });
  const pattern::PatternBuild parts = keyed("pattern", [&] { return pattern::buildPatternParts(id, in); });
  py::list out;
  for (const geom2::Loop& loop : parts.loops) {
    py::array_t<double> a({py::ssize_t(loop.size()), py::ssize_t(2)});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < loop.size(); ++i) {
      w(py::ssize_t(i), 0) = loop[i].x;
      w(py::ssize_t(i), 1) = loop[i].y;
    }
    out.append(a);
  }
  return out;
}

using SessionClass = py::class_<Session>;

// The schema and mesh files.
void bindLibrary(py::module_& m) {
  m.def(
      "patterns", [](bool buildableRanges) { return fromJson(io::patternsJson(buildableRanges)); },
      py::arg("buildable_ranges") = true,
      R"(The pattern schema: what `jianzhi patterns --json` prints.

Returns a list of dicts, one per pattern: {"id", "title", "description", "points" ("none",
"stroke", "central-line" or "outline"), "needsRegion", "params": [{"name", "meaning", "unit",
"default", "min", "max", "integer"}], "constraints", "overlap_advice", "buildable_at_defaults"}.
buildable_ranges=False leaves out "buildable_at_defaults", whose search (a few hundred pattern
builds) is most of the call's cost: for a caller that needs only the parameter table.)");

  m.def("read_mesh", &readMesh, py::arg("path"),
        R"(Reads a mesh file (.obj .ply .off .stl) as jianzhi reads it: (vertices, faces) as new
arrays (float64 n x 3, int32 m x 3), the file's vertices in its order and one triangle per face
in its order (polygons fanned), so that face i is the face scene anchors call i.
Raises InputError (ParseError, IoError) naming the file.)");

  m.def("pattern_outline", &patternOutline, py::arg("pattern"), py::arg("params") = py::none(),
        R"(The pattern's motif loops before they are united: a list of k x 2 float64 arrays in
pattern units (model units at scale 1), the anchor at the origin, +x screen right and +y screen
up; loops may overlap. params: {name: value} (the schema's defaults for the rest). What a tool
draws while placing, without cutting. Raises InputError for an unknown pattern or parameter, a
value out of range, or a pattern that needs points or a region (crescent-bars, free-line, ...).)");
}

// Making a session and bringing it to a new document.
void bindSessionCut(SessionClass& cls) {
  cls.def(py::init([](const py::handle& scene, bool keepGoing) { return std::make_unique<Session>(scene, keepGoing); }),
           py::arg("scene"), py::arg("keep_going") = false,
           R"(Reads scene (a scene file's path or a dict in its format) and cuts it.

Relative paths in a dict (mesh, SVG designs, look.background) resolve against the current
folder, in a file against the file's folder. Raises jianzhi.Error naming the key.)")
      .def(
          "update",
          [](Session& s, const py::handle& scene, std::optional<bool> keepGoing) {
            s.update(scene, keepGoing);
            return s.lastUpdate();
          },
          py::arg("scene"), py::arg("keep_going") = py::none(),
          R"(Brings the cut mesh to a new document, cutting only what changed.

scene: a path or dict as for Session; its "mesh" may be left out (the session's is kept) and
must otherwise be the session's. Placements are matched by value: an edit of one placement
undoes and re-cuts it and the later ones its cut reaches; the rest stay (the engine's cost,
not a recompute). Strict mode: a placement that cannot be cut raises and the session stays as
it was. keep_going: None keeps the session's mode; another value switches it (and costs one
cut from scratch). Returns the statistics of last_update.)");
}

// The cut mesh as numpy views.
void bindSessionArrays(SessionClass& cls) {
  cls.def_property_readonly(
          "vertices",
          [](Session& s) {
            const auto snap = s.snapshot();
            return python::readOnlyView(snap, snap->vertices.data(), snap->vertexCount(), 3);
          },
          R"(The cut mesh's vertices, float64 n x 3: what `jianzhi apply -o x.obj` writes, bit for bit.

A read-only view of a snapshot taken once per change of the mesh: no copy. An update() that
changes the mesh makes a new snapshot; arrays taken before stay valid and keep the old mesh.)")
      .def_property_readonly(
          "faces",
          [](Session& s) {
            const auto snap = s.snapshot();
            return python::readOnlyView(snap, snap->faces.data(), snap->faceCount(), 3);
          },
          R"(The cut mesh's triangles, int32 m x 3 indices into vertices (a read-only view, as vertices).)")
      .def_property_readonly(
          "face_source",
          [](Session& s) {
            const auto snap = s.snapshotWithSources();
            return python::readOnlyView(snap, snap->faceSource.data(), snap->faceCount(), 1);
          },
          R"(Per face of faces, the base mesh face it lies in (int32, read-only view).)")
      .def_property_readonly(
          "rim",
          [](Session& s) {
            const auto snap = s.snapshot();
            const auto& rim = snap->rimVertices();
            return python::readOnlyView(snap, rim.data(), rim.size(), 1);
          },
          R"(Per vertex of vertices, 1 where it lies on an edge of one face only (the rim of a hole
or an open border: what the paper look outlines in gold), else 0 (uint8, read-only view).)")
      .def_property_readonly(
          "edges",
          [](Session& s) {
            const auto snap = s.snapshot();
            const auto& e = snap->edges();
            return python::readOnlyView(snap, e.data(), e.size() / 2, 2);
          },
          R"(The cut mesh's undirected edges, int32 E x 2 (the smaller vertex first; read-only view,
made on first use per snapshot).)")
      .def_property_readonly(
          "corner_edges",
          [](Session& s) {
            const auto snap = s.snapshot();
            const auto& e = snap->cornerEdges();
            return python::readOnlyView(snap, e.data(), snap->faceCount(), 3);
          },
          R"(Per face corner k, the index into edges of the edge from corner k to corner k + 1
(int32 m x 3, read-only view): what Blender's loops call their edge.)")
      .def(
          "live_arrays",
          [](Session& s) {
            const auto snap = s.liveSnapshot();
            const auto& e = snap->edges();
            return py::make_tuple(python::readOnlyView(snap, snap->vertices.data(), snap->vertexCount(), 3),
                                  python::readOnlyView(snap, snap->faces.data(), snap->faceCount(), 3),
                                  python::readOnlyView(snap, e.data(), e.size() / 2, 2),
                                  python::readOnlyView(snap, snap->cornerEdges().data(), snap->faceCount(), 3));
          },
          R"(The cut mesh in the engine's own order, read straight off its live mesh without the
compaction vertices and faces cost: (vertices n x 3 float64, faces m x 3 int32, edges E x 2 int32,
corner_edges m x 3 int32), read-only views, made once per change of the mesh. The same
triangles as vertices/faces, bit for bit, in another order (so face_source does not apply to
it; live_face_source does): for a copy rebuilt at every edit, such as the Blender add-on's mesh.)")
      .def(
          "live_face_source",
          [](Session& s) {
            const auto snap = s.liveSnapshot();
            return python::readOnlyView(snap, snap->faceSource.data(), snap->faceCount(), 1);
          },
          R"(Per face of live_arrays' faces, the base mesh face it lies in (int32, read-only view of
the same snapshot): what carries a base face's attributes (UVs, smooth shading) onto the cut.)")
      .def(
          "live_vertex_source",
          [](Session& s) {
            const auto snap = s.liveSnapshot();
            return python::readOnlyView(snap, snap->vertexSource.data(), snap->vertexCount(), 1);
          },
          R"(Per vertex of live_arrays' vertices, the base mesh vertex it is, or -1 for a vertex a cut
made (int32, read-only view of the same snapshot).)");
}

// What the last cut did, per placement.
void bindSessionStatus(SessionClass& cls) {
  cls.def_property_readonly("anchors", &Session::anchors,
                             R"(Per document placement its anchor on the base mesh as cut, {"face", "barycentric"}
(pixel anchors resolved through the camera), or None.)")
      .def_property_readonly("status", &Session::status,
                             R"(Per document placement a dict: {"cut": bool, "error": message or None,
"report": {"loops", "region_faces", "k", "pattern_radius", "pattern_area", "hole_area",
"area_ratio", "chart", "min_scale", "max_scale", "max_anisotropy", "region_share", "note"} or
None when not cut, "partner_report" (a mirrored entry's partner) and "mirror_plane"}.)")
      .def_property_readonly("last_update", &Session::lastUpdate,
                             R"(What the last cut did: {"undone", "recut", "kept", "failed_kept", "ms"}.)")
      .def_property_readonly("keep_going", &Session::keepGoing, "Whether placements that cannot be cut are skipped.")
      .def("__len__", &Session::placementCount, "The number of placements of the document.");
}

// Files, frames and points on the base mesh.
void bindSessionOutputs(SessionClass& cls) {
  cls.def("export", &Session::exportMesh, py::arg("path"), py::arg("thickness") = py::none(),
           R"(Writes the cut mesh to path by its extension: .obj, .ply, .gltf or .glb.

thickness > 0 writes the solid paper shell of that thickness (model units); None takes the
document's look. Atomic; refuses to write over the scene or its mesh. Returns the path.)")
      .def("export_cut_svgs", &Session::exportCutSvgs, py::arg("folder"), py::arg("mm_per_unit") = 1.0,
           R"(Writes one cut file per cut placement into folder (placement_NN_PATTERN.svg, cut and
score layers), as `jianzhi apply --svg`. folder: an existing folder or a new one in an existing
folder. Returns the paths written.)")
      .def(
          "render",
          [](Session& s, std::optional<std::filesystem::path> path) {
            render::Frame f = s.render();
            return frameOut(std::move(f), path, {});
          },
          py::arg("path") = py::none(),
          R"(Renders the cut mesh at the document's camera in its look (Vulkan; lavapipe headless).

path: a .png to write (returns None), or None: returns the frame as an (h, w, 4) uint8 RGBA array.)")
      .def(
          "closest_anchor", [](const Session& s, const py::handle& p) { return s.closestAnchor(point3(p, "point")); },
          py::arg("point"),
          R"(The surface anchor of the base mesh nearest point (x, y, z):
{"face", "barycentric", "distance"}, ready for a placement's "anchor" (without "distance").)")
      .def(
          "anchor_point",
          [](const Session& s, const py::dict& anchor) {
            if (!anchor.contains("face")) throw python::keyedError(ErrorCode::InvalidArgument, "", "anchor", "needs \"face\"");
            const long face = anchor["face"].cast<long>();
            if (face < 0 || std::size_t(face) >= s.base().faceCount())
              throw python::keyedError(ErrorCode::InvalidArgument, "", "anchor.face",
                                       std::to_string(face) + " is not a face of the base mesh");
            const Vec3 b = anchor.contains("barycentric") ? point3(anchor["barycentric"], "anchor.barycentric") : Vec3(1.0 / 3);
            const Vec3 p = s.base().pointAt(surface::FaceId(face), b);
            return py::make_tuple(p.x, p.y, p.z);
          },
          py::arg("anchor"),
          R"(The point (x, y, z) of the base mesh an anchor {"face", "barycentric"} names. The
barycentric coordinates are relative to the face's corners in jianzhi's order, which may be a
rotation of the order the mesh file lists them in: use this (or closest_anchor) rather than
weighting the file's corners.)");
}

// Whole-scene functions, as the command line's pick and render.
void bindSceneFunctions(py::module_& m) {
  m.def("pick", &pick, py::arg("scene"), py::arg("pixel"),
        R"(The surface point under pixel (x, y) of the scene's camera, as `jianzhi pick` finds it.

Returns {"triangle", "world", "depth", "barycentric", "anchor"}; "anchor" is paste-ready for a
placement ({"face", "barycentric"}). Raises InputError on the background.)");

  m.def(
      "render",
      [](const py::handle& scene, std::optional<std::filesystem::path> path, bool keepGoing) {
        const python::SceneInput in = python::readSceneInput(scene, true);
        Session s(scene, keepGoing);
        render::Frame f = python::withOrigin(in.origin, [&] { return s.render(); });
        return frameOut(std::move(f), path, inputsOf(in));
      },
      py::arg("scene"), py::arg("path") = py::none(), py::arg("keep_going") = false,
      R"(Cuts scene and renders it at its camera in its look, as `jianzhi render SCENE`.

path: a .png to write (returns None), or None: returns an (h, w, 4) uint8 RGBA array.)");
}

}  // namespace

PYBIND11_MODULE(jianzhi, m) {
  m.doc() = R"(jianzhi: parametric Chinese paper-cut patterns cut into 3D meshes as real holes.

The same library as the `jianzhi` command line and viewer. A scene is the path of a scene file
or a dict in the scene file's format (README, "Scene files"); its "mesh" may be a path or
{"vertices": V, "faces": F} with numpy arrays (float64 n x 3, int32/int64 m x 3).

    import jianzhi
    s = jianzhi.Session("examples/bull.scene.json")
    s.vertices, s.faces          # the cut mesh (read-only numpy views)
    doc["placements"][0]["scale"] = 1.2
    s.update(doc)                # re-cuts only what the edit reaches

Errors raise jianzhi.Error (InputError, EnvironmentFailure, InternalError) with the command
line's message, the key path it names (e.key), and its class and exit status.)";
  m.attr("__version__") = JZ_VERSION;
  python::registerErrors(m);
  bindLibrary(m);
  SessionClass cls(m, "Session", R"(A base mesh and the incremental engine cutting a document into it.

Session(scene, keep_going=False) reads the scene (path or dict) and its mesh and cuts every
placement. Strict by default: the first placement that cannot be cut raises and nothing is
made; keep_going=True cuts the others and reports it in status.)");
  bindSessionCut(cls);
  bindSessionArrays(cls);
  bindSessionStatus(cls);
  bindSessionOutputs(cls);
  bindSceneFunctions(m);
}
