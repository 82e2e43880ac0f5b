#include "python/session.h"

#include <cstdio>

#include "apply/apply_scene.h"
#include "core/error.h"
#include "io/cut_svg.h"
#include "io/output_set.h"
#include "io/scene_json.h"
#include "output/cut_mesh_file.h"
#include "output/look_frame.h"
#include "python/python_error.h"
#include "render/anchor_resolver.h"
#include "render/stroke_resolver.h"
#include "scene/mirror.h"
#include "scene/place_pattern.h"
#include "surface/boundary_edges.h"
#include "surface/input_mesh.h"

namespace py = pybind11;

namespace jz::python {
namespace {

py::dict reportToDict(const scene::PlaceReport& r) {
  py::dict d;
  d["loops"] = r.patternLoops;
  d["region_faces"] = r.regionFaces;
  d["k"] = r.k;
  d["pattern_radius"] = r.patternRadius;
  d["pattern_area"] = r.patternArea;
  d["hole_area"] = r.holeArea;
  d["area_ratio"] = r.areaRatio;
  d["chart"] = r.chartMethod;
  d["min_scale"] = r.minScale;
  d["max_scale"] = r.maxScale;
  d["max_anisotropy"] = r.maxAnisotropy;
  d["region_share"] = r.regionShare;
  d["note"] = r.note;
  return d;
}

py::list vec(const Vec3& v) {
  py::list l;
  l.append(v.x);
  l.append(v.y);
  l.append(v.z);
  return l;
}

// An error of the engine named after the scene, as `jianzhi apply` names it
// (apply::applyNamingScene).
Error namingScene(const Error& e, const std::string& origin) {
  Error out = e;
  out.inFile(origin);  // unless it names its file already
  return out;
}

}  // namespace

const std::vector<std::uint8_t>& MeshSnapshot::rimVertices() const {
  if (rimMade_) return rim_;
  TriangleSoup soup;
  soup.positions.resize(vertexCount());
  soup.triangles.resize(faceCount());
  for (std::size_t t = 0; t < faceCount(); ++t)
    soup.triangles[t] = {std::uint32_t(faces[3 * t]), std::uint32_t(faces[3 * t + 1]), std::uint32_t(faces[3 * t + 2])};
  rim_.assign(vertexCount(), 0);
  for (const auto& e : surface::boundaryEdges(soup)) rim_[e.a] = rim_[e.b] = 1;
  rimMade_ = true;
  return rim_;
}

const std::vector<std::int32_t>& MeshSnapshot::edges() const {
  makeEdges();
  return edges_;
}

const std::vector<std::int32_t>& MeshSnapshot::cornerEdges() const {
  makeEdges();
  return cornerEdges_;
}

void MeshSnapshot::makeEdges() const {
  if (edgesMade_) return;
  // Corners bucketed by their edge's smaller vertex (counting sort): each bucket holds the few
  // edges of one vertex, so equal edges are found without hashing or a global sort.
  const std::size_t n = vertexCount(), corners = faces.size();
  // Per face, corner k's edge runs to corner k + 1 (the face's first corner after its last).
  const auto ends = [&](std::size_t c) {
    const std::int32_t a = faces[c], b = faces[c % 3 == 2 ? c - 2 : c + 1];
    return std::pair<std::int32_t, std::int32_t>(std::min(a, b), std::max(a, b));
  };
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::size_t c = 0; c < corners; ++c) ++start[std::size_t(ends(c).first) + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  // Each bucket holds (the edge's larger vertex, corner) pairs: the comparisons below read
  // one array, not the faces again.
  std::vector<std::pair<std::int32_t, std::uint32_t>> slot(corners);
  {
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < corners; ++c) {
      const auto [lo, hi] = ends(c);
      slot[cursor[std::size_t(lo)]++] = {hi, std::uint32_t(c)};
    }
  }
  cornerEdges_.assign(corners, -1);
  edges_.clear();
  edges_.reserve(corners);  // about corners / 2 on a closed mesh
  for (std::size_t v = 0; v < n; ++v)
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const auto [hi, c] = slot[i];
      if (cornerEdges_[c] >= 0) continue;
      const std::int32_t id = std::int32_t(edges_.size() / 2);
      edges_.push_back(std::int32_t(v));
      edges_.push_back(hi);
      for (std::uint32_t j = i; j < start[v + 1]; ++j)
        if (slot[j].first == hi) cornerEdges_[slot[j].second] = id;
    }
  edgesMade_ = true;
}

