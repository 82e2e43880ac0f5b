#pragma once
// Options that take one of a few words (--compute cpu|gpu|auto, --timings text|json): a wrong
// word is told every choice and the nearest one ("did you mean").
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace jz::cli {

/// A CLI11 check: the value is one of choices; otherwise "must be one of cpu, gpu or auto,
/// got 'cpx' (did you mean 'cpu'?)".
CLI::Validator oneOf(std::vector<std::string> choices);

/// The same message, for options parsed by hand: "OPTION: must be ..., got 'x' ...".
std::string notOneOf(const std::string& option, const std::string& value, const std::vector<std::string>& choices);

}  // namespace jz::cli
