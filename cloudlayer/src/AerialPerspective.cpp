#include "cloudlayer/AerialPerspective.h"

#include <algorithm>
#include <cmath>

#include "cloudlayer/CloudLight.h"

namespace cloudlayer
{

AerialPerspective aerialPerspective(double distanceM,
  const glm::dvec3& viewDir,
  const glm::dvec3& sunDir,
  double observerAltitudeM,
  const SkyModel& sky,
  int steps)
{
  const double d = std::isnan(distanceM) ? distanceM : std::max(distanceM, 0.0);
  const ScatteringAlongRay ray =
    sky.scatteringAlongRay(observerAltitudeM, viewDir, sunDir, d, std::clamp(steps, 2, 4096));
  return { ray.transmittance, ray.inScattered };
}

AerialPerspective aerialPerspectiveSunAndMoon(double distanceM,
  const glm::dvec3& viewDir,
  const glm::dvec3& sunDir,
  const glm::dvec3& moonDir,
  double moonIlluminatedFraction,
  double observerAltitudeM,
  const SkyModel& sky,
  int steps)
{
  const double moonRatio = moonIrradianceRatio(moonIlluminatedFraction);
  AerialPerspective air = aerialPerspective(distanceM, viewDir, sunDir, observerAltitudeM, sky, steps);
  if (moonRatio > 0.0)
  {
    air.inScattered +=
      aerialPerspective(distanceM, viewDir, moonDir, observerAltitudeM, sky, steps).inScattered *
      moonRatio;
  }
  return air;
}

glm::dvec3 applyAerialPerspective(const glm::dvec3& objectRadiance, const AerialPerspective& air)
{
  return objectRadiance * air.transmittance + air.inScattered;
}

} // namespace cloudlayer
