// jianzhi patterns [--json] and jianzhi gallery -o DIR: the pattern schema and the figure
// sheets (pattern/pattern_registry.h is the single source of both).
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "io/gallery.h"
#include "io/pattern_json.h"
#include "pattern/pattern_registry.h"

namespace jz::cli {

void addPatternsCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("patterns", "List every pattern and its parameters");
  cmd->add_flag("--json", *json, "Print the schema as JSON");
  cmd->callback([json] {
    if (*json)
      std::cout << io::patternsJson().dump(2) << "\n";
    else
      std::cout << pattern::patternsText();
  });
}

void addGalleryCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("gallery", "Write every pattern and the paper's figure sheets as SVG and PNG");
  cmd->add_option("-o,--out", *dir, "Output folder (created if missing)")->required();
  cmd->callback([dir] {
    std::filesystem::create_directories(*dir);
    io::writeGallery(*dir);
    std::cout << "wrote the gallery to " << *dir << "\n";
  });
}

}  // namespace jz::cli
