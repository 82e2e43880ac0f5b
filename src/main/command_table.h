#pragma once
// The binary's commands: the headless ones of cli/ and `view`, the one that opens a window
// (app/). This folder is the top layer, the only code that sees both cli and app.
#include <CLI/CLI.hpp>

namespace jz::bin {

/// Registers every subcommand of build/jianzhi on app, in the order `--help` lists them.
void addCommands(CLI::App& app);

/// `jianzhi view`: the interactive viewer (main/cmd_view.cpp).
void addViewCommand(CLI::App& app);

}  // namespace jz::bin
