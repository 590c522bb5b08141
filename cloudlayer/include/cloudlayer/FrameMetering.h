#pragma once
// Metering: the exposure chosen from how bright the rendered frame is (issue #5 item 5: exposure
// that makes a sunrise, a noon and a night look plausible), as a camera's through-the-lens meter
// or a game engine's eye adaptation does it.
//
// The rule is Reinhard et al.'s ("Photographic Tone Reproduction for Digital Images",
// SIGGRAPH 2002, §2, eq. 1-2): the scene's log-average luminance
//
//   L_avg = exp(mean over pixels of log(delta + L))
//
// is mapped to the key a = 0.18 ("middle grey"): exposure = a / L_avg. The log-average keeps a
// bright sun or a dark patch from dominating. ToneMapping.h's autoExposure (a white horizontal
// surface under the light at 0.8) exposes for the light, not for the scene: it left the noon
// frame at a log-average of 0.09 (clouds lit from the side and a dim single-scattering sky) and
// clipped a quarter of the sunrise frame.
//
// Night: the metered luminance is taken as no less than MIN_METERED_LUMINANCE, so that a dark
// scene is shown dark instead of being brightened to day. 2.25e-7 of the sun's illuminance
// (0.029 cd/m^2, in the mesopic range 0.005-5 cd/m^2 of CIE 191:2010, where vision is shifting to
// the rods) caps the exposure at 0.18 / 2.25e-7 = 8e5, where autoExposure's night cap sat
// (0.8 / 1e-6), so night frames keep their level. Chosen by looking: ten times lower (8e6) made
// a full-moon flight (night_flight) look like day — blue sky, green ground; at 8e5 it shows a
// dark blue sky with grey clouds, and a fainter night (half moon, sun -14 degrees) nearly black.
//
// Frames here are what the splat pass and VTK write (FrameExposure.h): 8-bit linear codes,
// exposure x radiance clamped to [0, 1], RGB. A clipped pixel counts as 1 (an underestimate):
// meter again at the new exposure when many are clipped (meteredExposure's result makes fewer).
#include <cstdint>
#include <span>

namespace cloudlayer
{

/// Reinhard's key: the log-average luminance is shown at this linear value.
inline constexpr double METERING_KEY = 0.18;
/// Floor of the metered scene luminance, relative (SOLAR_ILLUMINANCE_TOA_LUX x it is cd/m^2).
inline constexpr double MIN_METERED_LUMINANCE = 2.25e-7;
/// Reinhard's delta in frame units: half an 8-bit code, so black pixels have a finite log.
inline constexpr double METERING_DELTA = 0.5 / 255.0;

struct FrameLuminance
{
  double logAverage = 0.0;       ///< exp(mean log(delta + Y)), frame units ([0, 1])
  double mean = 0.0;             ///< arithmetic mean of Y
  double p50 = 0.0;              ///< median Y
  double p95 = 0.0;              ///< 95th percentile of Y (nearest rank)
  double clippedFraction = 0.0;  ///< pixels with a channel at 255
  std::size_t pixels = 0;
};

/// Statistics of the Rec. 709 luminance Y of an 8-bit linear RGB frame (3 bytes a pixel, any
/// row order). Throws InputError for an empty frame or a size that is not a multiple of 3.
FrameLuminance measureFrameLuminance(std::span<const std::uint8_t> rgb);

/// The exposure that shows a scene of relative log-average luminance `sceneLogAverage` at
/// `key`: key / max(sceneLogAverage, minLuminance). A frame rendered at exposure e has
/// sceneLogAverage = FrameLuminance::logAverage / e. Throws InputError for a NaN or negative
/// luminance, or a key or floor that is not finite and > 0.
double meteredExposure(double sceneLogAverage,
  double key = METERING_KEY,
  double minLuminance = MIN_METERED_LUMINANCE);

} // namespace cloudlayer
