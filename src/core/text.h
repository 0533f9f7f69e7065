#pragma once
// Small text helpers for messages.

#include <cstddef>
#include <string>
#include <vector>

namespace adam::core {

/// The number of single-letter insertions, deletions and substitutions from `a` to `b`
/// (Levenshtein distance).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The word of `words` nearest to `word`, if it is fewer than `within` edits away; empty
/// when none is (or `word` is one of them).
std::string nearest_word(const std::string& word, const std::vector<std::string>& words, std::size_t within = 3);

}  // namespace adam::core
