#include "cloudlayer/CloudDrawMode.h"

#include <algorithm>
#include <cmath>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"

namespace cloudlayer
{

std::string_view cloudDrawModeName(CloudDrawMode mode)
{
  return mode == CloudDrawMode::Impostor ? "impostor" : "splats";
}

CloudDrawMode chooseCloudDrawMode(
  double signedDistanceM, CloudDrawMode previous, const DrawModeRule& rule)
{
  if (!(rule.switchDistanceM >= 0.0 && std::isfinite(rule.switchDistanceM)) ||
    !(rule.hysteresisM >= 0.0 && std::isfinite(rule.hysteresisM)))
  {
    throw InputError("cloud draw mode: expected a finite switch distance and hysteresis >= 0, "
                     "found " +
      formatNumber(rule.switchDistanceM) + " and " + formatNumber(rule.hysteresisM));
  }
  if (signedDistanceM < rule.switchDistanceM)
  {
    return CloudDrawMode::Splats;
  }
  if (signedDistanceM > rule.switchDistanceM + rule.hysteresisM)
  {
    return CloudDrawMode::Impostor;
  }
  return previous; // in the band, or NaN
}

double crossFadeWeight(double secondsSinceSwitch, double fadeSeconds)
{
  if (!(fadeSeconds >= 0.0 && std::isfinite(fadeSeconds)))
  {
    throw InputError("cross-fade: time: expected a finite number >= 0 (seconds), found " +
      formatNumber(fadeSeconds));
  }
  if (std::isnan(secondsSinceSwitch) || secondsSinceSwitch < 0.0)
  {
    return 0.0;
  }
  if (fadeSeconds == 0.0 || secondsSinceSwitch >= fadeSeconds)
  {
    return 1.0;
  }
  const double t = std::clamp(secondsSinceSwitch / fadeSeconds, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

} // namespace cloudlayer
