// Messages that lead with what the user can act on (without a GPU: --compute cpu, surface
// anchors): a placement too large for its anchor is told the largest scale that fits (found
// by a search; the scale it names cuts); a mirror partner kept from its cut by its own
// original says so first, with the distance to the mirror plane; wrong names get their
// choices and the nearest one ("did you mean"); a missing mesh names the scene file, its
// "mesh" key and the path tried.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_run.h"
#include "core/closest_name.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "mesh_checks.h"
#include "surface/primitives.h"
#include "test_support.h"

using namespace jz;

namespace {

struct Sphere {
  std::filesystem::path dir;
  surface::Mesh sphere = surface::makeIcosphere(4);
  explicit Sphere(const std::string& tag) : dir(test::freshTempDir(tag)) { io::writeMesh(dir / "sphere.obj", sphere); }
  [[nodiscard]] int faceToward(const Vec3& d) const { return int(test::nearestFace(sphere, glm::normalize(d))); }
  // One placement of pattern at scale, anchored at the face toward d; extra merged into it.
  std::filesystem::path scene(const std::string& pattern, double scale, const Vec3& d,
                              const nlohmann::json& extra = nlohmann::json::object(), const std::string& name = "s.json") {
    nlohmann::json p = {{"pattern", pattern}, {"scale", scale}, {"anchor", {{"face", faceToward(d)}}}};
    p.update(extra);
    const nlohmann::json j = {{"mesh", "sphere.obj"},
                              {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
                              {"placements", {p}}};
    std::ofstream(dir / name) << j.dump(2);
    return dir / name;
  }
  test::CliResult apply(const std::filesystem::path& scene, const std::string& more = "") const {
    return test::runCli("apply " + scene.string() + " --compute cpu -o " + (dir / "out.obj").string() + more);
  }
};

// The message of "jianzhi: error: MESSAGE" (the first line of it).
std::string errorLine(const std::string& out) {
  const std::string tag = "jianzhi: error: ";
  const std::size_t at = out.find(tag);
  if (at == std::string::npos) return "";
  return out.substr(at + tag.size(), out.find('\n', at) - at - tag.size());
}

}  // namespace

TEST(ClosestName, FindsTyposAndNothingForUnrelatedWords) {
  const std::vector<std::string> patterns = {"eye1", "eye2", "nose", "mouth", "flower", "svg"};
  EXPECT_EQ(closestName("mouh", patterns), "mouth");
  EXPECT_EQ(closestName("flowr", patterns), "flower");
  EXPECT_EQ(closestName("nsoe", patterns), "nose");  // a transposition is one edit
  EXPECT_EQ(closestName("FLOWER", patterns), "flower");
  EXPECT_EQ(closestName("flo", patterns), "flower");  // a prefix
  EXPECT_FALSE(closestName("zebra", patterns).has_value());
  EXPECT_FALSE(closestName("nose", patterns).has_value());  // a known name is no typo
  EXPECT_EQ(didYouMean("frnt", {"front", "back"}), " (did you mean 'front'?)");
  EXPECT_EQ(didYouMean("xyz", {"front", "back"}), "");
  EXPECT_EQ(choiceList({"a", "b", "c"}), "a, b or c");
}

// A pattern too large for its anchor: the message says what failed, then the largest scale
// that fits here, and that scale does cut. Not "larger than the model" when it is not.
TEST(CliMessages, TooLargeAPatternIsToldTheLargestScaleThatFits) {
  Sphere fx("msg-scale");
  const auto scene = fx.scene("eye1", 3.5, {0, 0, 1});
  const test::CliResult r = fx.apply(scene);
  ASSERT_EQ(r.code, 2) << r.output;
  const std::string msg = errorLine(r.output);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(msg, m, std::regex("the largest scale that fits at this anchor is about ([0-9.e-]+) \\(now 3.5\\)")))
      << msg;
  // The pattern (radius about 2 at this scale) is not larger than the model (diagonal 3.46).
  EXPECT_EQ(msg.find("is larger than the model"), std::string::npos) << msg;
  // The advice comes before the diagnostics: right after the clause that says what failed.
  const std::size_t what = msg.find("pattern 'eye1' "), advice = msg.find("the largest scale");
  ASSERT_NE(what, std::string::npos) << msg;
  const std::string before = msg.substr(what, advice - what);
  std::size_t separators = 0;
  for (std::size_t i = 0; i + 1 < before.size(); ++i) separators += (before[i] == ':' || before[i] == ';') && before[i + 1] == ' ';
  EXPECT_EQ(separators, 1u) << msg;
  const double fits = std::stod(m[1].str());
  EXPECT_GT(fits, 3.5 / 128);
  EXPECT_LT(fits, 3.5);
  const test::CliResult ok = fx.apply(fx.scene("eye1", fits, {0, 0, 1}, nlohmann::json::object(), "fits.json"));
  EXPECT_EQ(ok.code, 0) << "the advised scale " << fits << " does not cut:\n" << ok.output;
  // --keep-going and --timings=json carry the same advice.
  const test::CliResult kg = test::runCli("apply " + scene.string() + " --compute cpu --keep-going --timings=json -o " +
                                              (fx.dir / "kg.obj").string(),
                                          false);
  ASSERT_EQ(kg.code, kExitPartial) << kg.output;
  const auto j = nlohmann::json::parse(kg.output);
  EXPECT_NE(j["placements"][0]["error"]["message"].get<std::string>().find("the largest scale that fits"),
            std::string::npos)
      << j.dump(2);
}

