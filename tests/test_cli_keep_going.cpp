// apply with placements that cannot be cut, without a GPU (--compute cpu, surface
// anchors): strict by default (exit 2, nothing written, cut files included); --keep-going cuts
// the others, names each left out (index, pattern, message) on stderr and in --timings=json,
// writes every output and exits 4. A region over a quarter of the model is warned about.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_run.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "scene/place_pattern.h"
#include "surface/primitives.h"
#include "surface/topology.h"
#include "test_support.h"

using namespace jz;

namespace {

int faceToward(const surface::Mesh& sphere, const Vec3& dir) {
  return int(test::nearestFace(sphere, glm::normalize(dir)));
}

struct Fixture {
  std::filesystem::path dir;
  surface::Mesh sphere = surface::makeIcosphere(4);
  explicit Fixture(const std::string& tag) : dir(test::freshTempDir(tag)) {
    io::writeMesh(dir / "sphere.obj", sphere);
  }
  // placements: (pattern scale, direction of the anchor)
  // k > 0: every placement's region factor.
  std::filesystem::path scene(const std::vector<std::pair<double, Vec3>>& placements, double k = 0) const {
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& [scale, d] : placements) {
      ps.push_back({{"pattern", "eye1"}, {"scale", scale}, {"anchor", {{"face", faceToward(sphere, d)}}}});
      if (k > 0) ps.back()["region"] = {{"k", k}};
    }
    const nlohmann::json j = {{"mesh", "sphere.obj"},
                              {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
                              {"placements", ps}};
    std::ofstream(dir / "s.json") << j.dump(2);
    return dir / "s.json";
  }
  [[nodiscard]] std::size_t entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
  }
};

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// The "N loops cut" ("1 loop cut") of placement i's report line.
std::size_t loopsCut(const std::string& out, int i) {
  const std::smatch m = [&] {
    std::smatch mm;
    std::regex_search(out, mm, std::regex("placement " + std::to_string(i) + " \\(eye1\\): ([0-9]+) loops? cut"));
    return mm;
  }();
  return m.empty() ? 0 : std::size_t(std::stoul(m[1].str()));
}

}  // namespace

TEST(ApplyKeepGoing, StrictByDefaultKeepGoingCutsTheOthersAndExits4) {
  Fixture fx("keepgoing");
  // 1 is larger than the model: it cannot be cut wherever it goes.
  const auto scene = fx.scene({{0.3, {0, 0, 1}}, {50, {0, 0, -1}}, {0.3, {1, 0, 0}}});
  const std::string args = "apply " + scene.string() + " --compute cpu -o " + (fx.dir / "out.obj").string() +
                           " --svg " + (fx.dir / "cuts").string();
  const std::size_t before = fx.entries();

  const test::CliResult strict = test::runCli(args);
  EXPECT_EQ(strict.code, 2) << strict.output;
  EXPECT_NE(strict.output.find("placement 1 (eye1)"), std::string::npos) << strict.output;
  EXPECT_EQ(fx.entries(), before) << "a failed apply left a file (or a cut-file folder)";

  const test::CliResult kg = test::runCli(args + " --keep-going");
  ASSERT_EQ(kg.code, kExitPartial) << kg.output;
  EXPECT_NE(kg.output.find("placement 1 (eye1) not cut: "), std::string::npos) << kg.output;
  EXPECT_NE(kg.output.find("larger than the model"), std::string::npos) << kg.output;
  EXPECT_NE(kg.output.find("1 of 3 placements not cut"), std::string::npos) << kg.output;
  EXPECT_EQ(count(kg.output, "not cut: "), 1u) << kg.output;
  // The mesh holds the two others' holes, and only theirs.
  const surface::Mesh out = io::readMesh(fx.dir / "out.obj");
  const auto topo = surface::analyzeTopology(out);
  EXPECT_TRUE(topo.isManifold());
  EXPECT_EQ(topo.boundaryLoops, loopsCut(kg.output, 0) + loopsCut(kg.output, 2)) << kg.output;
  EXPECT_GT(loopsCut(kg.output, 0), 0u) << kg.output;
  // One cut file per placement cut, none for the one left out.
  EXPECT_TRUE(std::filesystem::exists(fx.dir / "cuts" / "placement_00_eye1.svg"));
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "cuts" / "placement_01_eye1.svg"));
  EXPECT_TRUE(std::filesystem::exists(fx.dir / "cuts" / "placement_02_eye1.svg"));
  EXPECT_EQ(fx.entries(), before + 2) << "out.obj and cuts/, no temporaries";
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(fx.dir / "cuts"), {}), 2);

  // The same in --timings=json (stdout only: the messages stay on stderr).
  const test::CliResult js = test::runCli(args + " --keep-going --timings=json", false);
  ASSERT_EQ(js.code, kExitPartial) << js.output;
  const nlohmann::json j = nlohmann::json::parse(js.output);
  ASSERT_EQ(j["placements"].size(), 3u);
  EXPECT_TRUE(j["placements"][0]["cut"].get<bool>());
  EXPECT_TRUE(j["placements"][2]["cut"].get<bool>());
  const auto& p1 = j["placements"][1];
  EXPECT_FALSE(p1["cut"].get<bool>());
  EXPECT_EQ(p1["index"], 1);
  EXPECT_EQ(p1["pattern"], "eye1");
  EXPECT_EQ(p1["error"]["code"], "pattern does not fit");
  EXPECT_NE(p1["error"]["message"].get<std::string>().find("larger than the model"), std::string::npos);
  EXPECT_TRUE(p1["blocked_by"].empty());

  // Nothing left out: exit 0 with --keep-going too.
  const auto fine = fx.scene({{0.3, {0, 0, 1}}, {0.3, {1, 0, 0}}});
  const test::CliResult ok = test::runCli("apply " + fine.string() + " --compute cpu --keep-going -o " +
                                          (fx.dir / "ok.obj").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_EQ(count(ok.output, "not cut"), 0u) << ok.output;
}

