// build/jianzhi: the command line (main/command_table.h lists its commands). Exit codes
// (core/error.h's classes): 0 ok, 2 input the user can fix (the message names the file, line,
// key or parameter), 3 the environment (no Vulkan device, a missing program), 1 a bug, 4
// outputs written with part of the work left undone (apply --keep-going). With --json, an
// error is printed as JSON on stdout too.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/error.h"
#include "core/log.h"
#include "main/command_table.h"
#include "render/lazy_gpu.h"

namespace {

bool jsonRequested(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (const CLI::Option* o = sub->get_option_no_throw("--json"); o && o->count() > 0) return true;
  return false;
}

int fail(const CLI::App& app, jz::ErrorClass c, const std::string& code, const std::string& message) {
  static const char* const labels[] = {"error", "environment problem", "internal error (a bug; please report it)"};
  static const char* const classes[] = {"input", "environment", "bug"};
  std::cerr << "jianzhi: " << labels[int(c)] << ": " << message << "\n";
  if (jsonRequested(app)) {
    const nlohmann::json j = {{"error", {{"class", classes[int(c)]}, {"code", code}, {"message", message},
                                         {"exit", jz::exitCode(c)}}}};
    std::cout << j.dump(2) << "\n";
  }
  return jz::exitCode(c);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"jianzhi: cut parameterized Chinese paper-cut patterns into 3D meshes"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("jianzhi ") + JZ_VERSION);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Log progress to stderr (also accepted after the subcommand)");
  app.fallthrough();  // -v works before or after the subcommand
  app.parse_complete_callback([&] {
    if (verbose) jz::log::setLevel(jz::log::Level::Info);
  });
  jz::bin::addCommands(app);
  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const jz::Error& e) {
    status = fail(app, e.errorClass(), std::string(jz::toString(e.code())), e.what());
  } catch (const std::exception& e) {
    status = fail(app, jz::ErrorClass::Bug, "internal error", e.what());
  }
  // A command that misused Vulkan fails even if it produced its outputs (the GPU tests rely
  // on it); counted here because nothing may exit from a destructor.
  if (const std::uint32_t n = jz::render::validationMessagesSeen(); n > 0 && status == 0)
    status = fail(app, jz::ErrorClass::Bug, "internal error", std::to_string(n) + " Vulkan validation messages");
  if (status == 0 && jz::cli::partialResult()) status = jz::kExitPartial;
  return status;
}
