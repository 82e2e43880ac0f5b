// glTF export (io/gltf_writer.h): what is written reads back with the same counts, normals
// are unit and smooth, a mesh sequence shows one frame at a time through STEP scale keys, and
// the Khronos validator reports no error and no warning on any file written here.
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <cmath>

#include "core/error.h"
#include "gltf_validator.h"
#include "io/gltf_writer.h"
#include "io/mesh_io.h"
#include "scene/place_pattern.h"
#include "surface/crease_normals.h"
#include "surface/paper_shell.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

tinygltf::Model load(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = path.extension() == ".glb" ? loader.LoadBinaryFromFile(&m, &err, &warn, path.string())
                                             : loader.LoadASCIIFromFile(&m, &err, &warn, path.string());
  EXPECT_TRUE(ok) << path << ": " << err;
  return m;
}

template <class T>
const T* accessorData(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors[std::size_t(accessor)];
  const auto& v = m.bufferViews[std::size_t(a.bufferView)];
  return reinterpret_cast<const T*>(m.buffers[std::size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset);
}

surface::Mesh sphereWithEye(double scale) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = scale;
  return scene::placePattern(sphere, p, {0, Vec3(1.0 / 3)}, {}).cut.mesh;
}

void expectValid(const std::vector<std::filesystem::path>& files) {
  const test::ValidatorRun v = test::validateGltf(files);
  if (!v.available) GTEST_SKIP() << "glTF validator unavailable: " << v.why;
  std::printf("%s", v.output.c_str());
  EXPECT_EQ(v.status, 0) << v.output;
  for (const auto& f : files)
    EXPECT_NE(v.output.find(f.string() + ": 0 errors, 0 warnings"), std::string::npos) << f;
}

TEST(GltfExport, CutMeshReadsBackWithNormalsAndPassesTheValidator) {
  const auto dir = test::freshTempDir("gltf-export");
  const surface::Mesh cow = io::readMesh(test::dataPath("cgal_cow.obj"));
  const surface::Mesh cut = sphereWithEye(0.3);
  const surface::Mesh shell = surface::paperShell(cut, {0.02});
  std::vector<std::filesystem::path> files;
  for (const auto& [name, mesh] : std::vector<std::pair<std::string, const surface::Mesh*>>{
           {"cow", &cow}, {"cut", &cut}, {"shell", &shell}})
    for (const char* ext : {".glb", ".gltf"}) {
      const auto path = dir / (name + ext);
      io::writeGltf(path, *mesh);
      files.push_back(path);
      SCOPED_TRACE(path.string());
      const tinygltf::Model m = load(path);
      ASSERT_EQ(m.meshes.size(), 1u);
      ASSERT_EQ(m.nodes.size(), 1u);
      const auto& prim = m.meshes[0].primitives.at(0);
      const auto expected = surface::creaseNormals(mesh->toSoup(), 40.0);
      const auto& pos = m.accessors[std::size_t(prim.attributes.at("POSITION"))];
      EXPECT_EQ(pos.count, expected.soup.positions.size());
      EXPECT_EQ(m.accessors[std::size_t(prim.indices)].count, 3 * mesh->liveFaceCount());
      const auto* n = accessorData<glm::vec3>(m, prim.attributes.at("NORMAL"));
      for (std::size_t i = 0; i < pos.count; ++i) {
        ASSERT_NEAR(glm::length(n[i]), 1.0f, 1e-5f);
        ASSERT_EQ(n[i], expected.normals[i]);
      }
      EXPECT_TRUE(m.materials.at(0).doubleSided);
    }
  expectValid(files);
}

TEST(GltfExport, SequenceShowsOneFramePerTimeWithStepScaleKeys) {
  const auto dir = test::freshTempDir("gltf-sequence");
  // A hole opens and grows: each frame has its own topology.
  std::vector<surface::Mesh> frames;
  frames.push_back(surface::makeIcosphere(3));
  frames.push_back(sphereWithEye(0.2));
  frames.push_back(sphereWithEye(0.3));
  frames.push_back(sphereWithEye(0.4));
  const std::vector<double> times{0.0, 1.0 / 24, 2.0 / 24, 3.0 / 24};
  std::vector<std::filesystem::path> files;
  for (const char* ext : {".glb", ".gltf"}) {
    const auto path = dir / (std::string("seq") + ext);
    io::writeGltfSequence(path, frames, times);
    files.push_back(path);
    const tinygltf::Model m = load(path);
    ASSERT_EQ(m.meshes.size(), frames.size());
    ASSERT_EQ(m.nodes.size(), frames.size() + 1);  // a root and one node per frame
    EXPECT_EQ(m.nodes[0].children.size(), frames.size());
    ASSERT_EQ(m.animations.size(), 1u);
    const auto& anim = m.animations[0];
    ASSERT_EQ(anim.channels.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const auto& ch = anim.channels[i];
      EXPECT_EQ(ch.target_path, "scale");
      const auto& node = m.nodes[std::size_t(ch.target_node)];
      EXPECT_EQ(m.accessors[std::size_t(m.meshes[std::size_t(node.mesh)].primitives[0].indices)].count,
                3 * frames[i].liveFaceCount());
      const auto& sampler = anim.samplers[std::size_t(ch.sampler)];
      EXPECT_EQ(sampler.interpolation, "STEP");
      const auto* t = accessorData<float>(m, sampler.input);
      const auto* s = accessorData<glm::vec3>(m, sampler.output);
      ASSERT_EQ(m.accessors[std::size_t(sampler.input)].count, frames.size());
      for (std::size_t k = 0; k < frames.size(); ++k) {
        EXPECT_FLOAT_EQ(t[k], float(times[k]));
        EXPECT_EQ(s[k], glm::vec3(k == i ? 1.0f : 0.0f)) << "node " << i << " key " << k;
      }
      // Before playback only the first frame shows.
      const double rest = node.scale.empty() ? 1.0 : node.scale[0];
      EXPECT_EQ(rest, i == 0 ? 1.0 : 0.0);
    }
  }
  // The OBJ sequence: one file per frame, same faces.
  const auto objs = io::writeObjSequence(dir / "obj", frames);
  ASSERT_EQ(objs.size(), frames.size());
  EXPECT_EQ(objs[0].filename(), "frame_00001.obj");
  for (std::size_t i = 0; i < objs.size(); ++i)
    EXPECT_EQ(io::readMesh(objs[i]).faceCount(), frames[i].liveFaceCount());
  expectValid(files);
}

TEST(GltfExport, BadInputIsAClearError) {
  const auto dir = test::freshTempDir("gltf-errors");
  const surface::Mesh sphere = surface::makeIcosphere(1);
  EXPECT_THROW(io::writeGltf(dir / "x.fbx", sphere), Error);
  EXPECT_THROW(io::writeGltf(dir / "empty.glb", surface::Mesh()), Error);
  io::GltfSequenceWriter w;
  EXPECT_THROW(w.write(dir / "none.glb"), Error);  // no frames
  w.addFrame(sphere, 0.5);
  EXPECT_THROW(w.addFrame(sphere, 0.5), Error);  // not after the previous frame
  EXPECT_THROW(w.addFrame(sphere, 0.25), Error);
  EXPECT_EQ(w.frameCount(), 1u);
  EXPECT_THROW(io::writeGltfSequence(dir / "s.glb", {sphere}, {0.0, 1.0}), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.fbx"));
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.glb"));
}

}  // namespace