// The cut files are outputs like the others: a --svg that cannot be a folder fails the
// command before any work, and no mesh is written either.
TEST(ApplyKeepGoing, CutFilesAreWrittenAllOrNothing) {
  Fixture fx("svg-atomic");
  const auto scene = fx.scene({{0.3, {0, 0, 1}}});
  std::ofstream(fx.dir / "taken") << "a file";
  const std::size_t before = fx.entries();
  const test::CliResult r = test::runCli("apply " + scene.string() + " --compute cpu -o " +
                                         (fx.dir / "out.obj").string() + " --svg " + (fx.dir / "taken").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--svg is a file, not a folder"), std::string::npos) << r.output;
  EXPECT_EQ(fx.entries(), before);
  EXPECT_FALSE(std::filesystem::exists(fx.dir / "out.obj"));
  // Into an existing folder: the files land there, no temporaries stay.
  std::filesystem::create_directory(fx.dir / "old");
  std::ofstream(fx.dir / "old" / "keep.txt") << "kept";
  const test::CliResult ok = test::runCli("apply " + scene.string() + " --compute cpu -o " +
                                          (fx.dir / "out.obj").string() + " --svg " + (fx.dir / "old").string());
  ASSERT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(fx.dir / "old" / "placement_00_eye1.svg"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(fx.dir / "old"), {}), 2);
}

// The holes: a placement whose anchor lies in an earlier one's hole names that placement.
TEST(ApplyKeepGoing, NamesTheEarlierPlacementInTheWay) {
  Fixture fx("keepgoing-blame");
  const auto scene = fx.scene({{0.5, {0, 0, 1}}, {0.1, {0, 0, 1}}});
  const test::CliResult r = test::runCli("apply " + scene.string() + " --compute cpu --keep-going -o " +
                                         (fx.dir / "out.obj").string() + " --timings=json", false);
  ASSERT_EQ(r.code, kExitPartial) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["placements"][1]["blocked_by"], nlohmann::json::array({0}));
  EXPECT_NE(j["placements"][1]["error"]["message"].get<std::string>().find("placement 0 (eye1)"), std::string::npos)
      << j.dump(2);
}

