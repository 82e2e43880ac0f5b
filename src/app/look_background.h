#pragma once
// The scene look's background image as the viewer draws it: the path taken relative to the
// scene file (io::resolveLook), as `jianzhi render` takes it, and the image read once per
// path. An image that cannot be read is said in the status line and the look's plain colour
// is drawn instead; the document keeps the path.
#include <filesystem>
#include <memory>

#include "app/edit_session.h"
#include "render/mesh_renderer.h"

namespace jz::app {

class LookBackground {
 public:
  /// The image of session's look (nullptr: none, or unreadable). scenePath: the scene's file
  /// (empty: a path relative to the working folder).
  std::shared_ptr<const render::BackgroundImage> get(EditSession& session, const std::filesystem::path& scenePath);

 private:
  std::shared_ptr<const render::BackgroundImage> image_;
  std::filesystem::path path_;
};

}  // namespace jz::app
