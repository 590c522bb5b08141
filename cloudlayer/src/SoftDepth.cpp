#include "cloudlayer/SoftDepth.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

void validateSoftDepthSettings(const SoftDepthSettings& settings)
{
  const double d = settings.fadeDistanceM;
  if (!(d >= 0.0 && d <= MAX_SOFT_DEPTH_DISTANCE_M))
  {
    throw InputError("soft depth: fadeDistanceM: expected metres in [0, 10000], found " +
      (std::isnan(d) ? std::string("nan") : std::to_string(d)));
  }
}

double softDepthWeight(double sceneDepthM, double fragmentDepthM, const SoftDepthSettings& settings)
{
  const double gap = sceneDepthM - fragmentDepthM;
  if (settings.fadeDistanceM <= 0.0)
  {
    return gap >= 0.0 ? 1.0 : 0.0;
  }
  return std::clamp(gap / settings.fadeDistanceM, 0.0, 1.0);
}

} // namespace cloudlayer
