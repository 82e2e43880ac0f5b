#include "test_support.h"

#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace jz::test {
namespace {

// The folders this process made, removed at its exit: every run left them in /tmp before
// (770 folders, 440 MB after a few weeks of runs). Children that exec or _exit never run it.
class MadeFolders {
 public:
  void add(const std::filesystem::path& dir) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }
  ~MadeFolders() {
    if (const char* keep = std::getenv("JZ_KEEP_TEST_FILES"); keep && *keep && std::string(keep) != "0") return;
    std::error_code ignored;
    for (const auto& d : dirs_) std::filesystem::remove_all(d, ignored);
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> dirs_;
};

MadeFolders& madeFolders() {
  static MadeFolders folders;
  return folders;
}

}  // namespace

std::filesystem::path dataPath(const std::string& name) {
  return std::filesystem::path(JZ_TEST_DATA) / name;
}

std::filesystem::path examplePath(const std::string& name) {
  return std::filesystem::path(JZ_SOURCE_DIR) / "examples" / name;
}

std::filesystem::path freshTempDir(const std::string& tag) {
  auto dir = std::filesystem::temp_directory_path() /
             ("jz-test-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  madeFolders().add(dir);
  return dir;
}

}  // namespace jz::test
