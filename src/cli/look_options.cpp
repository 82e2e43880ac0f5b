#include "cli/look_options.h"

#include <cmath>

#include "cli/choice_option.h"
#include "cli/stroke_overlay.h"
#include "core/error.h"
#include "io/png.h"

namespace jz::cli {

void LookOptions::add(CLI::App& cmd, const std::string& thicknessHelp) {
  cmd.add_option("--look", style, "paper (rims outlined, a distinct inside) | flat2d (flat paper "
                                  "red over a background, holes show it) | shaded");
  cmd.add_option("--background", background, "PNG behind the model and seen through holes");
  cmd.add_flag("--outline", outline, "Draw the rims of holes (default for --look paper)");
  cmd.add_flag("--no-outline", noOutline, "Do not draw the rims of holes");
  cmd.add_flag("--silhouette", silhouette,
               "Outline the model where it meets the background (default for --look flat2d with "
               "--outline, where it outlines the cuts too)");
  cmd.add_flag("--no-silhouette", noSilhouette, "Do not outline the model against the background");
  cmd.add_option("--thickness", thickness, thicknessHelp);
  cmd.add_option("--crease", creaseDeg, "Smooth-shading crease angle in degrees (default: the scene look's, else 40)");
}

Look LookOptions::resolve(const Look& fromScene) const {
  Look look = fromScene;
  if (!style.empty()) {
    const auto s = lookStyleFromString(style);
    if (!s)
      throw Error(ErrorCode::InvalidArgument, notOneOf("--look", style, {"paper", "flat2d", "shaded"}));
    look.style = *s;
  }
  if (!background.empty()) look.background = background;
  if (outline && noOutline)
    throw Error(ErrorCode::InvalidArgument, "--outline and --no-outline: choose one");
  if (outline) look.outline = true;
  if (noOutline) look.outline = false;
  if (silhouette && noSilhouette)
    throw Error(ErrorCode::InvalidArgument, "--silhouette and --no-silhouette: choose one");
  if (silhouette) look.silhouette = true;
  if (noSilhouette) look.silhouette = false;
  // A negative value is refused, not read as "unset": an option given is never ignored.
  if (thickness) {
    if (!(*thickness >= 0 && std::isfinite(*thickness)))
      throw Error(ErrorCode::InvalidArgument, "--thickness: must be a finite number >= 0");
    look.thickness = *thickness;
  }
  if (creaseDeg) {
    if (!(*creaseDeg >= 0 && *creaseDeg <= 180))
      throw Error(ErrorCode::InvalidArgument, "--crease: must be in [0, 180]");
    look.creaseDeg = *creaseDeg;
  }
  return look;
}

std::string LookOptions::drawingOnlyOptionGiven() const {
  if (!style.empty()) return "--look";
  if (!background.empty()) return "--background";
  if (outline) return "--outline";
  if (noOutline) return "--no-outline";
  if (silhouette) return "--silhouette";
  if (noSilhouette) return "--no-silhouette";
  return "";
}

void renderLookToPng(render::LazyGpu& gpu, const surface::Mesh& mesh, const Camera& camera, const Look& look,
                     const std::shared_ptr<const render::BackgroundImage>& background,
                     const std::filesystem::path& png, const StrokeMarks* marks) {
  render::Frame f = output::renderLook(gpu, mesh, camera, look, background);
  if (marks) drawStrokeMarks(f, camera, *marks);
  io::writePng(png, f.width, f.height, f.rgba);
}

}  // namespace jz::cli
