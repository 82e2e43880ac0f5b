#pragma once
// The headless subcommands of build/jianzhi, one file each. Each add* registers its options and
// a callback that throws jz::Error on bad input (main maps it to exit code 2). The binary's
// command table (main/command_table.h) lists them with `view`, which lives above cli and app.
#include <CLI/CLI.hpp>

namespace jz::cli {

void addDemoCommand(CLI::App& app);
void addApplyCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addPickCommand(CLI::App& app);
void addPatternsCommand(CLI::App& app);
void addGalleryCommand(CLI::App& app);
void addAnimateCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addRepairCommand(CLI::App& app);

/// A command that wrote its outputs but left part of its work undone (apply --keep-going with
/// placements not cut) calls this; main then exits with kExitPartial (core/error.h).
void setPartialResult();
/// Whether a command called setPartialResult() in this process.
[[nodiscard]] bool partialResult();

}  // namespace jz::cli
