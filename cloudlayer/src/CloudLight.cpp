#include "cloudlayer/CloudLight.h"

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
glm::dvec3 requireDirection(const glm::dvec3& v, const char* name)
{
  const double n = glm::length(v);
  if (!(n > 0.0 && std::isfinite(n)))
    throw InputError(std::string("lightForCloud: ") + name + " must be finite and non-zero");
  return v / n;
}
} // namespace

double moonIrradianceRatio(double illuminatedFraction)
{
  if (!(illuminatedFraction >= 0.0 && illuminatedFraction <= 1.0))
    throw InputError("moonIrradianceRatio: the illuminated fraction must be in [0, 1]");
  if (illuminatedFraction == 0.0)
    return 0.0;
  const double phaseDeg = std::acos(2.0 * illuminatedFraction - 1.0) * 180.0 / std::numbers::pi;
  const double magnitude = FULL_MOON_MAGNITUDE + 0.026 * phaseDeg + 4e-9 * std::pow(phaseDeg, 4.0);
  return std::pow(10.0, -0.4 * (magnitude - SUN_MAGNITUDE));
}

double relativeLuminance(const glm::dvec3& colour)
{
  return 0.2126 * colour.x + 0.7152 * colour.y + 0.0722 * colour.z;
}

CloudLight lightForCloud(const glm::dvec3& sunDir,
  const glm::dvec3& moonDir,
  double moonIlluminatedFraction,
  double cloudAltitudeM,
  const SkyModel& sky)
{
  const glm::dvec3 sun = requireDirection(sunDir, "sunDir");
  const glm::dvec3 moon = requireDirection(moonDir, "moonDir");
  if (!(moonIlluminatedFraction >= 0.0 && moonIlluminatedFraction <= 1.0))
    throw InputError("lightForCloud: moonIlluminatedFraction must be in [0, 1]");
  if (std::isnan(cloudAltitudeM))
    throw InputError("lightForCloud: cloudAltitudeM must not be NaN");
  const double h = std::clamp(cloudAltitudeM, 0.0, SkyModel::TABLE_MAX_ALTITUDE_M);
  const Atmosphere& air = sky.atmosphere();
  const double moonRatio = moonIrradianceRatio(moonIlluminatedFraction);

  const glm::dvec3 sunDirect = air.discTransmittance(h, sun.z, SUN_ANGULAR_RADIUS_DEG);
  const glm::dvec3 moonDirect =
    moonRatio > 0.0 ? moonRatio * air.discTransmittance(h, moon.z, MOON_ANGULAR_RADIUS_DEG)
                    : glm::dvec3(0.0);

  CloudLight light;
  const double sunY = relativeLuminance(sunDirect);
  const double moonY = relativeLuminance(moonDirect);
  if (sunY > 0.0 && sunY >= moonY)
  {
    light.source = LightSource::Sun;
    light.directionToLight = sun;
    light.direct = sunDirect;
  }
  else if (moonY > 0.0)
  {
    light.source = LightSource::Moon;
    light.directionToLight = moon;
    light.direct = moonDirect;
  }
  else
  {
    light.source = LightSource::None;
    light.directionToLight = sun;
  }

  const SkyIrradiance sunSky = sky.skyIrradiance(h, sun.z);
  const SkyIrradiance moonSky = moonRatio > 0.0 ? sky.skyIrradiance(h, moon.z) : SkyIrradiance{};
  // The night floor: isotropic from above, reflected by the ground from below.
  const double albedo = sky.settings().groundAlbedo;
  const glm::dvec3 floorRadiance(NIGHT_SKY_RADIANCE);
  light.sky.fromAbove =
    sunSky.fromAbove + moonRatio * moonSky.fromAbove + std::numbers::pi * floorRadiance;
  light.sky.fromBelow =
    sunSky.fromBelow + moonRatio * moonSky.fromBelow + std::numbers::pi * albedo * floorRadiance;
  light.sky.meanRadiance =
    sunSky.meanRadiance + moonRatio * moonSky.meanRadiance + 0.5 * (1.0 + albedo) * floorRadiance;
  return light;
}

} // namespace cloudlayer
