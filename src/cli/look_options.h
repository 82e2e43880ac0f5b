#pragma once
// The look options shared by `render`, `animate` and `apply` (view/look.h), and a render to PNG
// with the scene's strokes marked; drawing a mesh in a look and writing the cut mesh are
// output/'s (the viewer and the Python module use them too).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/pipeline.h"
#include "output/cut_mesh_file.h"
#include "output/look_frame.h"
#include "render/frame.h"
#include "render/mesh_renderer.h"
#include "view/look.h"

namespace jz::cli {

struct LookOptions {
  std::string style;       // paper | flat2d | shaded; empty: the scene's, else shaded
  std::string background;  // PNG
  bool outline = false, noOutline = false;
  bool silhouette = false, noSilhouette = false;
  std::optional<double> thickness;  // unset: the scene's
  std::optional<double> creaseDeg;  // unset: the scene's

  /// thicknessHelp: what --thickness does in this command (apply writes the shell too).
  void add(CLI::App& cmd, const std::string& thicknessHelp =
                              "Paper thickness in model units: draw the solid shell (0 = the surface)");
  /// The scene's look (io::resolveLook; Look{} for a bare mesh) with these options on top.
  /// Throws jz::Error(InvalidArgument) naming the option.
  [[nodiscard]] Look resolve(const Look& fromScene) const;
  /// The first option given that only changes a render ("--look", "--background", ...), or
  /// "" if none: `apply` refuses them without --png.
  [[nodiscard]] std::string drawingOnlyOptionGiven() const;
  /// Where a resolved look's background came from, for messages: "--background" or the
  /// scene's "look.background".
  [[nodiscard]] std::string backgroundOrigin() const {
    return background.empty() ? "look.background" : "--background";
  }
};

using output::loadBackground;
using output::renderLook;
using output::renderUploadedLook;
using output::uploadLook;
using output::writeCutMesh;

struct StrokeMarks;

/// renderLook to a PNG (atomic). background: loadBackground(look), read before the work so
/// that a bad image fails the command before the cut. marks: drawn over the image when given
/// (cli/stroke_overlay.h).
void renderLookToPng(render::LazyGpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                     const std::shared_ptr<const render::BackgroundImage>& background,
                     const std::filesystem::path& png, const StrokeMarks* marks = nullptr);

}  // namespace jz::cli
