#include "cli/progress.h"

#include <cstdio>
#include <unistd.h>

namespace jz::cli {

Progress::Progress(int total)
    : total_(total), tty_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

double Progress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::step(int i, const std::string& note) {
  const double elapsed = elapsedSeconds();
  const double remaining = i > 0 ? elapsed / i * (total_ - i) : 0;
  if (!tty_) {
    std::fprintf(stderr, "frame %d/%d %s elapsed %.1f s remaining %.1f s\n", i, total_, note.c_str(),
                 elapsed, remaining);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? i * kWidth / total_ : kWidth;
  std::string bar(std::size_t(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r[%s] frame %d/%d  %s  elapsed %.1f s  remaining %.1f s   ", bar.c_str(), i,
               total_, note.c_str(), elapsed, remaining);
  std::fflush(stderr);
  open_ = true;
}

void Progress::finish() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
}

}  // namespace jz::cli
