#include "cloudlayer/Suggest.h"

#include <algorithm>
#include <vector>

namespace cloudlayer
{

std::size_t editDistance(std::string_view a, std::string_view b)
{
  // Optimal string alignment: a full (a.size()+1) x (b.size()+1) table, as transpositions
  // look two rows back. Names are short.
  const std::size_t width = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * width);
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * width + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i)
  {
    at(i, 0) = i;
  }
  for (std::size_t j = 0; j <= b.size(); ++j)
  {
    at(0, j) = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({ at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost });
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
      {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(a.size(), b.size());
}

std::optional<std::string> suggestNearest(std::string_view name, std::span<const std::string> candidates)
{
  std::optional<std::string> best;
  std::size_t bestDistance = 0;
  for (const std::string& candidate : candidates)
  {
    const std::size_t distance = editDistance(name, candidate);
    const std::size_t limit = std::max<std::size_t>(1, std::max(name.size(), candidate.size()) / 3);
    if (distance <= limit && (!best || distance < bestDistance))
    {
      best = candidate;
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace cloudlayer
