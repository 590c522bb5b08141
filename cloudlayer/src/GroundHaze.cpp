#include "cloudlayer/GroundHaze.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double TWO_PI = 2.0 * std::numbers::pi;

void checkRange(int value, int lo, int hi, const char* what)
{
  if (value < lo || value > hi)
  {
    throw InputError(std::string("ground haze: ") + what + ": expected an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                     std::to_string(value));
  }
}
} // namespace

GroundHaze::GroundHaze(const SkyDomeLights& lights,
  double eyeHeightAboveGroundM,
  double maxDistanceM,
  const GroundHazeSettings& settings,
  const SkyModel& sky)
  : mSettings(settings)
  , mHeight(eyeHeightAboveGroundM)
  , mMaxDistance(maxDistanceM)
{
  checkRange(settings.azimuthNodes, 4, 1024, "azimuth nodes");
  checkRange(settings.distanceNodes, 2, 1024, "distance nodes");
  checkRange(settings.steps, 2, 4096, "steps");
  if (!(eyeHeightAboveGroundM >= 0.0 && std::isfinite(eyeHeightAboveGroundM)))
  {
    throw InputError("ground haze: eye height above the ground: expected a finite number >= 0");
  }
  if (!(maxDistanceM > 0.0 && std::isfinite(maxDistanceM)))
  {
    throw InputError("ground haze: distance: expected a finite number > 0");
  }
  if (std::isnan(lights.observerAltitudeM))
  {
    throw InputError("ground haze: observer altitude: expected a number, found NaN");
  }
  const int na = settings.azimuthNodes;
  const int nd = settings.distanceNodes;
  mTable.resize(std::size_t(na) * std::size_t(nd));
  for (int i = 0; i < na; ++i)
  {
    const double a = TWO_PI * i / na;
    for (int k = 0; k < nd; ++k)
    {
      const double f = double(k) / (nd - 1);
      const double d = maxDistanceM * f * f;
      const glm::dvec3 toPoint(d * std::cos(a), d * std::sin(a), -eyeHeightAboveGroundM);
      const double slant = glm::length(toPoint);
      const glm::dvec3 dir = slant > 0.0 ? toPoint / slant : glm::dvec3(0.0, 0.0, -1.0);
      mTable[std::size_t(i) * std::size_t(nd) + std::size_t(k)] = aerialPerspectiveSunAndMoon(slant,
        dir, lights.sunDir, lights.moonDir, lights.moonIlluminatedFraction, lights.observerAltitudeM,
        sky, settings.steps);
    }
  }
}

AerialPerspective GroundHaze::at(double eastM, double northM) const
{
  const int na = mSettings.azimuthNodes;
  const int nd = mSettings.distanceNodes;
  const double d = std::hypot(eastM, northM);
  double a = std::atan2(northM, eastM);
  if (a < 0.0)
  {
    a += TWO_PI;
  }
  const double fa = a / TWO_PI * na; // [0, na]
  const int i0 = std::min(int(fa), na - 1);
  const int i1 = (i0 + 1) % na;
  const double wa = std::clamp(fa - i0, 0.0, 1.0);
  const double fd = std::clamp(std::sqrt(std::isfinite(d) ? d / mMaxDistance : 1.0), 0.0, 1.0) * (nd - 1);
  const int k0 = std::min(int(fd), nd - 2);
  const double wd = fd - k0;
  const auto node = [&](int i, int k) -> const AerialPerspective&
  { return mTable[std::size_t(i) * std::size_t(nd) + std::size_t(k)]; };
  AerialPerspective out;
  const auto mix = [&](auto member)
  {
    return (node(i0, k0).*member * (1.0 - wa) + node(i1, k0).*member * wa) * (1.0 - wd) +
           (node(i0, k0 + 1).*member * (1.0 - wa) + node(i1, k0 + 1).*member * wa) * wd;
  };
  out.transmittance = mix(&AerialPerspective::transmittance);
  out.inScattered = mix(&AerialPerspective::inScattered);
  return out;
}

} // namespace cloudlayer
