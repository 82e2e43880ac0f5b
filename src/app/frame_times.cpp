#include "app/frame_times.h"

#include <algorithm>

#include <sys/resource.h>

namespace jz::app {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void FrameTimes::add(const FrameTime& ft, Clock::time_point start, double cpuNow) {
  if (!frames_.empty() && frames_.back().intervalMs == 0) {
    frames_.back().intervalMs = seconds(lastStart_, start) * 1e3;
    frames_.back().cpuMs = (cpuNow - lastStartCpu_) * 1e3;
  }
  lastStart_ = start;
  lastStartCpu_ = cpuNow;
  ++count_;
  if (keep_) frames_.push_back(ft);
}

void FrameTimes::addIdle(double wallSeconds, double cpu) {
  idleWall_ += wallSeconds;
  idleCpu_ += cpu;
}

std::string FrameTimes::json(std::size_t previewsShown) const {
  std::string text = "{\"frames\": [";
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const FrameTime& f = frames_[i];
    text += (i ? ", " : "") + std::string("{\"ms\": ") + std::to_string(f.ms) +
            ", \"gpu_ms\": " + std::to_string(f.gpuMs) + ", \"present_ms\": " + std::to_string(f.presentMs) +
            ", \"input_ms\": " + std::to_string(f.inputMs) + ", \"upload_ms\": " + std::to_string(f.uploadMs) +
            ", \"window_ms\": " + std::to_string(f.windowMs) + ", \"ui_ms\": " + std::to_string(f.uiMs) +
            ", \"acquire_ms\": " + std::to_string(f.acquireMs) + ", \"record_ms\": " + std::to_string(f.recordMs) +
            ", \"look_ms\": " + std::to_string(f.lookMs) + ", \"interval_ms\": " + std::to_string(f.intervalMs) +
            ", \"cpu_ms\": " + std::to_string(f.cpuMs) + ", \"ui_redrawn\": " + (f.uiRedrawn ? "1" : "0") +
            ", \"gesture\": " + (f.gesture ? "true" : "false") + "}";
  }
  text += "], \"previews\": " + std::to_string(previewsShown) + ", \"idle\": {\"wall_s\": " +
          std::to_string(idleWall_) + ", \"cpu_s\": " + std::to_string(idleCpu_) + "}}\n";
  return text;
}

double ShownFrameTime::update(double lastMs, std::size_t frameCount, Clock::time_point now) {
  if (frame_ == 0 || (seconds(at_, now) > 1.0 && frameCount >= frame_ + 30)) {
    shownMs_ = lastMs;
    at_ = now;
    frame_ = std::max<std::size_t>(1, frameCount);
  }
  return shownMs_;
}

}  // namespace jz::app
