#pragma once
// Running build/jianzhi from a test: the validation layer is on for every command, and any
// message fails it (exit 1). Captures stdout (and stderr, unless separated) and the exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace jz::test {

struct CliResult {
  int code = -1;       // exit status; -1 if killed by a signal
  std::string output;  // stdout, plus stderr when mergeStderr
};
using CliRun = CliResult;

/// A shell command line as it is: its stdout (add 2>&1 for stderr) and exit code.
inline CliResult runShell(const std::string& cmd) {
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), int(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// raw: args is the whole command line (e.g. with environment variables), not jianzhi's arguments.
inline CliResult runCli(const std::string& args, bool mergeStderr = true, bool raw = false) {
  return runShell("JZ_VULKAN_VALIDATION=1 " + (raw ? "" : std::string(JZ_BINARY) + " ") + args +
                  (mergeStderr ? " 2>&1" : " 2>/dev/null"));
}

/// jianzhi's arguments, stdout and stderr together.
inline CliResult run(const std::string& args) { return runCli(args); }

}  // namespace jz::test
