#include "io/output_set.h"

#include <unistd.h>

#include <algorithm>

#include "core/error.h"

namespace jz::io {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

OutputSet::OutputSet(std::vector<fs::path> inputs) : inputs_(std::move(inputs)) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (const Item& it : items_) fs::remove(it.tmp, ec);
}

std::size_t OutputSet::add(const fs::path& path, const std::vector<std::string>& extensions,
                           const std::string& what) {
  const std::string name = path.string();
  const std::string ext = lowerExtension(path);
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string list;
    for (const auto& e : extensions) list += (list.empty() ? "" : ", ") + e;
    throw Error(ErrorCode::InvalidArgument, name + ": " + what + " must end in " + list +
                                                (ext.empty() ? " (it has no extension)" : ", not " + ext));
  }
  std::error_code ec;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorCode::IoError, name + ": " + what + ": folder " + dir.string() + " does not exist");
  if (fs::is_directory(path, ec))
    throw Error(ErrorCode::InvalidArgument, name + ": " + what + " is a folder, not a file");
  for (const auto& in : inputs_)
    if (fs::exists(path, ec) && fs::equivalent(path, in, ec))
      throw Error(ErrorCode::InvalidArgument,
                  name + ": refusing to overwrite an input file (" + in.string() + ")");
  for (const Item& it : items_)
    if (it.path.lexically_normal() == path.lexically_normal() ||
        (fs::exists(path, ec) && fs::equivalent(path, it.path, ec)))
      throw Error(ErrorCode::InvalidArgument, name + ": named as two outputs");
  // The extension stays last: writers pick the format from it.
  Item item{path, dir / ("." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                         std::to_string(items_.size()) + ext)};
  items_.push_back(item);
  return items_.size() - 1;
}

void OutputSet::commit() {
  std::error_code ec;
  for (const Item& it : items_)
    if (!fs::exists(it.tmp, ec))
      throw Error(ErrorCode::Internal, it.path.string() + ": the output was not written");
  for (const Item& it : items_) {
    fs::rename(it.tmp, it.path, ec);
    if (ec) throw Error(ErrorCode::IoError, it.path.string() + ": cannot write (" + ec.message() + ")");
  }
  committed_ = true;
}

}  // namespace jz::io
