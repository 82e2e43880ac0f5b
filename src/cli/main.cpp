// build/jianzhi: the headless command line. Exit codes: 0 ok, 2 bad input (a jz::Error the
// user can fix: the message names the file, key or parameter), 1 internal error.
#include <iostream>

#include "cli/commands.h"
#include "core/error.h"
#include "core/log.h"

int main(int argc, char** argv) {
  CLI::App app{"jianzhi: cut parameterized Chinese paper-cut patterns into 3D meshes"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Log progress to stderr");
  app.parse_complete_callback([&] {
    if (verbose) jz::log::setLevel(jz::log::Level::Info);
  });
  jz::cli::addDemoCommand(app);
  jz::cli::addApplyCommand(app);
  jz::cli::addRenderCommand(app);
  jz::cli::addPickCommand(app);
  jz::cli::addPatternsCommand(app);
  jz::cli::addGalleryCommand(app);
  jz::cli::addAnimateCommand(app);
  jz::cli::addViewCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const jz::Error& e) {
    std::cerr << "jianzhi: " << (e.isUserError() ? "error" : "internal error") << ": " << e.what() << "\n";
    return e.isUserError() ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "jianzhi: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
