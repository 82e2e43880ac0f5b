// The command line under hostile use, without a GPU: outputs are checked before any work and
// written all or nothing (a command killed while writing leaves the old file intact); exit
// codes by class (2 input, 3 environment, 1 bug); errors as JSON with --json; options the same
// way on every subcommand.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_run.h"
#include "core/error.h"
#include "io/output_set.h"
#include "test_support.h"

using namespace jz;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::size_t filesIn(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

// A scene with no placements over a mesh: apply needs no GPU.
void writeScene(const std::filesystem::path& scene, const std::string& mesh) {
  const nlohmann::json j = {{"mesh", mesh},
                            {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
                            {"placements", nlohmann::json::array()}};
  std::ofstream(scene) << j.dump(2);
}

}  // namespace

TEST(OutputSet, ChecksEveryPathFirstAndWritesAllOrNothing) {
  const auto dir = test::freshTempDir("outset");
  std::ofstream(dir / "in.obj") << "input";
  {
    io::OutputSet outs({dir / "in.obj"});
    EXPECT_THROW(outs.add(dir / "missing" / "x.png", {".png"}, "--png"), Error);
    EXPECT_THROW(outs.add(dir / "x.jpg", {".png"}, "-o"), Error);
    EXPECT_THROW(outs.add(dir / "in.obj", {".obj"}, "-o"), Error);
    const std::size_t a = outs.add(dir / "a.obj", {".obj"}, "-o");
    EXPECT_THROW(outs.add(dir / "a.obj", {".obj"}, "-o"), Error);
    std::ofstream(outs.temporary(a)) << "a";
    // Destroyed without commit: the temporary goes, nothing new is left.
  }
  EXPECT_EQ(filesIn(dir), 1u);
  io::OutputSet outs;
  const std::size_t a = outs.add(dir / "a.obj", {".obj"}, "-o");
  const std::size_t b = outs.add(dir / "b.PNG", {".png"}, "--png");
  std::ofstream(outs.temporary(a)) << "a";
  EXPECT_THROW(outs.commit(), Error);  // b was never written
  std::ofstream(outs.temporary(b)) << "b";
  outs.commit();
  EXPECT_EQ(slurp(dir / "a.obj"), "a");
  EXPECT_EQ(slurp(dir / "b.PNG"), "b");
  EXPECT_EQ(filesIn(dir), 3u);
}

TEST(CliReliability, AFailedCommandLeavesNoNewFile) {
  const auto dir = test::freshTempDir("cli-nofile");
  writeScene(dir / "s.json", test::dataPath("npm_bunny.obj").string());
  // The reported case: the PNG's folder is missing, so nothing is written, not even out.obj.
  test::CliResult r = test::runCli("apply " + (dir / "s.json").string() + " -o " + (dir / "out.obj").string() +
                                   " --png " + (dir / "missing_folder" / "x.png").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("missing_folder"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.obj"));
  // Extensions are checked before any work.
  r = test::runCli("apply " + (dir / "s.json").string() + " -o " + (dir / "out.stl").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("must end in .obj, .ply"), std::string::npos) << r.output;
  r = test::runCli("render " + test::dataPath("npm_bunny.obj").string() + " -o " + (dir / "x.jpg").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("x.jpg: -o must end in .png"), std::string::npos) << r.output;
  EXPECT_EQ(filesIn(dir), 1u) << "only the scene";
  // The input is never the output.
  r = test::runCli("apply " + (dir / "s.json").string() + " -o " + test::dataPath("npm_bunny.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("refusing to overwrite an input"), std::string::npos) << r.output;
}

TEST(CliReliability, KilledWhileWritingTheOldFileIsIntact) {
  // A mesh large enough that writing it takes a while: a 400x400 grid (320k triangles).
  const auto dir = test::freshTempDir("cli-kill");
  {
    std::ofstream f(dir / "grid.obj");
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) f << "v " << i * 0.001 << ' ' << j * 0.001 << " 0.000123456789\n";
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int a = i * (n + 1) + j + 1, b = a + 1, c = a + n + 1, d = c + 1;
        f << "f " << a << ' ' << c << ' ' << b << "\nf " << b << ' ' << c << ' ' << d << "\n";
      }
  }
  writeScene(dir / "s.json", "grid.obj");
  const std::string old = "the old file\n";
  std::ofstream(dir / "out.obj") << old;
  bool sawTemporary = false;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string scene = (dir / "s.json").string(), out = (dir / "out.obj").string();
    ::execl(JZ_BINARY, JZ_BINARY, "apply", scene.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it as soon as a temporary appears, i.e. during the write.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!sawTemporary && std::chrono::steady_clock::now() < deadline) {
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) sawTemporary = true;
    if (!sawTemporary) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(sawTemporary) << "the command never started writing";
  EXPECT_TRUE(WIFSIGNALED(status)) << "the command finished before it was killed";
  EXPECT_EQ(slurp(dir / "out.obj"), old);
  // The killed command's temporaries are left (nothing runs at SIGKILL); the next command
  // writing out.obj removes them, and not those of a process still alive (this test's).
  auto temporaries = [&] {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  EXPECT_FALSE(temporaries().empty());
  const std::string live = ".out.tmp-" + std::to_string(::getpid()) + "-0.obj";
  std::ofstream(dir / live) << "another command's, being written";
  std::filesystem::copy_file(test::dataPath("npm_bunny.obj"), dir / "bunny.obj");
  writeScene(dir / "small.json", "bunny.obj");
  const test::CliResult again = test::runCli("apply " + (dir / "small.json").string() + " -o " + (dir / "out.obj").string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(temporaries(), std::vector<std::string>{live});
  EXPECT_NE(slurp(dir / "out.obj"), old);
}

TEST(CliReliability, ErrorClassesHaveTheirExitCodes) {
  EXPECT_EQ(exitCode(errorClass(ErrorCode::ParseError)), 2);
  EXPECT_EQ(exitCode(errorClass(ErrorCode::PatternDoesNotFit)), 2);
  EXPECT_EQ(exitCode(errorClass(ErrorCode::GpuError)), 3);
  EXPECT_EQ(exitCode(errorClass(ErrorCode::Environment)), 3);
  EXPECT_EQ(exitCode(errorClass(ErrorCode::Internal)), 1);
  EXPECT_EQ(exitCode(errorClass(ErrorCode::SolverFailed)), 1);
  // No Vulkan device: an environment problem, exit 3, with its own message.
  const auto dir = test::freshTempDir("cli-env");
  const test::CliResult r = test::runCli("VK_ICD_FILENAMES=" + (dir / "none.json").string() + " " +
                                         std::string(JZ_BINARY) + " render " +
                                         test::dataPath("npm_bunny.obj").string() + " -o " + (dir / "x.png").string(),
                                         true, /*raw=*/true);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("environment problem"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST(CliReliability, AMissingProgramIsAnEnvironmentErrorAndLeavesNoFolder) {
  // rsvg-convert (gallery) and ffmpeg (animate --mp4) missing from PATH: exit 3 naming the
  // program and its Debian package; neither the gallery folder nor the frame folder is created.
  const auto dir = test::freshTempDir("cli-missing-program");
  test::CliResult r = test::runCli("PATH=/nonexistent " + std::string(JZ_BINARY) + " gallery -o " +
                                   (dir / "g").string(), true, /*raw=*/true);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("rsvg-convert"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("librsvg2-bin"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "g"));
  const nlohmann::json s = {{"mesh", test::dataPath("npm_bunny.obj").string()},
                            {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 32}, {"height", 32}}},
                            {"placements", nlohmann::json::array()}};
  std::ofstream(dir / "s.json") << s.dump();
  r = test::runCli("PATH=/nonexistent " + std::string(JZ_BINARY) + " animate " + (dir / "s.json").string() +
                       " -o " + (dir / "f").string() + " --mp4 " + (dir / "x.mp4").string(),
                   true, /*raw=*/true);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "f"));
  EXPECT_FALSE(std::filesystem::exists(dir / "x.mp4"));
}

TEST(CliReliability, AGalleryThatFailsHalfwayLeavesNoNewFileAndTheOldOnesIntact) {
  // An rsvg-convert that fails (a stand-in on PATH, saying which files it was given): before,
  // the folder and the first SVG were left behind; the gallery is now one set of outputs,
  // renamed into place at the end.
  const auto dir = test::freshTempDir("cli-gallery-fails");
  auto standIn = [&](const std::string& folder, const std::string& body) {
    std::filesystem::create_directories(dir / folder);
    std::ofstream(dir / folder / "rsvg-convert") << "#!/bin/sh\n" << body << "\n";
    std::filesystem::permissions(dir / folder / "rsvg-convert", std::filesystem::perms::owner_all);
    return "PATH=" + (dir / folder).string() + ":/usr/bin:/bin " + std::string(JZ_BINARY);
  };
  // rsvg-convert -b white -o PNG SVG
  const std::string failing = standIn("bin", "echo \"cannot write $4 from $5\" >&2; exit 1");
  test::CliResult r = test::runCli(failing + " gallery -o " + (dir / "new").string(), true, true);
  EXPECT_EQ(r.code, 2) << r.output;
  // Its words, with the temporaries it was given named as the files they become.
  EXPECT_NE(r.output.find((dir / "new" / "eye1.png").string() + ": rsvg-convert failed on " +
                          (dir / "new" / "eye1.svg").string() + " (cannot write " +
                          (dir / "new" / "eye1.png").string() + " from " + (dir / "new" / "eye1.svg").string() + ")"),
            std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(".tmp-"), std::string::npos) << r.output;
  std::filesystem::create_directories(dir / "old");
  std::ofstream(dir / "old" / "eye1.svg") << "old";
  r = test::runCli(failing + " gallery -o " + (dir / "old").string(), true, true);
  EXPECT_EQ(r.code, 2) << r.output;
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"bin", "old"}));  // no new folder, no temporary
  std::vector<std::string> inOld;
  for (const auto& e : std::filesystem::directory_iterator(dir / "old")) inOld.push_back(e.path().filename().string());
  EXPECT_EQ(inOld, (std::vector<std::string>{"eye1.svg"}));
  std::ifstream in(dir / "old" / "eye1.svg");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "old");
  // A gallery whose parent folder does not exist is refused before anything is made.
  r = test::runCli(failing + " gallery -o " + (dir / "no" / "such").string(), true, true);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  // "DIR/" names DIR: a new folder given with a trailing slash (its parent_path() is DIR).
  const std::string working = standIn("bin-ok", "printf png > \"$4\"");
  r = test::runCli(working + " gallery -o " + (dir / "slash").string() + "/", true, true);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "slash" / "eye1.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "slash" / "fig2.svg"));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CliReliability, JsonErrorsAndScenesThatAreNotScenes) {
  const auto dir = test::freshTempDir("cli-json");
  // A number that overflows a double names its key and line, exit 2 (not an internal error).
  std::ofstream(dir / "big.json") << "{\"mesh\": \"m.obj\",\n \"camera\": {\"eye\": [0, 0, 1e999]}}\n";
  test::CliResult r = test::runCli("apply " + (dir / "big.json").string() + " -o " + (dir / "o.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("big.json:2: camera.eye[2]: number '1e999' overflows a double"), std::string::npos) << r.output;
  // apply on a mesh says so.
  r = test::runCli("apply " + test::dataPath("npm_bunny.obj").string() + " -o " + (dir / "o.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("expected a scene JSON, got a mesh"), std::string::npos) << r.output;
  // --json: the error is JSON on stdout.
  r = test::runCli("info " + (dir / "nothing.obj").string() + " --json", /*mergeStderr=*/false);
  EXPECT_EQ(r.code, 2);
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["error"]["class"], "input");
  EXPECT_EQ(j["error"]["exit"], 2);
  EXPECT_NE(j["error"]["message"].get<std::string>().find("nothing.obj: no such file"), std::string::npos);
  // An integer parameter refuses a fraction, naming the key.
  const nlohmann::json s = {{"mesh", test::dataPath("npm_bunny.obj").string()},
                            {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"width", 64}, {"height", 64}}},
                            {"placements", {{{"pattern", "circular"}, {"params", {{"n", 7.5}}}, {"anchor", {{"face", 1}}}}}}};
  std::ofstream(dir / "frac.json") << s.dump();
  r = test::runCli("apply " + (dir / "frac.json").string() + " -o " + (dir / "o.obj").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("placements[0].params.n: must be a whole number"), std::string::npos) << r.output;
}

TEST(CliReliability, OptionsWorkTheSameWayOnEverySubcommand) {
  const test::CliResult version = test::runCli("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.output.rfind("jianzhi ", 0), 0u) << version.output;
  // -v before or after the subcommand.
  const std::string fin = test::dataPath("defect_fin.obj").string();
  for (const std::string& args : {"-v info " + fin, "info " + fin + " -v", "info --verbose " + fin}) {
    const test::CliResult r = test::runCli(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("non-manifold edge: vertices 1 2"), std::string::npos) << args << "\n" << r.output;
  }
  // -o and --out on every command that writes.
  const auto dir = test::freshTempDir("cli-opts");
  writeScene(dir / "s.json", test::dataPath("npm_bunny.obj").string());
  for (const char* flag : {"-o", "--out"}) {
    const std::string out = (dir / (std::string("o") + flag + ".obj")).string();
    const test::CliResult r = test::runCli("apply " + (dir / "s.json").string() + " " + flag + " " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(out));
  }
  const test::CliResult help = test::runCli("demo --help");
  EXPECT_NE(help.output.find("-o,--out"), std::string::npos) << help.output;
}
