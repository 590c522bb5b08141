#pragma once
// Aerial perspective (DESIGN.md §3, "aerial perspective (haze) on distant clouds"): what the air
// between the eye and an object at a distance does to the object's light. The object's radiance
// L arrives as L * transmittance + inScattered, both from the single-scattering integral of
// SkyModel.h along the segment (the same atmosphere as the sky behind it, so a far mountain fades
// into the horizon sky's colour). aerialPerspective is sunlight only; aerialPerspectiveSunAndMoon
// adds the moon's. For splats with premultiplied alpha see EyeScatteringSettings::airLight.
#include <glm/vec3.hpp>

#include "cloudlayer/SkyModel.h"

namespace cloudlayer
{

struct AerialPerspective
{
  glm::dvec3 transmittance{ 1.0 }; ///< per channel, in [0, 1]
  glm::dvec3 inScattered{ 0.0 };   ///< relative radiance (SkyModel.h's units)
};

/// The air between an observer at `observerAltitudeM` and a point `distanceM` away (metres,
/// >= 0; negative is 0) in `viewDir` (toward the object), lit by a sun in `sunDir` (both ENU,
/// z up, normalised here). A segment that reaches the ground ends there. `steps` samples
/// (default 16, in [2, 4096]; clamped). About 10 us per call (loaded shared machine): per cloud
/// (impostor) or per terrain vertex, not per pixel.
AerialPerspective aerialPerspective(double distanceM,
  const glm::dvec3& viewDir,
  const glm::dvec3& sunDir,
  double observerAltitudeM,
  const SkyModel& sky = SkyModel::earth(),
  int steps = 16);

/// The same for an object lit by the sun and the moon, as the sky behind it is (SkyDome.h) and
/// as the clouds are (CloudLight.h): the transmittance (the same whatever the light) and the
/// sun's in-scattered light plus moonIrradianceRatio(moonIlluminatedFraction) times the moon's.
/// The moon's part is skipped when its ratio is 0. Throws InputError for a fraction outside
/// [0, 1].
AerialPerspective aerialPerspectiveSunAndMoon(double distanceM,
  const glm::dvec3& viewDir,
  const glm::dvec3& sunDir,
  const glm::dvec3& moonDir,
  double moonIlluminatedFraction,
  double observerAltitudeM,
  const SkyModel& sky = SkyModel::earth(),
  int steps = 16);

/// The apparent radiance of an object of radiance `objectRadiance` seen through `air`.
glm::dvec3 applyAerialPerspective(const glm::dvec3& objectRadiance, const AerialPerspective& air);

} // namespace cloudlayer
