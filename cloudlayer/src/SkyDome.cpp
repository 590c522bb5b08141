#include "cloudlayer/SkyDome.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Parallel.h"

namespace cloudlayer
{

namespace
{
constexpr double PI = std::numbers::pi;
constexpr double DEG = PI / 180.0;
// Below this elevation a light's single-scattering sky is zero to double precision in every
// channel that matters (the Earth's shadow covers the air above the observer): not tabulated.
constexpr double DARK_BELOW_DEG = -30.0;

glm::dvec3 checkedUnit(const glm::dvec3& v, const char* what)
{
  const double length = glm::length(v);
  if (!(length > 0.0 && std::isfinite(length)))
  {
    throw InputError(std::string("sky dome: ") + what + ": expected a finite non-zero vector");
  }
  return v / length;
}

void checkRange(int value, int lo, int hi, const char* what)
{
  if (value < lo || value > hi)
  {
    throw InputError(std::string("sky dome: ") + what + ": expected an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                     std::to_string(value));
  }
}

// The elevation (radians) of node coordinate x in [-1, 1]: sign(x) x^2 90 degrees.
double elevationOfX(double x)
{
  return std::copysign(x * x, x) * 0.5 * PI;
}

double xOfElevation(double elevation)
{
  return std::copysign(std::sqrt(std::min(1.0, std::abs(elevation) / (0.5 * PI))), elevation);
}

void checkTexel(int face, int i, int j, int size)
{
  if (face < 0 || face > 5)
  {
    throw InputError("sky dome: cube face: expected 0..5, found " + std::to_string(face));
  }
  if (size < 1)
  {
    throw InputError("sky dome: cube face size: expected >= 1, found " + std::to_string(size));
  }
  if (i < 0 || j < 0 || i >= size || j >= size)
  {
    throw InputError("sky dome: texel (" + std::to_string(i) + ", " + std::to_string(j) +
                     "): expected inside a face of " + std::to_string(size) + " texels");
  }
}

// Face coordinates (sc, tc) in [-1, 1] to a direction (not normalised), OpenGL's table.
glm::dvec3 faceDirection(int face, double sc, double tc)
{
  switch (face)
  {
    case 0:
      return { 1.0, -tc, -sc };
    case 1:
      return { -1.0, -tc, sc };
    case 2:
      return { sc, 1.0, tc };
    case 3:
      return { sc, -1.0, -tc };
    case 4:
      return { sc, -tc, 1.0 };
    default:
      return { -sc, -tc, -1.0 };
  }
}
} // namespace

double SkyDome::sunRadiusRad()
{
  return SUN_ANGULAR_RADIUS_DEG * DEG;
}

double SkyDome::moonRadiusRad()
{
  return MOON_ANGULAR_RADIUS_DEG * DEG;
}

SkyDome::SkyDome(const SkyDomeLights& lights, const SkyDomeSettings& settings, const SkyModel& sky)
  : mLights(lights)
  , mSettings(settings)
{
  checkRange(settings.elevationNodes, 5, 1025, "elevation nodes");
  checkRange(settings.azimuthNodes, 3, 1025, "azimuth nodes");
  checkRange(settings.steps, 4, 4096, "steps");
  mLights.sunDir = checkedUnit(lights.sunDir, "sun direction");
  mLights.moonDir = checkedUnit(lights.moonDir, "moon direction");
  if (std::isnan(lights.observerAltitudeM))
  {
    throw InputError("sky dome: observer altitude: expected a number, found NaN");
  }
  mMoonRatio = moonIrradianceRatio(lights.moonIlluminatedFraction); // validates the fraction

  const int ne = settings.elevationNodes;
  const int na = settings.azimuthNodes;
  const auto tabulate = [&](const glm::dvec3& lightDir, std::vector<glm::dvec3>& table)
  {
    table.assign(std::size_t(ne) * std::size_t(na), glm::dvec3(0.0));
    const double lightElevation = std::asin(std::clamp(lightDir.z, -1.0, 1.0));
    if (lightElevation < DARK_BELOW_DEG * DEG)
    {
      return;
    }
    // The light in the table's own frame: azimuth 0 (along x).
    const glm::dvec3 light(std::cos(lightElevation), 0.0, std::sin(lightElevation));
    for (int k = 0; k < ne; ++k)
    {
      const double e = elevationOfX(-1.0 + 2.0 * k / (ne - 1));
      for (int m = 0; m < na; ++m)
      {
        const double a = PI * m / (na - 1);
        const glm::dvec3 view(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
        table[std::size_t(k) * std::size_t(na) + std::size_t(m)] =
          glm::max(sky.skyRadiance(view, light, lights.observerAltitudeM, settings.steps),
            glm::dvec3(0.0));
      }
    }
  };
  tabulate(mLights.sunDir, mSunSky);
  if (mMoonRatio > 0.0)
  {
    tabulate(mLights.moonDir, mMoonSky);
  }

  mSunAzimuth = std::atan2(mLights.sunDir.y, mLights.sunDir.x);
  mMoonAzimuth = std::atan2(mLights.moonDir.y, mLights.moonDir.x);
  const Atmosphere& air = sky.atmosphere();
  const double sunRadius = sunRadiusRad();
  const double moonRadius = moonRadiusRad();
  mSunDisc = air.transmittanceToTop(lights.observerAltitudeM, mLights.sunDir.z) /
             (PI * sunRadius * sunRadius);
  mMoonDisc = air.transmittanceToTop(lights.observerAltitudeM, mLights.moonDir.z) * mMoonRatio /
              (PI * moonRadius * moonRadius);
}

glm::dvec3 SkyDome::tableLookup(const std::vector<glm::dvec3>& table,
  double lightAzimuth,
  double viewElevationX,
  double viewAzimuth) const
{
  if (table.empty())
  {
    return glm::dvec3(0.0);
  }
  const int ne = mSettings.elevationNodes;
  const int na = mSettings.azimuthNodes;
  const double a = std::abs(std::remainder(viewAzimuth - lightAzimuth, 2.0 * PI)); // [0, pi]
  const double fe = std::clamp((viewElevationX + 1.0) * 0.5 * (ne - 1), 0.0, double(ne - 1));
  const double fa = std::clamp(a / PI * (na - 1), 0.0, double(na - 1));
  const int k0 = std::min(int(fe), ne - 2);
  const int m0 = std::min(int(fa), na - 2);
  const double we = fe - k0;
  const double wa = fa - m0;
  const auto at = [&](int k, int m) { return table[std::size_t(k) * std::size_t(na) + std::size_t(m)]; };
  return (at(k0, m0) * (1.0 - wa) + at(k0, m0 + 1) * wa) * (1.0 - we) +
         (at(k0 + 1, m0) * (1.0 - wa) + at(k0 + 1, m0 + 1) * wa) * we;
}

glm::dvec3 SkyDome::radiance(const glm::dvec3& viewDir) const
{
  const double length = glm::length(viewDir);
  glm::dvec3 l(NIGHT_SKY_RADIANCE);
  if (!(length > 0.0 && std::isfinite(length)))
  {
    return l;
  }
  const glm::dvec3 v = viewDir / length;
  const double x = xOfElevation(std::asin(std::clamp(v.z, -1.0, 1.0)));
  const double azimuth = std::atan2(v.y, v.x);
  l += tableLookup(mSunSky, mSunAzimuth, x, azimuth);
  if (mMoonRatio > 0.0)
  {
    l += tableLookup(mMoonSky, mMoonAzimuth, x, azimuth) * mMoonRatio;
  }
  return l;
}

glm::dvec3 cubeFaceDirection(int face, int i, int j, int size)
{
  checkTexel(face, i, j, size);
  const double sc = 2.0 * (i + 0.5) / size - 1.0;
  const double tc = 2.0 * (j + 0.5) / size - 1.0;
  return glm::normalize(faceDirection(face, sc, tc));
}

glm::dvec3 cubeTexelRadiance(const SkyDome& dome, int face, int i, int j, int size)
{
  const glm::dvec3 centre = cubeFaceDirection(face, i, j, size);
  glm::dvec3 l = dome.radiance(centre);
  // A texel spans 2 / size of the face plane at distance 1: at most sqrt(2) / size radians from
  // its centre to a corner (the most at the face's centre).
  const double reach = std::sqrt(2.0) / size;
  const auto disc = [&](const glm::dvec3& toBody, double radius, const glm::dvec3& discRadiance)
  {
    if (discRadiance == glm::dvec3(0.0) ||
        std::acos(std::clamp(glm::dot(centre, toBody), -1.0, 1.0)) > radius + reach)
    {
      return;
    }
    constexpr int N = 8;
    const double cosRadius = std::cos(radius);
    int inside = 0;
    for (int a = 0; a < N; ++a)
    {
      for (int b = 0; b < N; ++b)
      {
        const double sc = 2.0 * (i + (a + 0.5) / N) / size - 1.0;
        const double tc = 2.0 * (j + (b + 0.5) / N) / size - 1.0;
        if (glm::dot(glm::normalize(faceDirection(face, sc, tc)), toBody) >= cosRadius)
        {
          ++inside;
        }
      }
    }
    l += discRadiance * (double(inside) / (N * N));
  };
  disc(dome.lights().sunDir, SkyDome::sunRadiusRad(), dome.sunDiscRadiance());
  disc(dome.lights().moonDir, SkyDome::moonRadiusRad(), dome.moonDiscRadiance());
  return l;
}

std::vector<glm::vec3> skyCubeFaceRadiance(const SkyDome& dome, int face, int size)
{
  checkTexel(face, 0, 0, size);
  std::vector<glm::vec3> radiance(std::size_t(size) * std::size_t(size));
  parallelFor(radiance.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t t = begin; t < end; ++t)
      {
        radiance[t] = glm::vec3(cubeTexelRadiance(
          dome, face, int(t % std::size_t(size)), int(t / std::size_t(size)), size));
      }
    });
  return radiance;
}

std::vector<std::uint8_t> exposeCubeFace(std::span<const glm::vec3> radiance,
  int size,
  double exposure)
{
  if (!(exposure >= 0.0 && std::isfinite(exposure)))
  {
    throw InputError("sky dome: exposure: expected a finite number >= 0");
  }
  if (size < 1 || radiance.size() != std::size_t(size) * std::size_t(size))
  {
    throw InputError("sky dome: face radiance: expected size x size texels");
  }
  std::vector<std::uint8_t> rgb(radiance.size() * 3);
  for (std::size_t t = 0; t < radiance.size(); ++t)
  {
    // A fixed pseudo-random threshold per texel and channel (a 32-bit integer hash, Wang's), in
    // (-0.5, 0.5): white noise, which shows as fine grain where a regular (Bayer) pattern showed
    // as a mesh once the texels are magnified on screen.
    for (int c = 0; c < 3; ++c)
    {
      std::uint32_t h = std::uint32_t(t) * 3u + std::uint32_t(c);
      h = (h ^ 61u) ^ (h >> 16);
      h *= 9u;
      h ^= h >> 4;
      h *= 0x27d4eb2du;
      h ^= h >> 15;
      const double dither = (double(h >> 8) + 0.5) / double(1u << 24) - 0.5;
      const double v = std::clamp(double(radiance[t][c]) * exposure, 0.0, 1.0) * 255.0;
      rgb[t * 3 + std::size_t(c)] =
        static_cast<std::uint8_t>(std::clamp(std::floor(v + 0.5 + dither), 0.0, 255.0));
    }
  }
  return rgb;
}

std::vector<std::uint8_t> skyCubeFace(const SkyDome& dome, int face, int size, double exposure)
{
  return exposeCubeFace(skyCubeFaceRadiance(dome, face, size), size, exposure);
}

} // namespace cloudlayer