// A mirrored eye too close to the plane: its partner overlaps it. The message says that
// first, with the anchor's distance to the plane, before the chart diagnostics.
TEST(CliMessages, AMirrorPartnerOverlappingItsOriginalSaysSoFirst) {
  Sphere fx("msg-mirror");
  const Vec3 d = glm::normalize(Vec3(0.04, 0, 1));
  const auto scene = fx.scene("eye1", 0.4, d, {{"mirror", {{"plane", "given"}, {"point", {0, 0, 0}}, {"normal", {1, 0, 0}}}}});
  const test::CliResult r = fx.apply(scene);
  ASSERT_EQ(r.code, 2) << r.output;
  const std::string msg = errorLine(r.output);
  const std::string lead = scene.string() +
                           ": placement 0 (mirror partner) (eye1): it overlaps its original, placement 0: its anchor is ";
  ASSERT_EQ(msg.rfind(lead, 0), 0u) << msg;
  // The distance printed is the anchor's distance to the plane x = 0 (3 significant digits).
  const int face = fx.faceToward(d);
  const auto q = fx.sphere.facePositions(face);
  const double x = std::abs((q[0].x + q[1].x + q[2].x) / 3);
  const double printed = std::stod(msg.substr(lead.size()));
  EXPECT_NEAR(printed, x, 0.01 * x + 1e-3) << msg;
  EXPECT_NE(msg.find("from the mirror plane (the given plane)"), std::string::npos) << msg;

  const test::CliResult kg = fx.apply(scene, " --keep-going");
  ASSERT_EQ(kg.code, kExitPartial) << kg.output;
  EXPECT_NE(kg.output.find("placement 0 (mirror partner) (eye1) not cut: it overlaps its original, placement 0: "),
            std::string::npos)
      << kg.output;
  // Far enough from the plane, the same entry cuts both.
  const auto apart = fx.scene("eye1", 0.4, glm::normalize(Vec3(0.6, 0, 1)),
                              {{"mirror", {{"plane", "given"}, {"point", {0, 0, 0}}, {"normal", {1, 0, 0}}}}}, "apart.json");
  const test::CliResult ok = fx.apply(apart);
  EXPECT_EQ(ok.code, 0) << ok.output;
}

