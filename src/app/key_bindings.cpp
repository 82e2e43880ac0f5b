#include "app/key_bindings.h"

namespace jz::app {

const char* const kNamedViews[6] = {"front", "back", "right", "left", "top", "bottom"};

CommandCall commandForKey(const KeyPress& k, bool drawing) {
  const bool ctrl = k.mods & kModCtrl, shift = k.mods & kModShift;
  const int key = k.key;
  if (ctrl && key == 'z') return {shift ? Command::Redo : Command::Undo};
  if (ctrl && key == 'y') return {Command::Redo};
  if (ctrl && key == 's') return {shift ? Command::SaveAs : Command::Save};
  if (ctrl && key == 'o') return {Command::Open};
  if (ctrl && key == 'e') return {Command::Export};
  if (!ctrl && key == ' ') return {Command::PlayPause};
  if (key == kKeyDelete || key == kKeyBackspace) return {Command::DeleteSelected};
  if (key == kKeyHome || key == 'f') return {Command::FrameAll};
  if (!ctrl && key >= '1' && key <= '6') return {Command::NamedView, key - '1'};
  if (!ctrl && key == '0') return {Command::SceneCamera};
  if (shift && key == 'c') return {Command::SetSceneCamera};
  if (!ctrl && key == 'm') return {Command::ToggleMirror};
  if (!ctrl && key == 'd') return {Command::StartStroke};
  if (key == kKeyEnter && drawing) return {Command::FinishStroke};
  if (key == kKeyEscape && drawing) return {Command::CancelStroke};
  if (key == kKeyEscape) return {Command::Deselect};
  return {};
}

}  // namespace jz::app