// A region over kCoverageWarning of the model's area is warned about; a small one is not.
TEST(ApplyKeepGoing, WarnsWhenARegionCoversMuchOfTheModel) {
  Fixture fx("coverage");
  const auto big = fx.scene({{0.6, {0, 0, 1}}}, 4);  // a region of 1.2 radians
  const test::CliResult r = test::runCli("apply " + big.string() + " --compute cpu -o " + (fx.dir / "big.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: placement 0 (eye1): its region covers"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("more than 25%"), std::string::npos) << r.output;
  const auto small = fx.scene({{0.2, {0, 0, 1}}});
  const test::CliResult s = test::runCli("apply " + small.string() + " --compute cpu -o " + (fx.dir / "small.obj").string());
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_EQ(s.output.find("warning"), std::string::npos) << s.output;
}

// A mirrored entry whose partner cannot be made (its reflection lies far off the surface) is
// cut alone with --keep-going; the partner is a placement not cut: named with its index,
// pattern and "mirror partner", with the reason, counted in the summary, and the exit is 4.
TEST(ApplyKeepGoing, NamesAMirrorPartnerThatCannotBeMade) {
  Fixture fx("keepgoing-mirror");
  const auto path = fx.scene({{0.3, {0, 0, 1}}, {0.3, {1, 0, 0}}});
  nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
  // The plane x = 0.8: the anchor (0, 0, 1) reflects to (1.6, 0, 1), 0.89 off the unit sphere.
  j["placements"][0]["mirror"] = {{"plane", "given"}, {"point", {0.8, 0, 0}}, {"normal", {1, 0, 0}}};
  std::ofstream(path) << j.dump(2);
  const std::string args = "apply " + path.string() + " --compute cpu -o " + (fx.dir / "out.obj").string();
  const test::CliResult strict = test::runCli(args);
  EXPECT_EQ(strict.code, 2) << strict.output;
  EXPECT_NE(strict.output.find("placement 0 (mirror partner)"), std::string::npos) << strict.output;

  const test::CliResult kg = test::runCli(args + " --keep-going");
  ASSERT_EQ(kg.code, kExitPartial) << kg.output;
  EXPECT_NE(kg.output.find("placement 0 (mirror partner) (eye1) not cut: the mirrored anchor lies"), std::string::npos)
      << kg.output;
  EXPECT_NE(kg.output.find("not symmetric"), std::string::npos) << kg.output;
  EXPECT_EQ(count(kg.output, "not cut: "), 1u) << kg.output;
  EXPECT_NE(kg.output.find("1 of 3 placements not cut"), std::string::npos) << kg.output;
  // The entry itself and the other placement are cut: two holes.
  const auto topo = surface::analyzeTopology(io::readMesh(fx.dir / "out.obj"));
  EXPECT_EQ(topo.boundaryLoops, loopsCut(kg.output, 0) + loopsCut(kg.output, 1)) << kg.output;
  EXPECT_GT(loopsCut(kg.output, 0), 0u) << kg.output;
  EXPECT_GT(loopsCut(kg.output, 1), 0u) << kg.output;
}

// One loop is "1 loop cut", more are "N loops cut", in apply's report line.
TEST(ApplyKeepGoing, TheReportLineCountsLoopsInTheSingularForOne) {
  Fixture fx("oneloop");
  const nlohmann::json j = {
      {"mesh", "sphere.obj"},
      {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
      {"placements",
       {{{"pattern", "circle"}, {"scale", 0.3}, {"anchor", {{"face", faceToward(fx.sphere, {0, 0, 1})}}}},
        {{"pattern", "eye1"}, {"scale", 0.3}, {"anchor", {{"face", faceToward(fx.sphere, {1, 0, 0})}}}}}}};
  std::ofstream(fx.dir / "one.json") << j.dump(2);
  const test::CliResult r =
      test::runCli("apply " + (fx.dir / "one.json").string() + " --compute cpu -o " + (fx.dir / "out.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("placement 0 (circle): 1 loop cut,"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("1 loops cut"), std::string::npos) << r.output;
  EXPECT_GT(loopsCut(r.output, 1), 1u) << r.output;
  EXPECT_NE(r.output.find("placement 1 (eye1): " + std::to_string(loopsCut(r.output, 1)) + " loops cut,"),
            std::string::npos) << r.output;
}