TEST(CliMessages, WrongNamesGetTheirChoicesAndTheNearestOne) {
  Sphere fx("msg-names");
  // An unknown pattern: the nearest one, and the list, svg included.
  {
    const test::CliResult r = fx.apply(fx.scene("mouh", 0.3, {0, 0, 1}));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("unknown pattern 'mouh' (did you mean 'mouth'?)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" and svg)"), std::string::npos) << r.output;
  }
  // An unknown parameter, key and region mode.
  {
    const test::CliResult r = fx.apply(fx.scene("eye1", 0.3, {0, 0, 1}, {{"params", {{"l_ee", 1.0}}}}));
    EXPECT_NE(r.output.find("unknown parameter 'l_ee' (did you mean 'l_e'?)"), std::string::npos) << r.output;
    const test::CliResult k = fx.apply(fx.scene("eye1", 0.3, {0, 0, 1}, {{"scael", 1.0}}));
    EXPECT_NE(k.output.find("scael: unknown key (did you mean 'scale'?)"), std::string::npos) << k.output;
    const test::CliResult mode = fx.apply(fx.scene("eye1", 0.3, {0, 0, 1}, {{"region", {{"mode", "strp"}}}}));
    EXPECT_NE(mode.output.find("got \"strp\" (did you mean 'strip'?)"), std::string::npos) << mode.output;
    const test::CliResult dist = fx.apply(fx.scene("eye1", 0.3, {0, 0, 1}, {{"region", {{"distance", "geodesc"}}}}));
    EXPECT_NE(dist.output.find("(did you mean 'geodesic'?)"), std::string::npos) << dist.output;
  }
  // Enumerated options: every choice, and the nearest.
  {
    const auto scene = fx.scene("eye1", 0.3, {0, 0, 1});
    const test::CliResult c = test::runCli("apply " + scene.string() + " --compute cpx -o " + (fx.dir / "o.obj").string());
    EXPECT_EQ(c.code, 2) << c.output;
    EXPECT_NE(c.output.find("must be one of cpu, gpu or auto, got 'cpx' (did you mean 'cpu'?)"), std::string::npos)
        << c.output;
    const test::CliResult v = test::runCli("render " + (fx.dir / "sphere.obj").string() + " --view frnt -o " +
                                           (fx.dir / "v.png").string());
    EXPECT_EQ(v.code, 2) << v.output;
    EXPECT_NE(v.output.find("--view: must be one of front, back, left, right, top or bottom, got 'frnt' (did you mean 'front'?)"),
              std::string::npos)
        << v.output;
    const test::CliResult l = test::runCli("render " + (fx.dir / "sphere.obj").string() + " --look papr -o " +
                                           (fx.dir / "l.png").string());
    EXPECT_NE(l.output.find("got 'papr' (did you mean 'paper'?)"), std::string::npos) << l.output;
    const test::CliResult t = test::runCli("apply " + scene.string() + " --timings=jsno -o " + (fx.dir / "o.obj").string());
    EXPECT_NE(t.output.find("(did you mean 'json'?)"), std::string::npos) << t.output;
  }
  // A mesh that is not there: the scene file, its key as written, the path tried, the nearest.
  {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(fx.scene("eye1", 0.3, {0, 0, 1})));
    j["mesh"] = "sphre.obj";
    std::ofstream(fx.dir / "typo.json") << j.dump();
    const test::CliResult r = fx.apply(fx.dir / "typo.json");
    EXPECT_EQ(r.code, 2) << r.output;
    const std::string want = (fx.dir / "typo.json").string() + ": mesh: \"sphre.obj\": no such file (tried " +
                             (fx.dir / "sphre.obj").lexically_normal().string() + ") (did you mean 'sphere.obj'?)";
    EXPECT_NE(r.output.find(want), std::string::npos) << r.output << "\nwanted: " << want;
  }
}

