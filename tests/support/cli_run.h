#pragma once
// Running build/jianzhi from a test: the validation layer is on for every command, and any
// message fails it (exit 1).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace jz::test {

struct CliRun {
  int code = -1;
  std::string output;  // stdout + stderr
};

inline CliRun run(const std::string& args) {
  const std::string cmd = "JZ_VULKAN_VALIDATION=1 " + std::string(JZ_BINARY) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), int(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace jz::test
