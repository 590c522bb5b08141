#pragma once
// When to re-shade a cloud for a moving sun (issue #8: "a sun that moves a hair each frame: no
// re-shade storm, no drift"). Pass 1 (ForwardScattering.h) is a preprocess per sun direction;
// re-running it every frame for a sun that moves 0.004 degrees per frame (the sun's 0.25
// degrees per minute at 60 Hz) would be a storm, and never re-running it lets the shading drift
// away from the sun without bound.
//
// The rule compares the current sun direction with the direction the cloud was LAST SHADED for,
// not with the previous frame's: a sun moving a hair each frame accumulates its motion against
// that fixed reference, so it triggers a re-shade after about threshold / step frames, and the
// shading is never more than the threshold (plus one frame's step) away from the sun. Comparing
// with the previous frame instead would never fire for a slow sun (each step is below the
// threshold) and the error would grow without bound.
//
// The angle is atan2(|a x b|, a . b), accurate for tiny angles (acos of the dot product loses
// half the digits there: 1e-6 degrees of error near 0).
#include <glm/vec3.hpp>

namespace cloudlayer
{

/// Default largest angle (degrees) between the sun a cloud was shaded for and the sun now: half
/// a degree, the sun's own angular diameter (2 minutes of the sun's motion).
inline constexpr double DEFAULT_RESHADE_THRESHOLD_DEG = 0.5;

/// The angle (degrees, in [0, 180]) between two finite non-zero directions of any length.
/// Throws InputError for a zero or non-finite vector.
double angleBetweenDeg(const glm::dvec3& a, const glm::dvec3& b);

/// True when the cloud must be shaded again: the angle between `lastShadedSunDir` (the sun
/// direction of its last pass 1) and `currentSunDir` is at least `thresholdDeg` (in (0, 180],
/// finite). Directions are finite and non-zero, any length. Pure. Throws InputError for a bad
/// direction or threshold. The caller keeps `lastShadedSunDir` and replaces it with the current
/// direction only when it re-shades.
bool needsReshade(const glm::dvec3& lastShadedSunDir,
  const glm::dvec3& currentSunDir,
  double thresholdDeg = DEFAULT_RESHADE_THRESHOLD_DEG);

} // namespace cloudlayer
