#pragma once
// The sky behind the scene (issue #5 item 5; DESIGN.md §3): SkyModel.h's single-scattering sky
// radiance for one sun, one moon and one observer altitude, tabulated over view directions so
// that a renderer can draw it per pixel, with the discs of the sun and the moon.
//
// Table. The clear sky is symmetric about the vertical plane through the light, so each light's
// sky is tabulated over the view elevation e in [-90, 90] degrees and the azimuth a in [0, 180]
// degrees from the light's azimuth. Elevation nodes crowd toward the horizon, where the sky
// changes fastest and the ground begins: uniform in x = sign(e) sqrt(|e| / 90). Azimuth nodes are
// uniform. Lookups interpolate bilinearly in (x, a). The radiance is
//
//   L(dir) = L_sun(dir) + moonIrradianceRatio * L_moon(dir) + NIGHT_SKY_RADIANCE
//
// (the moon's sky is the same scattering with the moon as the source, as CloudLight.h does for
// the sky light on clouds). Below the horizon it is SkyModel::skyRadiance's sunlit ground seen
// through the air (a renderer's own ground covers most of it).
//
// Discs. The sun's radiance above the atmosphere is 1 / (pi alpha^2) (alpha its angular radius in
// radians; the relative units of SkyModel.h, where the sun's irradiance is 1), times the
// transmittance from the observer toward it (Atmosphere::transmittanceToTop: 0 in the Earth's
// shadow); the moon's is moonIrradianceRatio / (pi alpha_moon^2) times the same. Uniform discs
// (no limb darkening, no lunar phase shape). A texel's disc light is the disc radiance times the
// fraction of the texel the disc covers (supersampled), so the disc keeps its energy at any
// resolution.
//
// Cube-map faces (skyCubeFace): OpenGL's face order and orientation (+X, -X, +Y, -Y, +Z, -Z;
// OpenGL 4.6 core, §8.13 table 8.19) on the frame's own axes, x east, y north, z up: a renderer
// that samples the cube map with the world-space view direction (vtkSkybox's cube projection)
// sees the sky in the right place. Rows bottom to top (t = 0 first), as glTexImage2D takes them.
//
// Cost (measured by SkyDomeTest's report; shared 2-core machine): see the build() comment in
// SkyDome.cpp and the README figures. The dome depends only on the light directions and the
// observer's altitude: rebuild it when the sun moves (ReshadeRule.h's threshold), not per frame.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/SkyModel.h"

namespace cloudlayer
{

struct SkyDomeSettings
{
  /// Elevation nodes over [-90, 90] degrees (odd puts one on the horizon), in [5, 1025].
  int elevationNodes = 65;
  /// Azimuth nodes over [0, 180] degrees from the light, in [3, 1025].
  int azimuthNodes = 25;
  /// Samples per view ray (SkyModel::scatteringAlongRay), in [4, 4096].
  int steps = 24;
};

/// One light (sun or moon) and the observer: what the dome is built for. Directions ENU (z up),
/// pointing to the body; normalised here.
struct SkyDomeLights
{
  glm::dvec3 sunDir{ 0.0, 0.0, 1.0 };
  glm::dvec3 moonDir{ 0.0, 0.0, -1.0 };
  /// The moon's illuminated fraction, in [0, 1] (Ephemeris.h).
  double moonIlluminatedFraction = 0.0;
  /// Observer's altitude above sea level (metres; clamped to the atmosphere as SkyModel does).
  double observerAltitudeM = 0.0;
};

class SkyDome
{
public:
  /// Tabulates the sky. Throws InputError for settings out of range, a zero or non-finite
  /// direction, a fraction outside [0, 1] or a NaN altitude.
  explicit SkyDome(const SkyDomeLights& lights,
    const SkyDomeSettings& settings = {},
    const SkyModel& sky = SkyModel::earth());

  const SkyDomeLights& lights() const { return mLights; }

  /// Sky radiance (relative units, SkyModel.h) in `viewDir` (ENU, normalised here; zero or
  /// non-finite gives the night floor), discs excluded. Finite and >= NIGHT_SKY_RADIANCE.
  glm::dvec3 radiance(const glm::dvec3& viewDir) const;

  /// Radiance of the sun's and the moon's discs seen from the observer (relative units, per
  /// channel; 0 for a body below the observer's horizon).
  glm::dvec3 sunDiscRadiance() const { return mSunDisc; }
  glm::dvec3 moonDiscRadiance() const { return mMoonDisc; }

  /// Angular radii of the discs (radians).
  static double sunRadiusRad();
  static double moonRadiusRad();

private:
  glm::dvec3 tableLookup(const std::vector<glm::dvec3>& table,
    double lightAzimuth,
    double viewElevationX,
    double viewAzimuth) const;

  SkyDomeLights mLights;
  SkyDomeSettings mSettings;
  double mMoonRatio = 0.0;
  std::vector<glm::dvec3> mSunSky;  // [elevation node][azimuth node]
  std::vector<glm::dvec3> mMoonSky; // same, per unit moon ratio
  double mSunAzimuth = 0.0;  // atan2(y, x) of the light directions
  double mMoonAzimuth = 0.0;
  glm::dvec3 mSunDisc{ 0.0 };
  glm::dvec3 mMoonDisc{ 0.0 };
};

/// The direction (unit, frame axes) through texel (i, j) (column, row from the bottom) of cube
/// face `face` (0..5: +X, -X, +Y, -Y, +Z, -Z) of `size` x `size` texels, at the texel's centre.
/// Throws InputError for a face outside 0..5, size < 1 or a texel outside the face.
glm::dvec3 cubeFaceDirection(int face, int i, int j, int size);

/// The mean radiance over texel (i, j) of cube face `face`: the sky at the texel's centre plus
/// each disc's radiance times the fraction of the texel it covers (8 x 8 samples over the texel,
/// taken only for texels within reach of a disc). Same arguments and errors as
/// cubeFaceDirection.
glm::dvec3 cubeTexelRadiance(const SkyDome& dome, int face, int i, int j, int size);

/// The radiance (relative, cubeTexelRadiance) of every texel of cube face `face`, `size` x
/// `size`, rows bottom to top. The expensive part of an update (it depends on the dome only).
std::vector<glm::vec3> skyCubeFaceRadiance(const SkyDome& dome, int face, int size);

/// A face's radiance exposed and quantised to 8-bit RGB, linear like the rest of the frame
/// (FrameExposure.h): 255 clamp(exposure L) plus a fixed pseudo-random dither in (-0.5, 0.5) of
/// a code per texel and channel, then rounded, so that the sky's smooth gradients keep their
/// mean instead of banding in 8-bit linear steps (a step is several sRGB codes in a dark sky). Cheap: re-run it
/// when only the exposure changes. Throws InputError for a size that does not match or an
/// exposure that is negative or not finite.
std::vector<std::uint8_t> exposeCubeFace(std::span<const glm::vec3> radiance,
  int size,
  double exposure);

/// exposeCubeFace(skyCubeFaceRadiance(dome, face, size), size, exposure).
std::vector<std::uint8_t> skyCubeFace(const SkyDome& dome, int face, int size, double exposure);

} // namespace cloudlayer
