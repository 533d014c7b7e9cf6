#pragma once
// "Did you mean ...?" for a misspelt name: the closest candidate by edit distance, when it is
// close enough to be a likely typo.
#include <string>
#include <vector>

namespace gs {

// Optimal-string-alignment distance (insertions, deletions, substitutions, adjacent swaps).
int editDistance(const std::string& a, const std::string& b);

// The candidate nearest to `got` if it is within max(1, min(3, |got| / 3)) edits (a typo, not a
// different word), else the shortest candidate that is `got` plus an underscored suffix (a name
// without its unit), else "". Ties go to the first candidate, so the answer is deterministic.
std::string closest(const std::string& got, const std::vector<std::string>& candidates);

// "; did you mean X?" (for the end of an error's parenthesis), or "" when nothing is close.
std::string didYouMean(const std::string& got, const std::vector<std::string>& candidates);

}  // namespace gs
