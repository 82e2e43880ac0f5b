#include "python/scene_input.h"

#include <cmath>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/scene_json.h"
#include "python/python_error.h"
#include "surface/input_mesh.h"

namespace py = pybind11;

namespace jz::python {
namespace {

// Stands in for the arrays while the document goes through the scene reader (which wants a path).
constexpr const char* kArraysPlaceholder = "<arrays>";

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw keyedError(ErrorCode::InvalidArgument, origin, key, what);
}

bool isPathLike(const py::handle& h) {
  return py::isinstance<py::str>(h) || py::hasattr(h, "__fspath__");
}

std::string fsPath(const py::handle& h) {
  return py::str(py::module_::import("os").attr("fspath")(h)).cast<std::string>();
}

}  // namespace

std::string toJsonText(const py::handle& value) {
  // numpy scalars and arrays (a parameter set from an array element) become plain numbers.
  py::object json = py::module_::import("json");
  py::cpp_function plain([](py::handle o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    if (py::hasattr(o, "__fspath__")) return py::module_::import("os").attr("fspath")(o);
    throw py::type_error("not a JSON value: " + py::repr(o).cast<std::string>());
  });
  return json.attr("dumps")(value, py::arg("default") = plain, py::arg("allow_nan") = true).cast<std::string>();
}

// The reading itself; readSceneInput names the origin in its errors' key paths.
SceneInput readSceneInputAs(const py::handle& scene, bool meshRequired);

SceneInput readSceneInput(const py::handle& scene, bool meshRequired) {
  if (isPathLike(scene)) {
    const std::string file = fsPath(scene);
    return withOrigin(file, [&] { return readSceneInputAs(scene, meshRequired); });
  }
  return withOrigin("scene", [&] { return readSceneInputAs(scene, meshRequired); });
}

SceneInput readSceneInputAs(const py::handle& scene, bool meshRequired) {
  SceneInput in;
  if (isPathLike(scene)) {
    const std::filesystem::path file = fsPath(scene);
    in.origin = file.string();
    in.sceneFile = file;
    in.doc = io::readScene(file);
    in.meshFile = io::resolveMeshPath(file, in.doc);
    in.hasMesh = true;
    return in;
  }
  if (!py::isinstance<py::dict>(scene))
    throw py::type_error("scene must be the path of a scene file or a dict in the scene file's format, not " +
                         py::str(py::type::of(scene).attr("__name__")).cast<std::string>());
  in.origin = "scene";
  in.sceneFile = std::filesystem::current_path() / "scene";
  py::dict d = py::reinterpret_borrow<py::dict>(scene);
  py::dict shallow = d.attr("copy")();  // the arrays stay out of the JSON text
  if (d.contains("mesh")) {
    in.hasMesh = true;
    py::object mesh = d["mesh"];
    if (py::isinstance<py::dict>(mesh)) {
      in.meshArrays = true;
      shallow["mesh"] = kArraysPlaceholder;
    } else if (isPathLike(mesh)) {
      shallow["mesh"] = fsPath(mesh);
    }
  } else if (!meshRequired) {
    shallow["mesh"] = kArraysPlaceholder;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(toJsonText(shallow));
  } catch (const nlohmann::json::exception& e) {
    throw keyedError(ErrorCode::InvalidArgument, in.origin, "", std::string("(top level): not a JSON document: ") + e.what());
  }
  in.doc = io::sceneFromJson(j, in.origin);
  io::loadSvgDesigns(in.doc, in.sceneFile.parent_path(), in.origin);
  if (in.hasMesh && !in.meshArrays) in.meshFile = io::resolveMeshPath(in.sceneFile, in.doc);
  return in;
}

surface::Mesh loadBaseMesh(const SceneInput& in, const py::handle& scene) {
  if (in.meshFile) return io::readMesh(*in.meshFile);
  JZ_ASSERT(in.meshArrays, "a scene without a mesh has no base mesh");
  return meshFromArrays(py::reinterpret_borrow<py::dict>(scene)["mesh"], in.origin);
}

surface::Mesh meshFromArrays(const py::handle& mesh, const std::string& origin) {
  py::dict d = py::reinterpret_borrow<py::dict>(mesh);
  for (auto item : d) {
    const std::string k = py::str(item.first).cast<std::string>();
    if (k != "vertices" && k != "faces")
      fail(origin, "mesh." + k, "unknown key (expected one of: vertices, faces)");
  }
  if (!d.contains("vertices")) fail(origin, "mesh.vertices", "is required: an n x 3 array of coordinates");
  if (!d.contains("faces")) fail(origin, "mesh.faces", "is required: an m x 3 array of vertex indices");
  py::module_ np = py::module_::import("numpy");
  py::array v = np.attr("asarray")(d["vertices"]);
  py::array f = np.attr("asarray")(d["faces"]);
  const char vk = v.dtype().kind(), fk = f.dtype().kind();
  if (v.ndim() != 2 || v.shape(1) != 3 || (vk != 'f' && vk != 'i' && vk != 'u'))
    fail(origin, "mesh.vertices", "must be an n x 3 array of numbers");
  if (f.ndim() != 2 || f.shape(1) != 3 || (fk != 'i' && fk != 'u'))
    fail(origin, "mesh.faces", "must be an m x 3 array of integers (int32 or int64)");
  if (f.shape(0) == 0) fail(origin, "mesh.faces", "contains no faces");
  const auto vd = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  const auto fd = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(f);
  const std::size_t n = std::size_t(vd.shape(0)), m = std::size_t(fd.shape(0));
  std::vector<Vec3> positions(n);
  const double* pv = vd.data();
  for (std::size_t i = 0; i < n; ++i) {
    positions[i] = {pv[3 * i], pv[3 * i + 1], pv[3 * i + 2]};
    if (!std::isfinite(pv[3 * i]) || !std::isfinite(pv[3 * i + 1]) || !std::isfinite(pv[3 * i + 2]))
      fail(origin, "mesh.vertices[" + std::to_string(i) + "]", "has a coordinate that is not a finite number");
  }
  std::vector<std::array<int, 3>> triangles(m);
  const std::int64_t* pf = fd.data();
  for (std::size_t t = 0; t < m; ++t)
    for (int c = 0; c < 3; ++c) {
      const std::int64_t i = pf[3 * t + std::size_t(c)];
      if (i < 0 || std::uint64_t(i) >= n)
        fail(origin, "mesh.faces[" + std::to_string(t) + "]",
             "vertex index " + std::to_string(i) + " out of range (" + std::to_string(n) + " vertices)");
      triangles[t][std::size_t(c)] = int(i);
    }
  return surface::buildInputMesh(positions, triangles);
}

}  // namespace jz::python
