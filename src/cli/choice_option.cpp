#include "cli/choice_option.h"

#include <algorithm>

#include "core/closest_name.h"

namespace jz::cli {
namespace {

std::string complaint(const std::string& value, const std::vector<std::string>& choices) {
  return "must be one of " + choiceList(choices) + ", got '" + value + "'" + didYouMean(value, choices);
}

}  // namespace

CLI::Validator oneOf(std::vector<std::string> choices) {
  std::string desc;
  for (const std::string& c : choices) desc += (desc.empty() ? "" : "|") + c;
  return CLI::Validator(
      [choices](std::string& value) -> std::string {
        if (std::find(choices.begin(), choices.end(), value) != choices.end()) return "";
        return complaint(value, choices);
      },
      desc);
}

std::string notOneOf(const std::string& option, const std::string& value, const std::vector<std::string>& choices) {
  return option + ": " + complaint(value, choices);
}

}  // namespace jz::cli
