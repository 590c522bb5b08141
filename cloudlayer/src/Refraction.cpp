#include "cloudlayer/Refraction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cloudlayer
{

double refractionDeg(double elevationDeg, double pressureHpa, double temperatureC)
{
  if (std::isnan(elevationDeg) || std::isnan(pressureHpa) || std::isnan(temperatureC))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (elevationDeg < REFRACTION_CUTOFF_ELEVATION_DEG || !(pressureHpa > 0.0))
  {
    return 0.0;
  }
  constexpr double DEG = std::numbers::pi / 180.0;
  const double h = std::min(elevationDeg, 90.0);
  const double arcmin = 1.02 / std::tan((h + 10.3 / (h + 5.11)) * DEG);
  // Near the zenith tan(h + 10.3/(h + 5.11)) passes 90 degrees and the formula turns slightly
  // negative (-0.00002 degrees at 90); refraction there is zero to that precision.
  return std::max(0.0, (pressureHpa / 1010.0) * (283.0 / (273.0 + temperatureC)) * arcmin / 60.0);
}

double apparentElevationDeg(double elevationDeg, double pressureHpa, double temperatureC)
{
  const double apparent = elevationDeg + refractionDeg(elevationDeg, pressureHpa, temperatureC);
  return apparent > 90.0 ? 90.0 : apparent; // NaN stays NaN
}

} // namespace cloudlayer
