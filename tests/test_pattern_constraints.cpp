// Each pattern publishes the rules between its parameters and, where its default layout is
// cheap to build, where it stops building as one parameter moves (pattern/default_ranges.h):
// the published ends build and just past them the pattern is refused; `patterns --json` and
// docs/patterns.md (the pattern reference) carry them.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "core/error.h"
#include "pattern/default_ranges.h"
#include "pattern/pattern_registry.h"
#include "test_support.h"

using namespace jz;

namespace {

bool builds(const std::string& id, const std::string& name, double v) {
  pattern::PatternInput in;
  std::vector<std::string> warnings;
  in.warnings = &warnings;
  try {
    in.params = pattern::resolveParams(pattern::patternInfo(id), {{name, v}});
    return !pattern::buildPattern(id, in).empty();
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

TEST(PatternConstraints, PublishedRangesBuildAtTheirEndsAndNotPastThem) {
  std::size_t ends = 0;
  for (const auto& info : pattern::allPatterns()) {
    for (const auto& r : pattern::buildableRanges(info)) {
      const auto* spec = pattern::findParam(info, r.name);
      ASSERT_NE(spec, nullptr) << info.id << " " << r.name;
      EXPECT_LE(r.lo, spec->defaultValue);
      EXPECT_GE(r.hi, spec->defaultValue);
      EXPECT_TRUE(builds(info.id, r.name, r.lo)) << info.id << " " << r.name << " = " << r.lo;
      EXPECT_TRUE(builds(info.id, r.name, r.hi)) << info.id << " " << r.name << " = " << r.hi;
      const double eps = spec->integer ? 1 : (spec->maxValue - spec->minValue) / 1000;
      if (r.lo - eps >= spec->minValue) {
        EXPECT_FALSE(builds(info.id, r.name, r.lo - eps)) << info.id << " " << r.name << " below " << r.lo;
        ++ends;
      }
      if (r.hi + eps <= spec->maxValue) {
        EXPECT_FALSE(builds(info.id, r.name, r.hi + eps)) << info.id << " " << r.name << " above " << r.hi;
        ++ends;
      }
    }
  }
  EXPECT_GT(ends, 10u) << "the ranges should find where the defaults stop building";
}

TEST(PatternConstraints, TheRulesAreTheOnesTheBuildChecks) {
  // eye2 (eye1 without the pupil): w_e >= gap + l_w, else refused, the crescents overlapping.
  const auto& eye = pattern::patternInfo("eye2");
  ASSERT_FALSE(eye.constraints.empty());
  EXPECT_NE(eye.constraints[1].find("w_e >= gap + l_w"), std::string::npos);
  pattern::PatternInput in;
  in.params = pattern::resolveParams(eye, {{"w_e", 0.2}, {"gap", 0.05}, {"l_w", 0.16}});
  EXPECT_THROW((void)pattern::buildPattern("eye2", in), Error);
  in.params = pattern::resolveParams(eye, {{"w_e", 0.2}, {"gap", 0.05}, {"l_w", 0.14}});  // w_e = gap + l_w + 0.01
  EXPECT_NO_THROW((void)pattern::buildPattern("eye2", in));
  // mouth: gap < w_m / 2.
  in.params = pattern::resolveParams(pattern::patternInfo("mouth"), {{"w_m", 0.4}, {"gap", 0.2}});
  EXPECT_THROW((void)pattern::buildPattern("mouth", in), Error);
}

TEST(PatternConstraints, PatternsJsonAndTheDocsCarryThem) {
  const test::CliResult r = test::runCli("patterns --json", false);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  std::ifstream f(std::string(JZ_SOURCE_DIR) + "/docs/patterns.md");
  const std::string doc((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(doc.empty());
  bool anyRange = false;
  for (const auto& p : j) {
    const auto& info = pattern::patternInfo(p["id"].get<std::string>());
    EXPECT_EQ(p["constraints"].get<std::vector<std::string>>(), info.constraints) << p["id"];
    for (const auto& c : info.constraints) EXPECT_NE(doc.find(c), std::string::npos) << "docs/patterns.md lacks: " << c;
    EXPECT_NE(doc.find("`" + info.id + "`"), std::string::npos) << info.id;
    for (const auto& [name, range] : p["buildable_at_defaults"].items()) {
      anyRange = true;
      EXPECT_LE(range["min"].get<double>(), range["max"].get<double>()) << p["id"] << " " << name;
    }
  }
  EXPECT_TRUE(anyRange);
}
