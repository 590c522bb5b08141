#pragma once
// Exposure and tone mapping (DESIGN.md §3): from the relative radiance of CloudLight.h and
// SkyModel.h (1 = the solar irradiance above the atmosphere, per steradian for radiance) to
// display values in [0, 1], linear, before the sRGB transfer function (SrgbTransfer.h).
//
// Exposure is a scale factor on radiance: from a photographic EV100 (Lagarde & de Rousiers,
// "Moving Frostbite to PBR", 2014: a saturation-based sensor clips at L_max = 1.2 * 2^EV100
// cd/m^2, so exposure = 1 / L_max), or automatic from the light on the scene.
//
// Tone curves, per channel:
// - ACES filmic, Narkowicz's fit (K. Narkowicz, "ACES Filmic Tone Mapping Curve", 2015):
//   f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1]; it reaches 1 at
//   x = acesFitWhite() (7.24).
// - Reinhard extended (Reinhard et al., "Photographic Tone Reproduction for Digital Images",
//   SIGGRAPH 2002, eq. 4): f(x) = x (1 + x / Lw^2) / (1 + x), 1 at the white point Lw.
#include <glm/vec3.hpp>

namespace cloudlayer
{

enum class ToneCurve
{
  AcesFit,
  Reinhard,
  Clamp, ///< no curve: min(x, 1)
};

/// The input at which the ACES fit reaches 1: the positive root of
/// 0.08 x^2 - 0.56 x - 0.14 = 0.
double acesFitWhite();

/// Exposure scale for relative radiance from EV100: SOLAR_ILLUMINANCE_TOA_LUX / (1.2 * 2^EV100).
/// (A relative luminance Y is Y * SOLAR_ILLUMINANCE_TOA_LUX cd/m^2.) EV100 15 ("sunny 16") puts
/// a white surface under a high sun near 1. NaN gives NaN.
double exposureFromEv100(double ev100);

/// Automatic exposure: the scale that maps a white Lambertian horizontal surface lit by `direct`
/// (irradiance normal to the beam) at light zenith cosine `lightCosZenith` plus sky irradiance
/// `skyFromAbove` to `key` (default 0.8: white just under the shoulder), with the surface's
/// luminance taken as no less than `minLuminance` (relative; default 1e-6, about 0.04 cd/m^2, a
/// little under full moonlight on white), so that night stays dark instead of being brightened to
/// day. All relative units; negative lightCosZenith counts as 0.
double autoExposure(const glm::dvec3& direct,
  double lightCosZenith,
  const glm::dvec3& skyFromAbove,
  double key = 0.8,
  double minLuminance = 1e-6);

/// The tone curve on one value x >= 0 (negative and NaN give 0), in [0, 1].
/// `whitePoint` is Reinhard's Lw (> 0); the other curves ignore it.
double toneMap(double x, ToneCurve curve, double whitePoint = 4.0);

/// Exposure then the curve, per channel.
glm::dvec3 toneMap(const glm::dvec3& radiance,
  double exposure,
  ToneCurve curve,
  double whitePoint = 4.0);

} // namespace cloudlayer
