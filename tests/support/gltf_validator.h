#pragma once
// Runs the Khronos glTF validator (tools/gltf_validate.mjs on the npm package gltf-validator,
// installed by tools/jz into .gl/node) on files the tests wrote. When it is missing, one
// `npm install` is tried; if that fails too (no npm, no network) the caller skips.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <string>
#include <vector>

namespace jz::test {

struct ValidatorRun {
  bool available = false;
  std::string why;     // when not available
  int status = -1;     // exit status: 0 = no errors, no warnings
  std::string output;  // the validator's lines
};

inline std::string runCommand(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int rc = pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

inline ValidatorRun validateGltf(const std::vector<std::filesystem::path>& files) {
  ValidatorRun r;
  const std::filesystem::path src = JZ_SOURCE_DIR;
  const std::filesystem::path module = src / ".gl/node/node_modules/gltf-validator/package.json";
  int status = 0;
  runCommand("node --version", &status);
  if (status != 0) {
    r.why = "node is not installed (tools/jz installs nodejs and the validator)";
    return r;
  }
  if (!std::filesystem::exists(module)) {
    const std::string log = runCommand("npm install --silent --no-audit --no-fund --prefix '" +
                                           (src / ".gl/node").string() + "' gltf-validator",
                                       &status);
    if (status != 0 || !std::filesystem::exists(module)) {
      r.why = "gltf-validator is not installed and npm could not fetch it (offline?): " + log;
      return r;
    }
  }
  r.available = true;
  std::string cmd = "node '" + (src / "tools/gltf_validate.mjs").string() + "'";
  for (const auto& f : files) cmd += " '" + f.string() + "'";
  r.output = runCommand(cmd, &r.status);
  return r;
}

}  // namespace jz::test
