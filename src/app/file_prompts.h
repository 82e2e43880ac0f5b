#pragma once
// The viewer's modal prompts: a path for Open / Save as / Export (suggested by SceneFiles),
// and, when the window is closed with unsaved changes, Save and quit / Quit without saving /
// Cancel. draw() says what was chosen; the viewer does it.
#include <filesystem>
#include <optional>

#include "app/scene_files.h"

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
  Choice draw(const SceneFiles& files);

 private:
  void drawPathPrompt(const SceneFiles& files, Choice& c);
  void drawClosePrompt(Choice& c);

  std::optional<PathPrompt> pending_;
  char buffer_[1024] = {0};
  bool closePrompt_ = false;
};

}  // namespace jz::app
