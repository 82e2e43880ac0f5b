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
  /// A folder of outputs (--svg DIR): an existing folder, or a new one whose parent exists;
  /// a new one appears at commit, with its files, or not at all. Returns the index to pass
  /// to addInFolder().
  std::size_t addFolder(const std::filesystem::path& dir, const std::string& what);
  /// Output file name in folder (from addFolder), checked like add(); may be called after
  /// the work, once the names are known. Returns the index to pass to temporary().
  std::size_t addInFolder(std::size_t folder, const std::string& name,
                          const std::vector<std::string>& extensions, const std::string& what);
  /// Where to write output i (same folder and extension as its target).
  [[nodiscard]] const std::filesystem::path& temporary(std::size_t i) const { return items_[i].tmp; }
  [[nodiscard]] const std::filesystem::path& target(std::size_t i) const { return items_[i].path; }
  /// Writes text to output i's temporary; errors name its target.
  void writeText(std::size_t i, const std::string& text) const;
  /// Renames every temporary onto its target. Throws jz::Error(IoError) if one is missing
  /// (a writer did not write it) or cannot be renamed.
  void commit();

 private:
  struct Item {
    std::filesystem::path path, tmp;
    bool inNewFolder = false;  // its temporary is inside a new folder's temporary
  };
  struct Folder {
    std::filesystem::path path;
    std::filesystem::path tmp;  // new folders only: made beside path at the first file
    bool isNew = false;
  };
  void check(const std::filesystem::path& path, const std::vector<std::string>& extensions,
             const std::string& what) const;
  std::vector<std::filesystem::path> inputs_;
  std::vector<Item> items_;
  std::vector<Folder> folders_;
  bool committed_ = false;
};

/// Lower-case extension with the dot ("" if none).
std::string lowerExtension(const std::filesystem::path& path);

}  // namespace jz::io
