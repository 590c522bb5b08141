#pragma once
// The clear sky seen through the atmosphere of Atmosphere.h (DESIGN.md §3: a sky behind the
// clouds and sky ambient from the same atmosphere): single scattering after Nishita et al.,
// "Display of the Earth taking into account atmospheric scattering" (SIGGRAPH 1993). Along a view
// ray the in-scattered radiance is
//
//   L = integral of T_view(t) T_sun(x(t)) [beta_R(h) P_R(theta) + beta_M(h) P_M(theta)] / (4 pi) dt
//
// with T_sun the sun disc's transmittance from each sample to the top of the atmosphere (0 in the
// Earth's shadow), P_R = 3/4 (1 + cos^2) and P_M Cornette-Shanks (g = 0.76 by default); both
// have mean 1 over the sphere (PhaseFunction.h), hence the 1 / (4 pi). theta is between the
// direction sunlight travels and the direction toward the observer: cos theta = dot(view, sun).
// Ozone only absorbs (in T). Higher orders of scattering in the air are left out: the sky is
// somewhat too dark near the horizon and in deep twilight (Bruneton & Neyret 2008 find multiple
// scattering adds of the order of 10-30 % in daylight).
//
// Units: radiance relative to the solar irradiance at the top of the atmosphere in the same
// channel (per steradian): a white Lambertian surface facing the sun above the atmosphere has
// radiance 1 / pi. Multiply by SOLAR_IRRADIANCE_TOA (CloudLight.h) for W m^-2 nm^-1 sr^-1.
//
// Directions are unit vectors (normalised here) in the observer's local frame, z up (east,
// north, up as in Ephemeris.h); sun directions point *to* the sun.
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Atmosphere.h"

namespace cloudlayer
{

/// Light along a view ray segment: the fraction of the light from its far end that reaches the
/// observer, and the light scattered into the ray on the way (relative radiance, see above).
struct ScatteringAlongRay
{
  glm::dvec3 transmittance{ 1.0 };
  glm::dvec3 inScattered{ 0.0 };
  bool hitsGround = false; ///< the segment ended on the ground
  double lengthM = 0.0;    ///< the segment's length
};

/// Sky light falling on a point: irradiance on a horizontal surface facing up (from the upper
/// hemisphere) and facing down (from the lower one: air below and the ground), and the radiance
/// averaged over all directions (fluence / 4 pi: what an isotropic particle scatters). Relative
/// to the solar irradiance at the top of the atmosphere.
struct SkyIrradiance
{
  glm::dvec3 fromAbove{ 0.0 };
  glm::dvec3 fromBelow{ 0.0 };
  glm::dvec3 meanRadiance{ 0.0 };
};

struct SkyModelSettings
{
  /// Samples along each view ray (split at the tangent point), in [4, 4096].
  int viewSteps = 32;
  /// Lambertian albedo of the ground, in [0, 1]; it reflects direct sunlight only.
  double groundAlbedo = 0.1;
};

class SkyModel
{
public:
  using Settings = SkyModelSettings;

  /// Builds the sky-irradiance table (about 0.8 s on the shared 2-core machine). Throws InputError
  /// for settings out of range.
  explicit SkyModel(const Atmosphere& atmosphere = Atmosphere::earth(),
    const Settings& settings = {});

  /// The shared default sky over Atmosphere::earth(), built on first use.
  static const SkyModel& earth();

  const Atmosphere& atmosphere() const { return mAtmosphere; }
  const Settings& settings() const { return mSettings; }

  /// Single scattering along the ray from altitude `altitudeM` in direction `viewDir` up to
  /// `maxDistanceM` (metres, >= 0; infinity for the whole ray) or where the ray leaves the air or
  /// meets the ground. `steps` <= 0 takes settings().viewSteps. The ground's own reflected light
  /// is not included (skyRadiance adds it).
  ScatteringAlongRay scatteringAlongRay(double altitudeM,
    const glm::dvec3& viewDir,
    const glm::dvec3& sunDir,
    double maxDistanceM,
    int steps = 0) const;

  /// Radiance of the sky (relative units) seen from altitude `observerAltitudeM` in `viewDir`:
  /// the in-scattered light of the whole ray plus, below the horizon, the sunlit ground seen
  /// through the air. Finite and >= 0 for every finite input; the sun's disc is not included.
  /// About 20 us per call (median, measured on the shared 2-core machine under load 12; the
  /// report test in AtmosphereReportTest.cpp): tabulate it for a sky dome, not per pixel.
  glm::dvec3 skyRadiance(const glm::dvec3& viewDir,
    const glm::dvec3& sunDir,
    double observerAltitudeM,
    int steps = 0) const;

  /// Sky light at altitude `altitudeM` for a sun at zenith cosine `sunCosZenith`, interpolated
  /// from the table (altitudes 0-30 km clamped, sun elevations -20 to 90 degrees; below -20 it is
  /// 0). Cheap: per cloud per frame.
  SkyIrradiance skyIrradiance(double altitudeM, double sunCosZenith) const;

  /// The same by quadrature of skyRadiance over the sphere: `zenithNodes` Gauss-Legendre nodes
  /// in cos(zenith) per hemisphere, `azimuthNodes` midpoint nodes over the half circle (the sky
  /// is symmetric about the sun's vertical). Slow; the table is built with it.
  SkyIrradiance skyIrradianceQuadrature(double altitudeM,
    double sunCosZenith,
    int zenithNodes = 8,
    int azimuthNodes = 8,
    int steps = 0) const;

  static constexpr double TABLE_MAX_ALTITUDE_M = 30000.0;
  static constexpr double TABLE_MIN_SUN_ELEVATION_DEG = -20.0;
  static constexpr int TABLE_ALTITUDES = 10;
  /// Sun elevation nodes: 1 degree apart from -20 to 20 degrees (twilight changes fast), then
  /// 2.5 degrees apart up to 90.
  static constexpr int TABLE_ELEVATIONS = 69;
  /// Quadrature the table is built with (zenith nodes, azimuth nodes, steps per ray).
  static constexpr int TABLE_ZENITH_NODES = 6;
  static constexpr int TABLE_AZIMUTH_NODES = 8;
  static constexpr int TABLE_STEPS = 24;

private:
  glm::dvec3 sunTransmittance(double altitudeM, double sunCosZenith) const;
  void buildTable();

  Atmosphere mAtmosphere;
  Settings mSettings;
  std::vector<SkyIrradiance> mTable; // [altitude node][elevation node], log of each value
};

} // namespace cloudlayer
