#include "cloudlayer/SplatOrder.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

namespace cloudlayer
{

std::vector<std::uint32_t> backToFrontOrder(
  std::span<const glm::vec3> centres, const glm::dvec3& eye)
{
  const std::size_t n = centres.size();
  // Squared distances order the same as distances, without a square root each.
  std::vector<double> distance2(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const glm::dvec3 d = glm::dvec3(centres[k]) - eye;
    distance2[k] = glm::dot(d, d);
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return distance2[a] > distance2[b] || (distance2[a] == distance2[b] && a < b);
  });
  return order;
}

bool needsResort(
  const std::optional<SortViewpoint>& last, const SortViewpoint& now, const ResortRule& rule)
{
  if (!last)
  {
    return true;
  }
  const double moved = glm::length(now.eye - last->eye);
  if (!(moved <= rule.maxEyeMoveM)) // NaN moves re-sort too
  {
    return true;
  }
  const double la = glm::length(last->viewDirection);
  const double lb = glm::length(now.viewDirection);
  if (!(la > 0.0 && lb > 0.0 && std::isfinite(la) && std::isfinite(lb)))
  {
    return true;
  }
  const double cosine = glm::dot(last->viewDirection, now.viewDirection) / (la * lb);
  return !(cosine >= rule.minViewCosine);
}

} // namespace cloudlayer
