#include "cloudlayer/DeltaT.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <erfa.h>

namespace cloudlayer
{

double espenakMeeusDeltaTS(double y)
{
  if (!(y >= 1800.0 && y < 2201.0))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Espenak & Meeus (2006), the pieces from 1800 on, in their own variables.
  if (y < 1860.0)
  {
    const double t = y - 1800.0;
    return 13.72 - 0.332447 * t + 0.0068612 * t * t + 0.0041116 * std::pow(t, 3) -
      0.00037436 * std::pow(t, 4) + 0.0000121272 * std::pow(t, 5) -
      0.0000001699 * std::pow(t, 6) + 0.000000000875 * std::pow(t, 7);
  }
  if (y < 1900.0)
  {
    const double t = y - 1860.0;
    return 7.62 + 0.5737 * t - 0.251754 * t * t + 0.01680668 * std::pow(t, 3) -
      0.0004473624 * std::pow(t, 4) + std::pow(t, 5) / 233174.0;
  }
  if (y < 1920.0)
  {
    const double t = y - 1900.0;
    return -2.79 + 1.494119 * t - 0.0598939 * t * t + 0.0061966 * std::pow(t, 3) -
      0.000197 * std::pow(t, 4);
  }
  if (y < 1941.0)
  {
    const double t = y - 1920.0;
    return 21.20 + 0.84493 * t - 0.076100 * t * t + 0.0020936 * std::pow(t, 3);
  }
  if (y < 1961.0)
  {
    const double t = y - 1950.0;
    return 29.07 + 0.407 * t - t * t / 233.0 + std::pow(t, 3) / 2547.0;
  }
  if (y < 1986.0)
  {
    const double t = y - 1975.0;
    return 45.45 + 1.067 * t - t * t / 260.0 - std::pow(t, 3) / 718.0;
  }
  if (y < 2005.0)
  {
    const double t = y - 2000.0;
    return 63.86 + 0.3345 * t - 0.060374 * t * t + 0.0017275 * std::pow(t, 3) +
      0.000651814 * std::pow(t, 4) + 0.00002373599 * std::pow(t, 5);
  }
  if (y < 2050.0)
  {
    const double t = y - 2000.0;
    return 62.92 + 0.32217 * t + 0.005589 * t * t;
  }
  const double u = (y - 1820.0) / 100.0;
  if (y < 2150.0)
  {
    return -20.0 + 32.0 * u * u - 0.5628 * (2150.0 - y);
  }
  return -20.0 + 32.0 * u * u;
}

std::optional<double> taiMinusUtcS(const UtcTime& utc)
{
  double dat = 0.0;
  // The fraction of the day matters only for 1960-1971's drifting UTC; a leap second counts as
  // the day's end.
  const double dayFraction = std::clamp(utc.secondsOfDay() / 86400.0, 0.0, 1.0);
  if (eraDat(utc.year, utc.month, utc.day, dayFraction, &dat) != 0)
  {
    return std::nullopt; // before 1960, past the table's end, or an invalid date
  }
  return dat;
}

double defaultDeltaTS(const UtcTime& utc, double dut1S)
{
  if (const auto dat = taiMinusUtcS(utc))
  {
    return 32.184 + *dat - dut1S;
  }
  return espenakMeeusDeltaTS(utc.year + (utc.month - 0.5) / 12.0);
}

} // namespace cloudlayer
