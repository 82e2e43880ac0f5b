// glTF files open in Blender 3.4 (Debian's blender, when installed; the test skips
// otherwise): the cut mesh comes in with its face count, and a mesh sequence plays one frame
// at a time (tools/blender_import.py prints what Blender imported).
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "gltf_validator.h"
#include "io/gltf_writer.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string blender(const std::filesystem::path& file, int* status) {
  return test::runCommand("blender -b --factory-startup --python '" +
                              (std::filesystem::path(JZ_SOURCE_DIR) / "tools/blender_import.py").string() +
                              "' -- '" + file.string() + "'",
                          status);
}

surface::Mesh sphereWithEye(double scale) {
  const surface::Mesh sphere = surface::makeIcosphere(3);
  scene::Placement p;
  p.pattern = "eye1";
  p.scale = scale;
  return scene::placePattern(sphere, p, {0, Vec3(1.0 / 3)}, {}).cut.mesh;
}

TEST(BlenderImport, CutMeshAndSequencePlayOneFrameAtATime) {
  int status = 0;
  test::runCommand("blender --version", &status);
  if (status != 0) GTEST_SKIP() << "blender is not installed (apt-get install blender python3-numpy)";
  const auto dir = test::freshTempDir("blender");
  std::vector<surface::Mesh> frames;
  frames.push_back(surface::makeIcosphere(3));
  frames.push_back(sphereWithEye(0.25));
  frames.push_back(sphereWithEye(0.4));
  io::writeGltf(dir / "cut.glb", frames[2]);
  io::writeGltfSequence(dir / "seq.glb", frames, {0.0, 1.0 / 24, 2.0 / 24});

  const std::string one = blender(dir / "cut.glb", &status);
  ASSERT_NE(one.find("JZ_BLENDER done"), std::string::npos) << one;
  EXPECT_NE(one.find("JZ_BLENDER meshes 1\n"), std::string::npos) << one;
  EXPECT_NE(one.find("faces " + std::to_string(frames[2].liveFaceCount()) + "\n"), std::string::npos) << one;

  const std::string seq = blender(dir / "seq.glb", &status);
  ASSERT_NE(seq.find("JZ_BLENDER done"), std::string::npos) << seq;
  EXPECT_NE(seq.find("JZ_BLENDER meshes 3\n"), std::string::npos) << seq;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[48];
    std::snprintf(name, sizeof name, "jianzhi_frame_%05zu", k + 1);
    EXPECT_NE(seq.find(std::string("mesh ") + name + " faces " + std::to_string(frames[k].liveFaceCount())),
              std::string::npos) << seq;
    // At 24 fps, frame k of the scene shows node k and nothing else.
    EXPECT_NE(seq.find("JZ_BLENDER frame " + std::to_string(k) + " visible " + name + "\n"),
              std::string::npos) << seq;
  }
  std::istringstream lines(seq);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("JZ_BLENDER", 0) == 0) std::printf("%s\n", line.c_str());
}

}  // namespace
