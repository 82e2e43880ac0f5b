#include "io/gltf_writer.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <tiny_gltf.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "surface/crease_normals.h"

namespace jz::io {
namespace {

constexpr int kArrayBuffer = 34962;         // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL_ELEMENT_ARRAY_BUFFER

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

bool isBinary(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".glb") return true;
  if (ext == ".gltf") return false;
  throw Error(ErrorCode::InvalidArgument,
              path.string() + ": glTF output must end in .gltf or .glb, not '" + ext + "'");
}

/// Appends bytes to buffer 0 and a view of them; returns the view index.
int addView(tinygltf::Model& m, const void* data, std::size_t bytes, int target) {
  auto& buf = m.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();  // every element is 4 bytes, so views stay 4-aligned
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  m.bufferViews.push_back(view);
  return int(m.bufferViews.size()) - 1;
}

int addAccessor(tinygltf::Model& m, int view, int componentType, int type, std::size_t count,
                std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

tinygltf::Model emptyModel(const GltfOptions& o) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "jianzhi";
  m.buffers.emplace_back();
  tinygltf::Material mat;
  mat.name = "paper";
  mat.pbrMetallicRoughness.baseColorFactor = {srgbToLinear(o.colour.x), srgbToLinear(o.colour.y),
                                              srgbToLinear(o.colour.z), 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.9;
  mat.doubleSided = true;  // paper has two sides; holes show the inside
  m.materials.push_back(mat);
  m.scenes.emplace_back();
  m.defaultScene = 0;
  return m;
}

/// Adds mesh as a glTF mesh (one primitive); -1 when it has no faces.
int addMesh(tinygltf::Model& m, const surface::Mesh& mesh, const GltfOptions& o,
            const std::string& name) {
  const TriangleSoup soup = mesh.toSoup();
  if (soup.triangles.empty()) return -1;
  const surface::CreaseNormals cn = surface::creaseNormals(soup, o.creaseDeg);
  std::vector<double> lo(3, std::numeric_limits<double>::infinity());
  std::vector<double> hi(3, -std::numeric_limits<double>::infinity());
  for (const glm::vec3& p : cn.soup.positions)
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]))
        throw Error(ErrorCode::InvalidArgument, name + ": a vertex position is not finite");
      lo[k] = std::min(lo[k], double(p[k]));
      hi[k] = std::max(hi[k], double(p[k]));
    }
  const std::size_t nv = cn.soup.positions.size();
  const int pv = addView(m, cn.soup.positions.data(), nv * sizeof(glm::vec3), kArrayBuffer);
  const int nvw = addView(m, cn.normals.data(), nv * sizeof(glm::vec3), kArrayBuffer);
  const int iv = addView(m, cn.soup.triangles.data(), cn.soup.triangles.size() * sizeof(glm::uvec3),
                         kElementArrayBuffer);
  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = addAccessor(m, pv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                            nv, lo, hi);
  prim.attributes["NORMAL"] = addAccessor(m, nvw, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv);
  prim.indices = addAccessor(m, iv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                             cn.soup.triangles.size() * 3);
  prim.material = 0;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gm;
  gm.name = name;
  gm.primitives.push_back(prim);
  m.meshes.push_back(gm);
  return int(m.meshes.size()) - 1;
}

void writeModel(const std::filesystem::path& path, const tinygltf::Model& m) {
  const bool binary = isBinary(path);
  std::ostringstream ss(std::ios::binary);
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&m, ss, /*prettyPrint=*/!binary, binary))
    throw Error(ErrorCode::IoError, path.string() + ": tinygltf could not serialize the model");
  const std::string bytes = ss.str();
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f) throw Error(ErrorCode::IoError, path.string() + ": cannot write glTF");
  });
}

}  // namespace

void writeGltf(const std::filesystem::path& path, const surface::Mesh& mesh, const GltfOptions& o) {
  (void)isBinary(path);  // fail on a bad extension before any work
  tinygltf::Model m = emptyModel(o);
  const int mi = addMesh(m, mesh, o, o.name);
  if (mi < 0) throw Error(ErrorCode::InvalidArgument, path.string() + ": the mesh has no faces");
  tinygltf::Node node;
  node.name = o.name;
  node.mesh = mi;
  m.nodes.push_back(node);
  m.scenes[0].nodes.push_back(0);
  writeModel(path, m);
}

