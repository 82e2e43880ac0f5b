#include "test_support.h"

#include <unistd.h>

namespace jz::test {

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
  return dir;
}

}  // namespace jz::test
