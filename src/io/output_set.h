#pragma once
// All outputs of one command, or none: every output path is checked before any work (its
// folder exists, its extension is one the writer knows, it is not an input), each writer
// writes into a temporary beside its target, and commit() renames them all at the end. A
// command that fails (or is killed) before commit leaves no new file and every old one intact.
#include <filesystem>
#include <string>
#include <vector>

namespace jz::io {

class OutputSet {
 public:
  explicit OutputSet(std::vector<std::filesystem::path> inputs = {});
  ~OutputSet();  // removes the temporaries of an uncommitted set
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Checks path now and reserves it; extensions are lower case with the dot (".obj").
  /// what names the option in errors ("-o", "--png"). Throws jz::Error(InvalidArgument or
  /// IoError) naming the path. Returns the index to pass to temporary().
  std::size_t add(const std::filesystem::path& path, const std::vector<std::string>& extensions,
                  const std::string& what);
  /// Where to write output i (same folder and extension as its target).
  [[nodiscard]] const std::filesystem::path& temporary(std::size_t i) const { return items_[i].tmp; }
  [[nodiscard]] const std::filesystem::path& target(std::size_t i) const { return items_[i].path; }
  /// Renames every temporary onto its target. Throws jz::Error(IoError) if one is missing
  /// (a writer did not write it) or cannot be renamed.
  void commit();

 private:
  struct Item {
    std::filesystem::path path, tmp;
  };
  std::vector<std::filesystem::path> inputs_;
  std::vector<Item> items_;
  bool committed_ = false;
};

/// Lower-case extension with the dot ("" if none).
std::string lowerExtension(const std::filesystem::path& path);

}  // namespace jz::io
