#pragma once
// The viewer's modal prompts: a file browser for Open (a scene or a mesh), Save as and Export
// (app/file_browser.h), starting in the folder and with the name SceneFiles suggests; and,
// when the window is closed with unsaved changes, Save and quit / Quit without saving /
// Cancel. draw() says what was chosen; the viewer does it. Every widget is recorded for a
// replay to click ("file NAME", "folder NAME", "format gltf", "OK", ...).
#include <filesystem>
#include <optional>

#include "app/scene_files.h"
#include "app/widget_rects.h"

namespace jz::app {

class FilePrompts {
 public:
  struct Choice {
    std::optional<PathPrompt> prompt;  // a path was given for this prompt...
    std::filesystem::path path;        // ...this one
    bool saveAndQuit = false;
    bool quit = false;
  };

  void askPath(PathPrompt p) { pending_ = p; }
  void askToClose() { closePrompt_ = true; }
  /// A prompt is open or asked for (the viewer keeps drawing frames for it).
  [[nodiscard]] bool open() const { return pending_.has_value() || closePrompt_; }
  Choice draw(const SceneFiles& files, WidgetRects& rects);
  /// The browser's folder (for tests and the title).
  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }

 private:
  void drawPathPrompt(const SceneFiles& files, WidgetRects& rects, Choice& c);
  void drawClosePrompt(WidgetRects& rects, Choice& c);

  std::optional<PathPrompt> pending_;
  std::filesystem::path folder_;
  char name_[512] = {0};
  bool closePrompt_ = false;
};

}  // namespace jz::app