Session::Session(const py::handle& scene, bool keepGoing) : keepGoing_(keepGoing) {
  const SceneInput in = readSceneInput(scene, true);
  origin_ = in.origin;
  withOrigin(origin_, [&] {
    sceneFile_ = in.sceneFile;
    meshFile_ = in.meshFile;
    surface::Mesh base = loadBaseMesh(in, scene);
    if (in.meshArrays) {
      py::module_ np = py::module_::import("numpy");
      py::object mo = py::reinterpret_borrow<py::dict>(scene)["mesh"];
    py::dict m = py::reinterpret_borrow<py::dict>(mo);
      const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(np.attr("asarray")(m["vertices"]));
      const auto f = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(np.attr("asarray")(m["faces"]));
      arrayVertices_.assign(v.data(), v.data() + v.size());
      arrayFaces_.assign(f.data(), f.data() + f.size());
    }
    scene::EngineOptions options;
    options.keepGoing = keepGoing_;
    cutter_ = std::make_unique<scene::SceneCutter>(std::move(base), options);
    cut(in.doc);
    return 0;
  });
}

void Session::checkSameMesh(const SceneInput& in, const py::handle& scene) const {
  if (!in.hasMesh) return;
  bool same = false;
  if (in.meshFile && meshFile_) {
    std::error_code ec;
    same = std::filesystem::equivalent(*in.meshFile, *meshFile_, ec) || *in.meshFile == *meshFile_;
  } else if (in.meshArrays && !meshFile_) {
    py::module_ np = py::module_::import("numpy");
    py::object mo = py::reinterpret_borrow<py::dict>(scene)["mesh"];
    py::dict m = py::reinterpret_borrow<py::dict>(mo);
    if (!m.contains("vertices") || !m.contains("faces")) return;  // the reader names the missing key
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(np.attr("asarray")(m["vertices"]));
    const auto f = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(np.attr("asarray")(m["faces"]));
    same = v && f && std::size_t(v.size()) == arrayVertices_.size() && std::size_t(f.size()) == arrayFaces_.size() &&
           std::equal(arrayVertices_.begin(), arrayVertices_.end(), v.data()) &&
           std::equal(arrayFaces_.begin(), arrayFaces_.end(), f.data());
  }
  if (!same)
    throw keyedError(ErrorCode::InvalidArgument, in.origin, "mesh",
                     "is not the session's base mesh (a Session cuts one mesh: leave \"mesh\" out "
                     "of update(), or make a new Session for another mesh)");
}

void Session::update(const py::handle& scene, std::optional<bool> keepGoing) {
  const SceneInput in = readSceneInput(scene, false);
  withOrigin(in.origin, [&] {
    checkSameMesh(in, scene);
    if (keepGoing && *keepGoing != keepGoing_) {
      // The engine's mode is fixed when it is made: a new one cuts the document from scratch.
      scene::EngineOptions options;
      options.keepGoing = *keepGoing;
      auto fresh = std::make_unique<scene::SceneCutter>(base(), options);
      std::swap(cutter_, fresh);
      keepGoing_ = *keepGoing;
      try {
        cut(in.doc);
      } catch (...) {
        std::swap(cutter_, fresh);
        keepGoing_ = !keepGoing_;
        throw;
      }
    } else {
      cut(in.doc);
    }
    origin_ = in.origin;
    sceneFile_ = in.sceneFile;
    return 0;
  });
}

scene::Scene Session::resolve(const scene::Scene& s, std::vector<scene::SurfaceAnchor>& anchors,
                              std::vector<std::string>* unresolved) {
  // As apply/apply_scene.cpp resolves a scene: pixels through the GPU readback of the base mesh
  // at the scene camera, surface points as given, strokes into samples on the base mesh;
  // keep_going: what cannot be found on the model is reported per placement, not thrown.
  const bool pixels = apply::usesPixels(s);
  if (pixels && uploaded_ != Uploaded::Base) {
    gpu_.renderer().upload(base().toSoup());
    uploaded_ = Uploaded::Base;
  }
  anchors.clear();
  if (pixels) {
    anchors = render::resolveAnchors(gpu_.renderer(), base(), s, unresolved);
  } else {
    for (const auto& p : s.placements) anchors.push_back(*p.anchor.surface);
  }
  scene::Scene resolved = s;
  render::resolveStrokes(pixels ? &gpu_.renderer() : nullptr, base(), resolved, unresolved);
  return resolved;
}

