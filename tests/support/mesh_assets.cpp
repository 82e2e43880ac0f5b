#include "mesh_assets.h"

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "test_support.h"

namespace jz::test {

const std::vector<MeshAsset>& meshAssets() {
  // Counts from tests/data/SOURCES.md (MeshAssets.CatalogAgreesWithSourcesMd keeps them equal);
  // the defect meshes' counts are what they were built to hold.
  static const std::vector<MeshAsset> assets{
      {"npm_bunny.obj", kClosed, 1839, 3674, 0, 1},
      {"cgal_cow.obj", kClosed, 2904, 5804, 0, 1},
      {"cgal_elephant-with-holes.obj", kOpen, 2798, 4463, 106, 1},
      {"cgal_pig.obj", kOpen, 468, 891, 7, 1},
      {"cgal_head.obj", kOpen, 1487, 2918, 3, 1},
      {"cgal_blobby_3cc.obj", kOpen | kMultiComponent, 1820, 3417, 4, 3},
      {"cgal_degtri_sliding.obj", kDefective, 8, 8, 1, 1, 0, 0, 0, 0, 4},
      {"defect_fin.obj", kDefective, 5, 3, 2, 1, 1, 0, 0, 0, 0},
      {"defect_pinch.obj", kDefective | kMultiComponent, 7, 8, 0, 2, 0, 1, 0, 0, 0},
      {"defect_faces.obj", kDefective | kMultiComponent, 7, 5, 2, 3, 1, 0, 1, 1, 1},
      {"defect_cow.obj", kDefective | kMultiComponent, 2908, 5809, 2, 2, 1, 1, 0, 0, 0},
      // tools/make_repair_meshes.py: one defect kind each, on 6x6x6 grid cubes (docs/repair.md)
      {"repair_duplicates.obj", kDefective, 218, 441, 0, 1, 27, 0, 0, 9, 0},
      {"repair_zero_area.obj", kDefective, 222, 440, 0, 1, 0, 0, 0, 0, 5},
      {"repair_pinch.obj", kDefective | kMultiComponent, 195, 384, 0, 2, 0, 1, 0, 0, 0},
      {"repair_shared_face.obj", kDefective, 387, 864, 0, 1, 120, 0, 0, 72, 0},
      {"repair_fin.obj", kDefective, 222, 438, 3, 1, 3, 0, 0, 0, 0},
      {"repair_flipped.obj", kDefective, 218, 432, 5, 1, 15, 0, 0, 0, 0},
  };
  return assets;
}

const MeshAsset& meshAsset(const std::string& file) {
  for (const MeshAsset& a : meshAssets())
    if (a.file == file) return a;
  throw std::out_of_range("no test mesh " + file + " in tests/support/mesh_assets.cpp");
}

std::vector<std::string> meshAssetsIn(unsigned g) {
  std::vector<std::string> files;
  for (const MeshAsset& a : meshAssets())
    if ((a.groups & g) != 0) files.push_back(a.file);
  return files;
}

const surface::Mesh& loadAsset(const std::string& file, io::MeshReadInfo* info) {
  struct Loaded {
    surface::Mesh mesh;
    io::MeshReadInfo info;
  };
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[file];
  if (!slot) {
    meshAsset(file);  // only catalogued files: a test cannot load an unlisted one by accident
    slot = std::make_unique<Loaded>();
    slot->mesh = io::readMesh(dataPath(file), &slot->info);
  }
  if (info) *info = slot->info;
  return slot->mesh;
}

std::string assetTestName(const std::string& file) {
  std::string name = file.substr(0, file.rfind('.'));
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace jz::test
