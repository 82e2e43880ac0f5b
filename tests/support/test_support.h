#pragma once
// Shared helpers for the test executables: paths to the committed test meshes.
#include <filesystem>
#include <string>

namespace jz::test {

/// Absolute path of a file under tests/data (committed; a plain clone is enough).
std::filesystem::path dataPath(const std::string& name);

/// Absolute path of a file under examples/.
std::filesystem::path examplePath(const std::string& name);

/// A fresh, empty temporary folder for one test's outputs, removed when the test program
/// exits (JZ_KEEP_TEST_FILES=1 keeps it, to look at what a test wrote).
std::filesystem::path freshTempDir(const std::string& tag);

}  // namespace jz::test
