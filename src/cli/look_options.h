#pragma once
// The look options shared by `render` and `apply --png` (core/look.h), rendering a mesh in a
// look, and writing a cut mesh in the format its extension names (.obj .ply .gltf .glb),
// optionally as the solid paper shell.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/pipeline.h"
#include "core/look.h"
#include "render/frame.h"
#include "render/mesh_renderer.h"

namespace jz::cli {

struct LookOptions {
  std::string style;       // paper | flat2d | shaded; empty: the scene's, else shaded
  std::string background;  // PNG
  bool outline = false, noOutline = false;
  double thickness = -1;   // < 0: the scene's
  double creaseDeg = -1;   // < 0: the scene's

  void add(CLI::App& cmd);
  /// The scene's look (if any) with these options on top. Throws jz::Error(InvalidArgument)
  /// naming the option.
  [[nodiscard]] Look resolve(const std::optional<Look>& fromScene) const;
};

/// The background image of look, or null when it has none. Throws jz::Error(IoError) naming
/// the file ("look.background: bg.png: cannot read PNG ...").
std::shared_ptr<const render::BackgroundImage> loadBackground(const Look& look);

/// mesh drawn in look at camera (the paper shell first when look.thickness > 0); colour only.
/// background: loadBackground(look), passed in so repeated frames read the file once.
render::Frame renderLook(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera,
                         const Look& look,
                         const std::shared_ptr<const render::BackgroundImage>& background);

/// renderLook to a PNG (atomic).
void renderLookToPng(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                     const std::filesystem::path& png);

/// Writes mesh by extension: .obj/.ply (io/mesh_io.h), .gltf/.glb (io/gltf_writer.h); with
/// thickness > 0 the paper shell of mesh instead (trim/paper_shell.h).
void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh,
                  double thickness = 0, double creaseDeg = 40);

}  // namespace jz::cli
