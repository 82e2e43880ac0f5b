#pragma once
// Minimal leveled logging to stderr. Quiet by default in tests; the CLI raises it with -v.
#include <sstream>
#include <string>

namespace jz::log {

enum class Level { Debug = 0, Info = 1, Warn = 2, Error = 3, Off = 4 };

void setLevel(Level level);
Level level();
void write(Level level, const std::string& message);

template <typename... Args>
void info(const Args&... args) {
  if (level() > Level::Info) return;
  std::ostringstream os;
  (os << ... << args);
  write(Level::Info, os.str());
}
template <typename... Args>
void warn(const Args&... args) {
  if (level() > Level::Warn) return;
  std::ostringstream os;
  (os << ... << args);
  write(Level::Warn, os.str());
}
template <typename... Args>
void debug(const Args&... args) {
  if (level() > Level::Debug) return;
  std::ostringstream os;
  (os << ... << args);
  write(Level::Debug, os.str());
}

}  // namespace jz::log