void Session::cut(const scene::Scene& doc) {
  const std::string origin = origin_.empty() ? "scene" : origin_;
  try {
    std::vector<scene::SurfaceAnchor> anchors;
    std::vector<std::string> unresolved;
    const scene::Scene resolved = resolve(doc, anchors, keepGoing_ ? &unresolved : nullptr);
    py::gil_scoped_release unlocked;
    lastStats_ = cutter_->apply(resolved, anchors, unresolved);
  } catch (const Error& e) {
    throw namingScene(e, origin);
  }
  doc_ = doc;
}

std::shared_ptr<const MeshSnapshot> Session::snapshot() {
  const std::uint64_t rev = cutter_->engine().revision();
  if (snapshot_ && snapshotRevision_ == rev) return snapshot_;
  auto s = std::make_shared<MeshSnapshot>();
  {
    py::gil_scoped_release unlocked;
    const surface::Mesh out = cutter_->engine().exportMesh();
    std::vector<Vec3> positions;
    std::vector<std::array<int, 3>> triangles;
    surface::weldedGeometry(out, positions, triangles);
    s->vertices.resize(3 * positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      s->vertices[3 * i] = positions[i].x;
      s->vertices[3 * i + 1] = positions[i].y;
      s->vertices[3 * i + 2] = positions[i].z;
    }
    s->faces.resize(3 * triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) s->faces[3 * t + std::size_t(c)] = triangles[t][std::size_t(c)];
  }
  snapshot_ = std::move(s);
  snapshotRevision_ = rev;
  return snapshot_;
}

std::shared_ptr<const MeshSnapshot> Session::snapshotWithSources() {
  auto s = snapshot();
  if (!s->faceSourceMade) {
    py::gil_scoped_release unlocked;
    // A second compaction of the live mesh, at the snapshot's revision (snapshot() is current).
    const std::vector<surface::FaceId> source = cutter_->engine().exportFaceSource();
    JZ_ASSERT(source.size() == s->faceCount(), "one base face per exported face");
    s->faceSource.assign(source.begin(), source.end());
    s->faceSourceMade = true;
  }
  return s;
}

std::shared_ptr<const MeshSnapshot> Session::liveSnapshot() {
  const std::uint64_t rev = cutter_->engine().revision();
  if (live_ && liveRevision_ == rev) return live_;
  auto s = std::make_shared<MeshSnapshot>();
  {
    py::gil_scoped_release unlocked;
    // Live faces in id order; vertices in the order faces first use them, split copies of an
    // input vertex welded to one (as weldedGeometry welds them).
    const scene::Engine& engine = cutter_->engine();
    const surface::Mesh& live = engine.live();
    const std::size_t nv = live.vertexCount();
    std::vector<std::int32_t> out(nv, -1), ofInput(base().vertexCount(), -1);
    const std::size_t nf = live.faceCount();  // deleted faces included: a bound, without a pass to count
    s->faces.reserve(3 * nf);
    s->faceSource.reserve(nf);
    s->vertices.reserve(3 * nv);
    for (std::size_t f = 0; f < live.faceCount(); ++f) {
      if (live.isDeleted(surface::FaceId(f))) continue;
      s->faceSource.push_back(std::int32_t(engine.sourceOf(surface::FaceId(f))));
      for (const surface::VertexId v : live.faceVertices(surface::FaceId(f))) {
        std::int32_t& o = out[std::size_t(v)];
        if (o < 0) {
          const surface::VertexId in = live.inputVertex(v);
          std::int32_t* shared = in != surface::kInvalid && std::size_t(in) < ofInput.size() ? &ofInput[std::size_t(in)] : nullptr;
          if (shared && *shared >= 0) {
            o = *shared;
          } else {
            o = std::int32_t(s->vertices.size() / 3);
            const Vec3 p = live.position(v);
            s->vertices.insert(s->vertices.end(), {p.x, p.y, p.z});
            s->vertexSource.push_back(shared ? std::int32_t(in) : -1);
            if (shared) *shared = o;
          }
        }
        s->faces.push_back(o);
      }
    }
  }
  s->faceSourceMade = true;
  live_ = std::move(s);
  liveRevision_ = rev;
  return live_;
}

py::list Session::status() const {
  py::list out;
  for (const auto& st : cutter_->documentStatus()) {
    py::dict d;
    d["cut"] = st.cut;
    d["error"] = st.error.empty() ? py::object(py::none()) : py::object(py::str(st.error));
    d["report"] = st.cut ? py::object(reportToDict(st.report)) : py::object(py::none());
    d["partner_report"] = st.partnerReport ? py::object(reportToDict(*st.partnerReport)) : py::object(py::none());
    if (st.plane) {
      py::dict p;
      p["point"] = vec(st.plane->point);
      p["normal"] = vec(st.plane->normal);
      p["how"] = st.plane->how;
      p["symmetry_error"] = st.plane->symmetryError;
      d["mirror_plane"] = p;
    } else {
      d["mirror_plane"] = py::none();
    }
    out.append(d);
  }
  return out;
}

