#pragma once
// When to hand a cloud new air (EyeScatteringSettings' airTransmittance and airLight, the
// aerial perspective between the eye and the cloud) as the camera moves. The impostor pass
// (vtkCloudLayerPass) captures a cloud's impostor again whenever its eye settings are set, so
// setting the air every frame for a moving camera would recapture every impostor every frame;
// the air of a cloud kilometres away changes by far less than a display code per frame.
//
// The rule compares the air the cloud was LAST GIVEN with the air for the eye now (not with the
// previous frame's, so slow drift accumulates and is bounded, as ReshadeRule.h does for the
// sun). A cloud pixel in the frame (linear, before the sRGB transfer) is T * C + e * L, with T
// the air's transmittance, L its in-scattered light, e the clouds' exposure and C the exposed
// cloud colour, C <= 1 where the pixel is not clipped. So per channel the pixel changes by at
// most |dT| + e |dL|; the air is refreshed when that bound exceeds the tolerance in any channel.
#include <glm/vec3.hpp>

namespace cloudlayer
{

/// Default tolerance: half a linear 8-bit code (0.5 / 255) of change in any channel.
inline constexpr double DEFAULT_AIR_REFRESH_TOLERANCE = 0.5 / 255.0;

/// The largest change (over r, g, b) of a cloud pixel, bound |dT| + exposure |dL|, between the
/// air (`appliedTransmittance`, `appliedLight`) and the air (`transmittance`, `light`).
/// Throws InputError for a negative or non-finite exposure.
double airPixelChangeBound(const glm::vec3& appliedTransmittance,
  const glm::vec3& appliedLight,
  const glm::vec3& transmittance,
  const glm::vec3& light,
  double exposure);

/// True when the cloud must be given the new air: airPixelChangeBound > `tolerance` (or either
/// air is not finite). Throws InputError for a negative or non-finite exposure or tolerance.
bool needsAirRefresh(const glm::vec3& appliedTransmittance,
  const glm::vec3& appliedLight,
  const glm::vec3& transmittance,
  const glm::vec3& light,
  double exposure,
  double tolerance = DEFAULT_AIR_REFRESH_TOLERANCE);

} // namespace cloudlayer