// --timings measures every region kind's stages (strips, drawn boundaries and geodesic
// circles go their own way: scene/curve_placement.h), and --timings=json prints a JSON
// object with the error when the scene fails.
TEST(CliTimings, EveryRegionKindHasItsStagesAndAFailureIsJsonToo) {
  Sphere fx("timings-kinds");
  auto at = [&](double x, double y) { return nlohmann::json{{"face", fx.faceToward({x, y, 1})}}; };
  const nlohmann::json placements = {
      {{"pattern", "eye1"}, {"scale", 0.3}, {"anchor", at(0, 0)}, {"region", {{"distance", "geodesic"}}}},
      {{"pattern", "crescent-bars"},
       {"scale", 0.1},
       {"region", {{"mode", "strip"}, {"width", 0.3}, {"curve", {at(-0.5, -1), at(0, -1.1), at(0.5, -1)}}}}},
      {{"pattern", "crescent-region"},
       {"scale", 0.05},
       {"anchor", at(-1, 0.8)},
       {"region", {{"mode", "boundary"}, {"boundary", {at(-1.4, 0.5), at(-0.6, 0.5), at(-0.6, 1.1), at(-1.4, 1.1)}}}}}};
  const nlohmann::json j = {{"mesh", "sphere.obj"},
                            {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
                            {"placements", placements}};
  std::ofstream(fx.dir / "kinds.json") << j.dump(2);
  const test::CliResult r = test::runCli(
      "apply " + (fx.dir / "kinds.json").string() + " --compute cpu --timings=json -o " + (fx.dir / "k.obj").string(), false);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = nlohmann::json::parse(r.output);
  ASSERT_EQ(t["placements"].size(), 3u);
  for (const auto& p : t["placements"]) {
    ASSERT_TRUE(p["cut"].get<bool>()) << p.dump();
    for (const char* stage : {"pattern", "region", "lscm", "fit", "cdt"})
      EXPECT_GT(p["stages_ms"][stage].get<double>(), 0.0) << p["pattern"] << " " << stage;
    // The readout: hole ratio, local scale, chart.
    EXPECT_GT(p["hole_ratio"].get<double>(), 0.5) << p.dump();
    EXPECT_EQ(p["chart"], "lscm") << p.dump();
  }
  // The text table: no stage of a cut placement reads 0.000.
  const test::CliResult text = fx.apply(fx.dir / "kinds.json", " --timings");
  ASSERT_EQ(text.code, 0) << text.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text.output, m, std::regex("\n2 +crescent-region +[0-9]+ +([0-9.]+) +([0-9.]+) +([0-9.]+) +([0-9.]+)")))
      << text.output;
  for (int k = 1; k <= 4; ++k) EXPECT_GT(std::stod(m[k].str()), 0.0) << text.output;
  // The boundary placement's line says what its region is, not "k = 0".
  EXPECT_NE(text.output.find("placement 2 (crescent-region): "), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("(inside the drawn boundary)"), std::string::npos) << text.output;
  EXPECT_EQ(text.output.find("k = 0)"), std::string::npos) << text.output;

  // A scene that fails: still one JSON object on stdout, with the error.
  const test::CliResult bad = test::runCli("apply " + fx.scene("eye1", 50, {0, 0, 1}).string() +
                                               " --compute cpu --timings=json -o " + (fx.dir / "bad.obj").string(),
                                           false);
  ASSERT_EQ(bad.code, 2) << bad.output;
  const auto e = nlohmann::json::parse(bad.output);
  EXPECT_EQ(e["error"]["code"], "pattern does not fit") << e.dump();
  EXPECT_NE(e["error"]["message"].get<std::string>().find("placement 0 (eye1)"), std::string::npos) << e.dump();
  EXPECT_EQ(e["error"]["exit"], 2);
}

// -v names the placement a log line is about: the second placement's mirror is "placement 1".
TEST(CliVerbose, NamesTheRightPlacement) {
  Sphere fx("verbose-names");
  const nlohmann::json mirror = {{"plane", "given"}, {"point", {0, 0, 0}}, {"normal", {1, 0, 0}}};
  const nlohmann::json j = {
      {"mesh", "sphere.obj"},
      {"camera", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
      {"placements",
       {{{"pattern", "nose"}, {"scale", 0.2}, {"anchor", {{"face", fx.faceToward({0, -1, 1})}}}},
        {{"pattern", "eye1"}, {"scale", 0.2}, {"anchor", {{"face", fx.faceToward({0.5, 0.3, 1})}}}, {"mirror", mirror}}}}};
  std::ofstream(fx.dir / "v.json") << j.dump(2);
  const test::CliResult r = fx.apply(fx.dir / "v.json", " -v");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("placement 1 (eye1): mirrored in the given plane"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("placement 0 (eye1): mirrored"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("placement 0: mirrored"), std::string::npos) << r.output;
}
