#pragma once
// jianzhi.Session: one base mesh and the incremental engine over it (scene/scene_cutter.h, what
// `jianzhi apply` and the viewer cut with). update() brings the cut mesh to a new document,
// re-cutting only the placements the edit reaches; the cut mesh is handed out as snapshots
// (MeshSnapshot) that numpy arrays view without copying.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "python/scene_input.h"
#include "render/frame.h"
#include "render/lazy_gpu.h"
#include "scene/scene_cutter.h"

namespace jz::python {

/// The cut mesh as written out (`jianzhi apply -o x.obj`): welded vertices (surface::
/// weldedGeometry of Engine::exportMesh) and triangles. What else is derived from them is
/// made on first use: most updates are read for vertices and faces alone.
struct MeshSnapshot {
  std::vector<double> vertices;         // 3 per vertex
  std::vector<std::int32_t> faces;      // 3 per face
  [[nodiscard]] std::size_t vertexCount() const { return vertices.size() / 3; }
  [[nodiscard]] std::size_t faceCount() const { return faces.size() / 3; }

  /// 1 per face: the base face it lies in (Session fills it while the snapshot is current).
  mutable std::vector<std::int32_t> faceSource;
  mutable bool faceSourceMade = false;
  /// Session::liveSnapshot only, 1 per vertex: the base mesh vertex it is, -1 for one a cut made.
  std::vector<std::int32_t> vertexSource;
  /// 1 per vertex: 1 on an edge that one face alone uses (a hole's rim, an open border;
  /// surface/boundary_edges.h, what the paper look outlines).
  const std::vector<std::uint8_t>& rimVertices() const;
  /// The undirected edges (2 vertex indices each, the smaller first) and, per face corner k,
  /// the edge from corner k to corner k + 1 (what Blender's loops name).
  const std::vector<std::int32_t>& edges() const;
  const std::vector<std::int32_t>& cornerEdges() const;

 private:
  mutable std::vector<std::uint8_t> rim_;
  mutable bool rimMade_ = false;
  mutable std::vector<std::int32_t> edges_, cornerEdges_;
  mutable bool edgesMade_ = false;
  void makeEdges() const;
};

class Session {
 public:
  Session(const pybind11::handle& scene, bool keepGoing);
  void update(const pybind11::handle& scene, std::optional<bool> keepGoing);

  /// The snapshot of the live mesh now (made once per engine revision).
  std::shared_ptr<const MeshSnapshot> snapshot();
  /// snapshot() with its face sources made.
  std::shared_ptr<const MeshSnapshot> snapshotWithSources();
  /// The same triangles in the engine's own order, read straight off the live mesh (no
  /// compaction): for copies rebuilt at every edit (the Blender add-on), with its face
  /// sources (the base face of each of its faces, in its order) and vertex sources.
  std::shared_ptr<const MeshSnapshot> liveSnapshot();
  pybind11::list status() const;
  pybind11::dict lastUpdate() const;
  /// Per document placement its anchor on the base mesh as cut ({"face", "barycentric"}: pixel
  /// anchors resolved), None where it was not resolved.
  pybind11::list anchors() const;
  [[nodiscard]] bool keepGoing() const { return keepGoing_; }
  [[nodiscard]] std::size_t placementCount() const { return doc_.placements.size(); }

  /// Writes the cut mesh by path's extension (.obj .ply .gltf .glb); thickness > 0 writes the
  /// paper shell (unset: the document's look). Atomic; refuses to overwrite an input.
  std::string exportMesh(const std::filesystem::path& path, std::optional<double> thickness);
  /// One cut file per cut placement into folder (what `apply --svg` writes); returns the paths.
  std::vector<std::string> exportCutSvgs(const std::filesystem::path& folder, double mmPerUnit);
  /// The cut mesh at the document's camera in its look (lavapipe where there is no GPU).
  render::Frame render();
  /// The point of the base mesh nearest p: {"face", "barycentric", "distance"}.
  pybind11::dict closestAnchor(const Vec3& p) const;
  [[nodiscard]] const surface::Mesh& base() const { return cutter_->engine().base(); }

 private:
  scene::Scene resolve(const scene::Scene& s, std::vector<scene::SurfaceAnchor>& anchors,
                       std::vector<std::string>* unresolved);
  void cut(const scene::Scene& doc);
  void checkSameMesh(const SceneInput& in, const pybind11::handle& scene) const;
  [[nodiscard]] std::vector<std::filesystem::path> inputs() const;

  std::unique_ptr<scene::SceneCutter> cutter_;
  scene::Scene doc_;                         // the last document cut (as given: anchors unresolved)
  std::string origin_;                       // what messages call it
  std::filesystem::path sceneFile_;          // relative paths resolve against its folder
  std::optional<std::filesystem::path> meshFile_;  // the mesh file, when the base came from one
  std::vector<double> arrayVertices_;        // the arrays, when the base came from arrays
  std::vector<std::int64_t> arrayFaces_;
  bool keepGoing_ = false;
  render::LazyGpu gpu_;
  enum class Uploaded { Nothing, Base, Cut } uploaded_ = Uploaded::Nothing;
  scene::UpdateStats lastStats_;
  std::shared_ptr<const MeshSnapshot> snapshot_, live_;
  std::uint64_t snapshotRevision_ = 0, liveRevision_ = 0;
};

/// A read-only numpy view of rows x cols values of owner's storage at data (owner kept alive).
template <typename T>
pybind11::array readOnlyView(const std::shared_ptr<const MeshSnapshot>& owner, const T* data, std::size_t rows,
                             std::size_t cols) {
  auto* keep = new std::shared_ptr<const MeshSnapshot>(owner);
  pybind11::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const MeshSnapshot>*>(p); });
  std::vector<pybind11::ssize_t> shape{pybind11::ssize_t(rows)}, strides{pybind11::ssize_t(cols * sizeof(T))};
  if (cols > 1) {
    shape.push_back(pybind11::ssize_t(cols));
    strides.push_back(pybind11::ssize_t(sizeof(T)));
  } else {
    strides[0] = pybind11::ssize_t(sizeof(T));
  }
  pybind11::array a(pybind11::dtype::of<T>(), shape, strides, data, base);
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

}  // namespace jz::python
