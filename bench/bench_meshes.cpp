#include "bench_meshes.h"

#include "../tests/support/soup_meshes.h"

namespace jz::bench {

TriangleSoup icosphere(std::size_t faces) { return test::icosphereWithFaces(faces); }

TriangleSoup loadObj(const std::filesystem::path& path) { return test::loadObjSoup(path); }

std::optional<std::filesystem::path> sharedMesh(const std::string& name) {
#ifdef JZ_SHARED_MESHES
  const std::filesystem::path p = std::filesystem::path(JZ_SHARED_MESHES) / name;
  std::error_code ec;
  if (std::filesystem::is_regular_file(p, ec)) return p;
#else
  (void)name;
#endif
  return std::nullopt;
}

}  // namespace jz::bench
