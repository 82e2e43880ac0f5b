#pragma once
// Progress of a long loop on stderr: a bar redrawn in place when stderr is a terminal
// (frame i/N, elapsed, remaining), one plain line per step otherwise (logs, pipes, tests).
#include <chrono>
#include <string>

namespace jz::cli {

class Progress {
 public:
  explicit Progress(int total);
  /// Step i (1-based) is done; note is appended (e.g. "t = 0.5 s").
  void step(int i, const std::string& note);
  /// Ends the bar's line (terminal only): before finishing, or before printing a message.
  void finish();
  [[nodiscard]] double elapsedSeconds() const;

 private:
  int total_;
  bool tty_;
  bool open_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace jz::cli
