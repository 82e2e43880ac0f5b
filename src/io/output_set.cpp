#include "io/output_set.h"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>

#include <algorithm>
#include <fstream>

#include "core/error.h"

namespace jz::io {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

namespace {

// A killed command (SIGKILL, a power cut) leaves its temporaries: ".NAME.tmp-PID-..." beside
// each output (and a writer's own ".NAME.tmp-PID-N.tmp-PID.ext" inside that), ".DIR.tmp-PID-dK"
// for a new folder. The next command writing the same output removes those whose process is
// gone; a live one (another command writing it now) is left alone.
void removeStaleTemporaries(const fs::path& dir, const std::string& name) {
  const std::string prefix = "." + name + ".tmp-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.compare(0, prefix.size(), prefix) != 0) continue;
    std::size_t i = prefix.size(), digits = 0;
    long pid = 0;
    while (i < f.size() && digits < 10 && std::isdigit(static_cast<unsigned char>(f[i]))) {
      pid = pid * 10 + (f[i++] - '0');
      ++digits;
    }
    if (digits == 0 || i >= f.size() || f[i] != '-' || pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace

OutputSet::OutputSet(std::vector<fs::path> inputs) : inputs_(std::move(inputs)) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (const Item& it : items_) fs::remove(it.tmp, ec);
  for (const Folder& d : folders_)
    if (!d.tmp.empty()) fs::remove_all(d.tmp, ec);
}

void OutputSet::writeText(std::size_t i, const std::string& text) const {
  std::ofstream f(items_.at(i).tmp, std::ios::binary);
  if (!f) throw Error(ErrorCode::IoError, items_[i].path.string() + ": cannot open for writing");
  f << text;
  f.close();
  if (!f) throw Error(ErrorCode::IoError, items_[i].path.string() + ": write failed");
}

void OutputSet::check(const fs::path& path, const std::vector<std::string>& extensions,
                      const std::string& what) const {
  const std::string name = path.string();
  const std::string ext = lowerExtension(path);
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string list;
    for (const auto& e : extensions) list += (list.empty() ? "" : ", ") + e;
    throw Error(ErrorCode::InvalidArgument, name + ": " + what + " must end in " + list +
                                                (ext.empty() ? " (it has no extension)" : ", not " + ext));
  }
  std::error_code ec;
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
}

std::size_t OutputSet::add(const fs::path& path, const std::vector<std::string>& extensions,
                           const std::string& what) {
  std::error_code ec;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorCode::IoError, path.string() + ": " + what + ": folder " + dir.string() + " does not exist");
  check(path, extensions, what);
  removeStaleTemporaries(dir, path.stem().string());
  // The extension stays last: writers pick the format from it. (append, not "." + a
  // temporary string: GCC 12's -Wrestrict warns falsely on that form.)
  Item item{path, dir / (std::string(".").append(path.stem().string()) + ".tmp-" +
                         std::to_string(::getpid()) + "-" + std::to_string(items_.size()) +
                         lowerExtension(path))};
  items_.push_back(item);
  return items_.size() - 1;
}

std::size_t OutputSet::addFolder(const fs::path& given, const std::string& what) {
  // "DIR/" names DIR (its parent_path() would be DIR itself).
  const fs::path dir = given.has_filename() || !given.has_parent_path() ? given : given.parent_path();
  std::error_code ec;
  Folder d{dir, {}, false};
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw Error(ErrorCode::InvalidArgument, dir.string() + ": " + what + " is a file, not a folder");
  } else {
    const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
      throw Error(ErrorCode::IoError, dir.string() + ": " + what + ": folder " + parent.string() + " does not exist");
    d.isNew = true;
    removeStaleTemporaries(parent, dir.filename().string());
  }
  for (const auto& in : inputs_)
    if (fs::exists(dir, ec) && fs::equivalent(dir, in, ec))
      throw Error(ErrorCode::InvalidArgument, dir.string() + ": " + what + " is an input");
  folders_.push_back(d);
  return folders_.size() - 1;
}

std::size_t OutputSet::addInFolder(std::size_t folder, const std::string& name,
                                   const std::vector<std::string>& extensions, const std::string& what) {
  Folder& d = folders_.at(folder);
  const fs::path path = d.path / name;
  if (fs::path(name).has_parent_path())
    throw Error(ErrorCode::Internal, path.string() + ": an output in a folder must be a plain name");
  if (!d.isNew) return add(path, extensions, what);
  check(path, extensions, what);
  if (d.tmp.empty()) {
    // Beside the folder, so that one rename puts it and its files in place.
    const fs::path parent = d.path.has_parent_path() ? d.path.parent_path() : fs::path(".");
    const fs::path tmp = parent / (std::string(".").append(d.path.filename().string()) + ".tmp-" +
                                   std::to_string(::getpid()) + "-d" + std::to_string(folder));
    std::error_code ec;
    fs::create_directory(tmp, ec);
    if (ec) throw Error(ErrorCode::IoError, d.path.string() + ": " + what + ": cannot create folder (" + ec.message() + ")");
    d.tmp = tmp;
  }
  items_.push_back({path, d.tmp / name, true});
  return items_.size() - 1;
}

void OutputSet::commit() {
  std::error_code ec;
  for (const Item& it : items_)
    if (!fs::exists(it.tmp, ec))
      throw Error(ErrorCode::Internal, it.path.string() + ": the output was not written");
  for (Folder& d : folders_) {
    if (!d.isNew) continue;
    if (d.tmp.empty()) {
      fs::create_directory(d.path, ec);
    } else {
      fs::rename(d.tmp, d.path, ec);  // fails if something made the folder meanwhile
      if (!ec) d.tmp.clear();
    }
    if (ec) throw Error(ErrorCode::IoError, d.path.string() + ": cannot create folder (" + ec.message() + ")");
  }
  for (const Item& it : items_) {
    if (it.inNewFolder) continue;
    fs::rename(it.tmp, it.path, ec);
    if (ec) throw Error(ErrorCode::IoError, it.path.string() + ": cannot write (" + ec.message() + ")");
  }
  committed_ = true;
}

}  // namespace jz::io