struct GltfSequenceWriter::Impl {
  GltfOptions options;
  tinygltf::Model model;
  std::vector<int> frameNodes;
  std::vector<float> times;
};

GltfSequenceWriter::GltfSequenceWriter(GltfOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->model = emptyModel(impl_->options);
  tinygltf::Node root;
  root.name = impl_->options.name;
  impl_->model.nodes.push_back(root);
  impl_->model.scenes[0].nodes.push_back(0);
}

GltfSequenceWriter::~GltfSequenceWriter() = default;

std::size_t GltfSequenceWriter::frameCount() const { return impl_->frameNodes.size(); }

void GltfSequenceWriter::addFrame(const surface::Mesh& mesh, double timeSec) {
  Impl& s = *impl_;
  const float t = float(timeSec);
  if (!std::isfinite(timeSec) || timeSec < 0 || (!s.times.empty() && !(t > s.times.back())))
    throw Error(ErrorCode::InvalidArgument,
                "glTF sequence: frame " + std::to_string(s.times.size()) + " time " +
                    std::to_string(timeSec) + " s must be >= 0 and after the previous frame's");
  char name[64];
  std::snprintf(name, sizeof name, "%s_frame_%05zu", s.options.name.c_str(), s.times.size() + 1);
  tinygltf::Node node;
  node.name = name;
  node.mesh = addMesh(s.model, mesh, s.options, name);
  // Before the animation starts, only the first frame is visible.
  if (!s.times.empty()) node.scale = {0.0, 0.0, 0.0};
  s.model.nodes.push_back(node);
  s.frameNodes.push_back(int(s.model.nodes.size()) - 1);
  s.model.nodes[0].children.push_back(s.frameNodes.back());
  s.times.push_back(t);
}

void GltfSequenceWriter::write(const std::filesystem::path& path) const {
  (void)isBinary(path);
  const Impl& s = *impl_;
  if (s.times.empty())
    throw Error(ErrorCode::InvalidArgument, path.string() + ": a glTF sequence needs at least one frame");
  tinygltf::Model m = s.model;
  if (s.times.size() > 1) {
    // One shared time accessor; per frame node, a STEP scale track that is 1 at its own key
    // and 0 at every other.
    // Animation data is no vertex or index buffer: target 0 (none).
    const int tv = addView(m, s.times.data(), s.times.size() * sizeof(float), 0);
    const int input = addAccessor(m, tv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                                  s.times.size(), {double(s.times.front())}, {double(s.times.back())});
    tinygltf::Animation anim;
    anim.name = "frames";
    for (std::size_t i = 0; i < s.frameNodes.size(); ++i) {
      std::vector<glm::vec3> scale(s.times.size(), glm::vec3(0));
      scale[i] = glm::vec3(1);
      const int ov = addView(m, scale.data(), scale.size() * sizeof(glm::vec3), 0);
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = addAccessor(m, ov, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, scale.size());
      sampler.interpolation = "STEP";
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel ch;
      ch.sampler = int(anim.samplers.size()) - 1;
      ch.target_node = s.frameNodes[i];
      ch.target_path = "scale";
      anim.channels.push_back(ch);
    }
    m.animations.push_back(anim);
  }
  writeModel(path, m);
}

void writeGltfSequence(const std::filesystem::path& path, const std::vector<surface::Mesh>& frames,
                       const std::vector<double>& times, const GltfOptions& options) {
  if (frames.size() != times.size())
    throw Error(ErrorCode::InvalidArgument, path.string() + ": " + std::to_string(frames.size()) +
                                                " frames but " + std::to_string(times.size()) + " times");
  (void)isBinary(path);
  GltfSequenceWriter w(options);
  for (std::size_t i = 0; i < frames.size(); ++i) w.addFrame(frames[i], times[i]);
  w.write(path);
}

std::vector<std::filesystem::path> writeObjSequence(const std::filesystem::path& dir,
                                                    const std::vector<surface::Mesh>& frames,
                                                    const std::string& stem) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(ErrorCode::IoError, dir.string() + ": cannot create folder (" + ec.message() + ")");
  std::vector<std::filesystem::path> out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "_%05zu.obj", i + 1);
    out.push_back(dir / (stem + name));
    writeMesh(out.back(), frames[i]);
  }
  return out;
}

}  // namespace jz::io
