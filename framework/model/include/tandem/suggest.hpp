#pragma once
/// "Did you mean" suggestions for misspelt names.

#include <string>
#include <vector>

namespace tandem {

/// The candidate closest to `name` by Damerau-Levenshtein distance (a swap of two neighbouring
/// letters is one edit), if it is close enough to be a likely
/// typo; otherwise "".
std::string closest_match(const std::string& name, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for the closest candidate, or "" if there is none.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace tandem