py::dict Session::lastUpdate() const {
  py::dict d;
  d["undone"] = lastStats_.undone;
  d["recut"] = lastStats_.recut;
  d["kept"] = lastStats_.kept;
  d["failed_kept"] = lastStats_.failedKept;
  d["ms"] = lastStats_.ms;
  return d;
}

py::list Session::anchors() const {
  const scene::ExpandedScene& e = cutter_->expanded();
  std::vector<py::object> out(doc_.placements.size(), py::none());
  for (std::size_t k = 0; k < e.origin.size() && k < e.anchors.size(); ++k)
    if (!e.origin[k].partner && e.origin[k].placement < out.size()) {
      py::dict a;
      a["face"] = int(e.anchors[k].face);
      a["barycentric"] = vec(e.anchors[k].bary);
      out[e.origin[k].placement] = a;
    }
  py::list l;
  for (auto& o : out) l.append(o);
  return l;
}

std::vector<std::filesystem::path> Session::inputs() const {
  std::vector<std::filesystem::path> in;
  if (origin_ != "scene") in.push_back(sceneFile_);
  if (meshFile_) in.push_back(*meshFile_);
  const Look look = io::resolveLook(sceneFile_, doc_);
  if (!look.background.empty()) in.push_back(look.background);
  return in;
}

std::string Session::exportMesh(const std::filesystem::path& path, std::optional<double> thickness) {
  io::OutputSet outs(inputs());
  const std::size_t i = outs.add(path, {".obj", ".ply", ".gltf", ".glb"}, "path");
  output::writeCutMesh(outs.temporary(i), cutter_->engine().exportMesh(), thickness.value_or(doc_.look.thickness),
               doc_.look.creaseDeg);
  outs.commit();
  return outs.target(i).string();
}

std::vector<std::string> Session::exportCutSvgs(const std::filesystem::path& folder, double mmPerUnit) {
  if (!(mmPerUnit > 0)) throw keyedError(ErrorCode::InvalidArgument, "", "mm_per_unit", "must be > 0");
  // As `jianzhi apply --svg`: per cut placement the pattern laid out in the chart made on the
  // base mesh at its anchor, and the chart's border.
  const scene::ExpandedScene& e = cutter_->expanded();
  const auto& status = cutter_->engine().status();
  io::OutputSet outs(inputs());
  const std::size_t dir = outs.addFolder(folder, "folder");
  scene::PlaceOptions po;
  po.up = e.scene.camera.screenUp();
  io::CutSvgOptions so;
  so.mmPerUnit = mmPerUnit;
  std::vector<std::size_t> written;
  for (std::size_t i = 0; i < e.scene.placements.size() && i < status.size(); ++i) {
    if (!status[i].cut) continue;
    const scene::PreparedPlacement pp = scene::preparePlacement(base(), e.scene.placements[i], e.anchors[i], po);
    char name[32];
    std::snprintf(name, sizeof name, "placement_%02zu_", i);
    const std::size_t out = outs.addInFolder(dir, name + e.scene.placements[i].pattern + ".svg", {".svg"}, "folder");
    io::writeCutSvg(outs.temporary(out), pp.patternInChart, io::chartBorderLoops(pp.chart), so);
    written.push_back(out);
  }
  outs.commit();
  std::vector<std::string> paths;
  for (std::size_t k : written) paths.push_back(outs.target(k).string());
  return paths;
}

render::Frame Session::render() {
  const Look look = io::resolveLook(sceneFile_, doc_);
  const auto background = output::loadBackground(look);
  output::uploadLook(gpu_, cutter_->engine().exportMesh(), look);
  uploaded_ = Uploaded::Cut;
  render::Frame frame;
  output::renderUploadedLook(gpu_, doc_.camera, look, background, frame);
  return frame;
}

py::dict Session::closestAnchor(const Vec3& p) const {
  double distance = 0;
  const scene::SurfaceAnchor a = scene::closestSurfacePoint(base(), p, &distance);
  py::dict d;
  d["face"] = int(a.face);
  d["barycentric"] = vec(a.bary);
  d["distance"] = distance;
  return d;
}

}  // namespace jz::python
