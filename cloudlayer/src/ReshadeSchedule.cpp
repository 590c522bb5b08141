#include "cloudlayer/ReshadeSchedule.h"

#include "cloudlayer/ReshadeRule.h"

namespace cloudlayer
{

std::vector<std::size_t> reshadeSchedule(std::span<const glm::dvec3> sunDirections,
  double thresholdDeg)
{
  std::vector<std::size_t> shaded;
  if (sunDirections.empty())
  {
    // Still validate the threshold, so that a bad one fails whatever the input.
    needsReshade({ 0.0, 0.0, 1.0 }, { 0.0, 0.0, 1.0 }, thresholdDeg);
    return shaded;
  }
  needsReshade(sunDirections[0], sunDirections[0], thresholdDeg); // validates the first direction
  shaded.push_back(0);
  for (std::size_t i = 1; i < sunDirections.size(); ++i)
  {
    if (needsReshade(sunDirections[shaded.back()], sunDirections[i], thresholdDeg))
    {
      shaded.push_back(i);
    }
  }
  return shaded;
}

} // namespace cloudlayer
