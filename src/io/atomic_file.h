#pragma once
// Atomic saves: write into "<stem>.tmp-<pid><ext>" in the same folder, then rename over the
// target, so a failed or interrupted save never leaves a half-written file behind.
#include <filesystem>
#include <functional>
#include <string>

namespace jz::io {

/// Calls write(tmpPath) and renames tmpPath to path on success; removes it on failure.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path&)>& write);

/// Same, for text content.
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace jz::io
