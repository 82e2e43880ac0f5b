#pragma once
// Wall-clock stage timings (the steady clock: never jumps with the system time).
#include <chrono>

namespace jz {

using Clock = std::chrono::steady_clock;

/// Milliseconds from t0 to now.
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace jz
