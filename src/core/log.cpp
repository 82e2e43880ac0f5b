#include "core/log.h"

#include <atomic>
#include <iostream>

namespace jz::log {
namespace {
std::atomic<Level> gLevel{Level::Warn};
}

void setLevel(Level l) { gLevel = l; }
Level level() { return gLevel; }

void write(Level l, const std::string& message) {
  static const char* names[] = {"debug", "info", "warning", "error"};
  std::cerr << "jianzhi: " << names[static_cast<int>(l)] << ": " << message << "\n";
}

}  // namespace jz::log
