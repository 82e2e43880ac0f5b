#pragma once
// "Did you mean": the known name nearest to a mistyped one, for messages about unknown keys,
// patterns, parameters and option values.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jz {

/// The choice nearest to given by edit distance (ASCII case ignored; a transposition counts
/// as one edit), if near enough to be a likely typo: at most max(1, length / 3) edits, or
/// given is a prefix of it. Ties go to the earlier choice.
std::optional<std::string> closestName(std::string_view given, const std::vector<std::string>& choices);

/// " (did you mean 'x'?)" for the closest choice, or "" when none is near.
std::string didYouMean(std::string_view given, const std::vector<std::string>& choices);

/// The choices as a phrase: "a, b or c" (conjunction "or"), quoted with quote on each side.
std::string choiceList(const std::vector<std::string>& choices, const std::string& conjunction = "or",
                       const std::string& quote = "");

}  // namespace jz
