#pragma once
// Meshes for the benchmarks: icospheres of a chosen size and OBJ files (v/f lines only).
// One implementation with the tests: tests/support/soup_meshes.h.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "core/triangle_soup.h"

namespace jz::bench {

/// Unit icosphere with about faces faces (20 n^2, the nearest n), welded, outward CCW.
TriangleSoup icosphere(std::size_t faces);

/// The v and f lines of an OBJ as a soup. Throws jz::Error(IoError / ParseError).
TriangleSoup loadObj(const std::filesystem::path& path);

/// JZ_SHARED_MESHES/<name> (a folder beside the checkout, bench/CMakeLists.txt) if it exists;
/// benchmarks on shared meshes skip themselves otherwise.
std::optional<std::filesystem::path> sharedMesh(const std::string& name);

}  // namespace jz::bench
