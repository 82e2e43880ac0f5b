#include "main/command_table.h"

#include "cli/commands.h"

namespace jz::bin {

void addCommands(CLI::App& app) {
  cli::addDemoCommand(app);
  cli::addApplyCommand(app);
  cli::addRenderCommand(app);
  cli::addPickCommand(app);
  cli::addPatternsCommand(app);
  cli::addGalleryCommand(app);
  cli::addAnimateCommand(app);
  addViewCommand(app);
  cli::addInfoCommand(app);
  cli::addRepairCommand(app);
}

}  // namespace jz::bin
