#include "io/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "core/error.h"

namespace jz::io {

void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorCode::IoError, path.string() + ": folder " + dir.string() + " does not exist");
  // Keep the extension last: writers such as OpenMesh pick the format from it.
  const fs::path tmp = dir / (path.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                              path.extension().string());
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(ErrorCode::IoError, path.string() + ": cannot write (" + ec.message() + ")");
  }
}

void writeTextAtomically(const std::filesystem::path& path, const std::string& text) {
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw Error(ErrorCode::IoError, path.string() + ": cannot open for writing");
    f << text;
    f.close();
    if (!f) throw Error(ErrorCode::IoError, path.string() + ": write failed");
  });
}

}  // namespace jz::io
