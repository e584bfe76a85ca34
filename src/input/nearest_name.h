#pragma once
// "Did you mean": the known name closest to a mistyped one, for the one-line errors of unknown
// spec keys, types and command-line options.
#include <string>
#include <vector>

namespace pbound {

// The number of single-character insertions, deletions, substitutions and swaps of two
// adjacent characters that turn a into b (optimal string alignment distance).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `typed`, when it is close enough to be a typo of it: at most one
// edit per three characters of the longer name, and at most 3. Ties go to the earlier
// candidate. Empty when none is that close.
std::string nearest_name(const std::string& typed, const std::vector<std::string>& candidates);

// " (did you mean 'NAME'?)" for the nearest candidate, or "" when there is none.
std::string did_you_mean(const std::string& typed, const std::vector<std::string>& candidates);

}  // namespace pbound
