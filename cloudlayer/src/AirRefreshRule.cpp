#include "cloudlayer/AirRefreshRule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
void checkNonNegative(double value, const char* name)
{
  if (!std::isfinite(value) || value < 0.0)
  {
    throw InputError(std::string("air refresh: ") + name +
                     ": expected a finite number >= 0, found " + std::to_string(value));
  }
}
} // namespace

double airPixelChangeBound(const glm::vec3& appliedTransmittance,
  const glm::vec3& appliedLight,
  const glm::vec3& transmittance,
  const glm::vec3& light,
  double exposure)
{
  checkNonNegative(exposure, "exposure");
  double bound = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double dT = std::abs(double(transmittance[c]) - double(appliedTransmittance[c]));
    const double dL = std::abs(double(light[c]) - double(appliedLight[c]));
    const double change = dT + exposure * dL;
    if (std::isnan(change))
    {
      return change;
    }
    bound = std::max(bound, change);
  }
  return bound;
}

bool needsAirRefresh(const glm::vec3& appliedTransmittance,
  const glm::vec3& appliedLight,
  const glm::vec3& transmittance,
  const glm::vec3& light,
  double exposure,
  double tolerance)
{
  checkNonNegative(tolerance, "tolerance");
  const double bound =
    airPixelChangeBound(appliedTransmittance, appliedLight, transmittance, light, exposure);
  return !(bound <= tolerance); // NaN (a non-finite air) refreshes
}

} // namespace cloudlayer
