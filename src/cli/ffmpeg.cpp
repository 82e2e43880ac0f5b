#include "cli/ffmpeg.h"

#include <cstdlib>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"

extern char** environ;

namespace jz::cli {

std::filesystem::path findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path p = std::filesystem::path(dir) / "ffmpeg";
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  throw Error(ErrorCode::Environment,
              "--mp4 needs the ffmpeg executable, and there is none on PATH: install the Debian "
              "package ffmpeg (tools/jz installs it), or leave out --mp4 (the PNG frames are "
              "written either way)");
}

void encodeMp4(const std::filesystem::path& ffmpeg, const std::string& pattern, int frames,
               double fps, const std::filesystem::path& out) {
  io::writeAtomically(out, [&](const std::filesystem::path& tmp) {
    std::ostringstream rate;
    rate.precision(12);
    rate << fps;
    // Even sizes for yuv420p; -frames:v so frames left in the folder by a longer run are not
    // taken; -nostdin so ffmpeg does not read the terminal.
    std::vector<std::string> args = {ffmpeg.string(), "-nostdin", "-y", "-loglevel", "error",
                                     "-framerate", rate.str(), "-start_number", "1",
                                     "-i", pattern, "-frames:v", std::to_string(frames),
                                     "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                     "-c:v", "libx264", "-pix_fmt", "yuv420p", "-f", "mp4",
                                     tmp.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
      throw Error(ErrorCode::Environment, out.string() + ": cannot start " + ffmpeg.string());
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) throw Error(ErrorCode::IoError, out.string() + ": lost the ffmpeg process");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw Error(ErrorCode::IoError, out.string() + ": ffmpeg failed (" +
                                          (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                             : std::string("killed by a signal")) +
                                          "); no MP4 written");
  });
}

}  // namespace jz::cli
