#include "cloudlayer/ImpostorExposure.h"

#include <cmath>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"

namespace cloudlayer
{

std::optional<double> impostorExposureScale(double captureExposure, double exposure)
{
  const auto check = [](double value, const char* name)
  {
    if (!(std::isfinite(value) && value >= 0.0))
    {
      throw InputError(std::string("impostor exposure: ") + name +
                       ": expected a finite number >= 0, found " + formatNumber(value));
    }
  };
  check(captureExposure, "captureExposure");
  check(exposure, "exposure");
  if (captureExposure == exposure)
  {
    return 1.0;
  }
  if (captureExposure == 0.0)
  {
    return std::nullopt;
  }
  return exposure / captureExposure;
}

} // namespace cloudlayer
