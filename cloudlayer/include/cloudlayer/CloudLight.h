#pragma once
// The light that reaches a cloud by time of day (issue #5 item 4; DESIGN.md §3): direct sunlight
// after the atmosphere along the slant path from the cloud's own altitude (Atmosphere.h: Rayleigh,
// Mie and ozone, with the Earth's shadow, so a high cloud stays lit after the sun has set for the
// ground), sky light for its shadowed side (SkyModel.h), moonlight at night scaled by the moon's
// phase, and a floor of starlight and airglow on moonless nights.
//
// Units: every quantity is relative to the solar irradiance at the top of the atmosphere in the
// same channel (R, G, B at 680, 550, 440 nm), so the sun above the atmosphere is (1, 1, 1): the
// colour is white-balanced to sunlight, and `direct` is the I_0 colour that
// ForwardScatteringSettings::sunlight takes. Exposure (ToneMapping.h) brings the absolute level
// back; SOLAR_IRRADIANCE_TOA_W_M2_NM and SOLAR_ILLUMINANCE_TOA_LUX convert to absolute units.
//
// Directions are in the cloud's local east-north-up frame (z up), pointing *to* the body, as
// Ephemeris.h's SkyDirection::enu gives them for an observer there. For a cloud far from the
// observer, the local zenith turns by 0.9 degrees per 100 km: pass directions for the cloud's
// place where that matters (at the horizon it decides whether the cloud is lit).
#include <glm/vec3.hpp>

#include "cloudlayer/SkyModel.h"

namespace cloudlayer
{

/// Solar spectral irradiance at the top of the atmosphere at 1 au, at 680, 550 and 440 nm
/// (W m^-2 nm^-1), of the order of the ASTM E-490 / Thuillier spectra, stated from memory
/// (uncertain by about 5 %; 440 nm sits among strong Fraunhofer lines).
inline constexpr double SOLAR_IRRADIANCE_TOA_W_M2_NM[3] = { 1.51, 1.87, 1.84 };
/// Solar illuminance at the top of the atmosphere at 1 au (lux); published values are
/// 128,000-133,000.
inline constexpr double SOLAR_ILLUMINANCE_TOA_LUX = 128000.0;

/// Apparent visual magnitudes: the sun at 1 au, and the full moon at mean distance
/// (Krisciunas & Schaefer 1991, PASP 103, 1033: m = -12.73 + 0.026 |a| + 4e-9 a^4, a the phase
/// angle in degrees).
inline constexpr double SUN_MAGNITUDE = -26.74;
inline constexpr double FULL_MOON_MAGNITUDE = -12.73;

/// Radiance of the moonless clear night sky (starlight, airglow, zodiacal light), relative to the
/// sun as above: about 2e-4 cd/m^2 (21.8 mag/arcsec^2 in V, a dark site) / SOLAR_ILLUMINANCE_TOA,
/// neutral in colour. Its horizontal illuminance, pi times it, is 6e-4 lux.
inline constexpr double NIGHT_SKY_RADIANCE = 2e-4 / SOLAR_ILLUMINANCE_TOA_LUX;

/// Moonlight above the atmosphere relative to sunlight, for the moon's illuminated fraction
/// `illuminatedFraction` in [0, 1] (Ephemeris.h): 10^(-0.4 (m_moon - m_sun)) with the
/// Krisciunas-Schaefer phase law, the phase angle being acos(2 k - 1). 2.5e-6 at full moon
/// (0.32 lux), 0.09 of that at half moon (the opposition surge: not proportional to the lit
/// area), 0 at new moon. The moon's distance (+-6 %, +-0.13 mag) is neglected.
/// Throws InputError for a fraction outside [0, 1] or NaN.
double moonIrradianceRatio(double illuminatedFraction);

/// Luminance weight of a relative colour: the Rec. 709 / sRGB Y coefficients.
double relativeLuminance(const glm::dvec3& colour);

enum class LightSource
{
  Sun,  ///< direct light from the sun
  Moon, ///< direct light from the moon (the sun's is weaker or zero)
  None, ///< neither reaches the cloud: sky light only
};

/// The light reaching a cloud.
struct CloudLight
{
  LightSource source = LightSource::None;
  /// Unit vector from the cloud to the light (the sun's when source is None), local ENU.
  glm::dvec3 directionToLight{ 0.0, 0.0, 1.0 };
  /// Direct irradiance normal to the beam after the atmosphere (relative, per channel): the
  /// disc's transmittance, times moonIrradianceRatio for the moon. I_0 for the cloud.
  glm::dvec3 direct{ 0.0 };
  /// Sky light at the cloud: from the sun's sky, the moon's sky (scaled like its direct light)
  /// and the night-sky floor. Ambient for the shadowed side.
  SkyIrradiance sky;
};

/// The light for a cloud at `cloudAltitudeM` (metres above sea level; clamped to [0, 30 km]) for
/// the sun and moon directions `sunDir`, `moonDir` (finite, non-zero; normalised here) and the
/// moon's illuminated fraction in [0, 1]. The body whose direct light is brighter (in luminance)
/// is the source. Pure; a few table lookups (3 us measured on the loaded shared machine). Throws
/// InputError for a direction that is zero or not finite, a fraction outside [0, 1] or a NaN
/// altitude.
CloudLight lightForCloud(const glm::dvec3& sunDir,
  const glm::dvec3& moonDir,
  double moonIlluminatedFraction,
  double cloudAltitudeM,
  const SkyModel& sky = SkyModel::earth());

} // namespace cloudlayer
