#pragma once
// "Did you mean ...?" for unknown options and keys.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cloudlayer
{

/// Edit distance counting insertions, deletions, substitutions and swaps of two adjacent bytes
/// (optimal string alignment; case-sensitive): "rnu" is 1 from "run".
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `name` by edit distance, when it is close enough to be a likely
/// typo: distance <= max(1, size/3) of the longer string. Ties go to the first candidate.
std::optional<std::string> suggestNearest(std::string_view name, std::span<const std::string> candidates);

} // namespace cloudlayer
