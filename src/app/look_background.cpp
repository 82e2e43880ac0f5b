#include "app/look_background.h"

#include "core/error.h"
#include "io/png.h"
#include "io/scene_json.h"

namespace jz::app {

std::shared_ptr<const render::BackgroundImage> LookBackground::get(EditSession& session,
                                                                   const std::filesystem::path& scenePath) {
  const scene::Scene& doc = session.doc();
  if (doc.look.background.empty()) {
    image_.reset();
    path_.clear();
    return nullptr;
  }
  const std::filesystem::path path = scenePath.empty() ? doc.look.background : io::resolveLook(scenePath, doc).background;
  if (path != path_) {
    path_ = path;
    image_.reset();
    try {
      auto img = std::make_shared<render::BackgroundImage>();
      img->rgba = io::readPng(path, &img->width, &img->height);
      image_ = std::move(img);
    } catch (const Error& e) {
      session.setMessage(std::string("look.background: ") + e.what());
    }
  }
  return image_;
}

}  // namespace jz::app
