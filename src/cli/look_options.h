#pragma once
// The look options shared by `render`, `animate` and `apply` (core/look.h), rendering a mesh in a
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

/// The background image of look, or null when it has none. Throws jz::Error(IoError) naming
/// where it came from and the file ("look.background: bg.png: cannot read PNG ...").
std::shared_ptr<const render::BackgroundImage> loadBackground(const Look& look,
                                                              const std::string& origin = "look.background");

/// Uploads mesh to gpu's renderer as look draws it (the paper shell when look.thickness > 0).
void uploadLook(Gpu& gpu, const surface::Mesh& mesh, const Look& look);
/// Draws what uploadLook uploaded in look at camera into frame (colour only; frame's storage
/// reused). background: loadBackground(look), passed in so repeated frames read the file once.
void renderUploadedLook(Gpu& gpu, const Camera& camera, const Look& look,
                        const std::shared_ptr<const render::BackgroundImage>& background,
                        render::Frame& frame);

/// uploadLook + renderUploadedLook.
render::Frame renderLook(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera,
                         const Look& look,
                         const std::shared_ptr<const render::BackgroundImage>& background);

struct StrokeMarks;

/// renderLook to a PNG (atomic). background: loadBackground(look), read before the work so
/// that a bad image fails the command before the cut. marks: drawn over the image when given
/// (cli/stroke_overlay.h).
void renderLookToPng(Gpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                     const std::shared_ptr<const render::BackgroundImage>& background,
                     const std::filesystem::path& png, const StrokeMarks* marks = nullptr);

/// Writes mesh by extension: .obj/.ply (io/mesh_io.h), .gltf/.glb (io/gltf_writer.h); with
/// thickness > 0 the paper shell of mesh instead (trim/paper_shell.h).
void writeCutMesh(const std::filesystem::path& path, const surface::Mesh& mesh,
                  double thickness = 0, double creaseDeg = 40);

}  // namespace jz::cli
