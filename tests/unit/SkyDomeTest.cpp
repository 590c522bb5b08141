#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/SkyDome.h"

namespace
{
using cloudlayer::SkyDome;
using cloudlayer::SkyDomeLights;

constexpr double PI = std::numbers::pi;
constexpr double DEG = PI / 180.0;

// ENU direction from elevation and azimuth (from north, toward east), degrees.
glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

SkyDomeLights lights(double sunElevationDeg, double sunAzimuthDeg, double altitudeM = 500.0)
{
  SkyDomeLights l;
  l.sunDir = direction(sunElevationDeg, sunAzimuthDeg);
  l.moonDir = direction(-40.0, 0.0);
  l.moonIlluminatedFraction = 0.0;
  l.observerAltitudeM = altitudeM;
  return l;
}

// Solid angle of a cube-map texel (face plane at distance 1, texel side 2 / size): the exact
// integral of 1 / (1 + u^2 + v^2)^(3/2) over the square, by its closed form
// atan(u v / sqrt(1 + u^2 + v^2)) at the corners.
double texelSolidAngle(int i, int j, int size)
{
  const auto corner = [](double u, double v) { return std::atan2(u * v, std::sqrt(1.0 + u * u + v * v)); };
  const double u0 = 2.0 * i / size - 1.0;
  const double u1 = 2.0 * (i + 1) / size - 1.0;
  const double v0 = 2.0 * j / size - 1.0;
  const double v1 = 2.0 * (j + 1) / size - 1.0;
  return corner(u1, v1) - corner(u0, v1) - corner(u1, v0) + corner(u0, v0);
}
} // namespace

// At the table's nodes the dome is SkyModel::skyRadiance plus the night floor (only rounding);
// between nodes it interpolates. Off-node tolerance: 8 % per channel above 3 degrees of
// elevation and more than 10 degrees from the sun (measured worst 3.1 % with the default 65 x 25
// table, sun at 30 degrees; the aureole around the sun and the horizon are steeper and excluded).
TEST(SkyDome, MatchesSkyModelOnAndBetweenNodes)
{
  const SkyDomeLights l = lights(30.0, 135.0);
  cloudlayer::SkyDomeSettings settings;
  const SkyDome dome(l, settings);
  const cloudlayer::SkyModel& sky = cloudlayer::SkyModel::earth();
  const glm::dvec3 floor(cloudlayer::NIGHT_SKY_RADIANCE);
  // A node: elevation x = 0.5 -> 22.5 degrees; azimuth 45 degrees from the sun (node 6 of 25).
  {
    const glm::dvec3 v = direction(22.5, 135.0 + 45.0);
    const glm::dvec3 expected = sky.skyRadiance(v, l.sunDir, l.observerAltitudeM, settings.steps) + floor;
    const glm::dvec3 got = dome.radiance(v);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], expected[c], 1e-9 * expected[c]) << c;
  }
  double worst = 0.0;
  for (double e = 3.3; e < 88.0; e += 7.1)
  {
    for (double a = 3.7; a < 360.0; a += 13.3)
    {
      const glm::dvec3 v = direction(e, a);
      if (std::acos(glm::dot(v, l.sunDir)) < 10.0 * DEG)
        continue;
      const glm::dvec3 expected = sky.skyRadiance(v, l.sunDir, l.observerAltitudeM, settings.steps) + floor;
      const glm::dvec3 got = dome.radiance(v);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(got[c], expected[c], 0.08 * expected[c]) << e << " " << a << " " << c;
        worst = std::max(worst, std::abs(got[c] / expected[c] - 1.0));
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// The sky is the same on both sides of the sun's vertical plane.
TEST(SkyDome, SymmetricAboutTheSunsVertical)
{
  const SkyDome dome(lights(10.0, 100.0));
  for (double e : { -5.0, 0.5, 12.0, 60.0 })
    for (double da : { 5.0, 40.0, 120.0, 179.0 })
    {
      const glm::dvec3 left = dome.radiance(direction(e, 100.0 - da));
      const glm::dvec3 right = dome.radiance(direction(e, 100.0 + da));
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(left[c], right[c], 1e-12 + 1e-9 * right[c]) << e << " " << da;
    }
}

// Night without a moon: the floor only, everywhere; a full moon brightens the sky around it.
TEST(SkyDome, NightIsTheFloorAndTheMoonAddsToIt)
{
  SkyDomeLights l = lights(-50.0, 0.0);
  const SkyDome dark(l);
  for (double e : { -30.0, 0.0, 45.0, 90.0 })
    EXPECT_EQ(dark.radiance(direction(e, 33.0)), glm::dvec3(cloudlayer::NIGHT_SKY_RADIANCE));
  EXPECT_EQ(dark.sunDiscRadiance(), glm::dvec3(0.0));
  l.moonDir = direction(40.0, 180.0);
  l.moonIlluminatedFraction = 1.0;
  const SkyDome moonlit(l);
  EXPECT_GT(moonlit.radiance(direction(30.0, 180.0)).z, cloudlayer::NIGHT_SKY_RADIANCE * 1.5);
  EXPECT_GT(moonlit.moonDiscRadiance().y, 0.0);
}

// The sun's disc carries the sun's light: its disc radiance integrated over the cube map (the
// texels' light above the sky, times their solid angle) is the sun's irradiance, the
// transmittance toward it times 1. Tolerance 3 %: 8 x 8 samples per texel over the disc's edge
// texels (measured 0.4 % at 256 texels a face). The whole cube covers 4 pi.
TEST(SkyDome, SunDiscCarriesTheSunsIrradiance)
{
  const SkyDomeLights l = lights(35.0, 200.0);
  const SkyDome dome(l);
  const int size = 256;
  double disc = 0.0;
  double sphere = 0.0;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
      {
        const double w = texelSolidAngle(i, j, size);
        sphere += w;
        const glm::dvec3 d = cloudlayer::cubeFaceDirection(face, i, j, size);
        if (glm::dot(d, l.sunDir) < std::cos(2.0 * DEG))
          continue;
        disc += (cloudlayer::cubeTexelRadiance(dome, face, i, j, size) - dome.radiance(d)).y * w;
      }
  EXPECT_NEAR(sphere, 4.0 * PI, 1e-9);
  const double expected =
    cloudlayer::SkyModel::earth().atmosphere().transmittanceToTop(l.observerAltitudeM, l.sunDir.z).y;
  EXPECT_NEAR(disc, expected, 0.03 * expected);
  RecordProperty("disc_irradiance_ratio", std::to_string(disc / expected));
}

// Faces in OpenGL's order and orientation: each face's centre is its axis, every texel lies on
// its face (its largest coordinate is the face's axis), and the corners of adjacent faces meet.
TEST(SkyDome, CubeFacesFollowOpenGL)
{
  const glm::dvec3 axes[6] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  const int size = 64;
  for (int face = 0; face < 6; ++face)
  {
    const glm::dvec3 centre = glm::normalize(cloudlayer::cubeFaceDirection(face, 31, 31, size) +
      cloudlayer::cubeFaceDirection(face, 32, 32, size));
    EXPECT_NEAR(glm::dot(centre, axes[face]), 1.0, 1e-12) << face;
    for (int j = 0; j < size; j += 9)
      for (int i = 0; i < size; i += 7)
      {
        const glm::dvec3 d = cloudlayer::cubeFaceDirection(face, i, j, size);
        EXPECT_NEAR(glm::length(d), 1.0, 1e-12);
        const glm::dvec3 a = glm::abs(d);
        EXPECT_GE(glm::dot(d, axes[face]), std::max({ a.x, a.y, a.z }) - 1e-12) << face;
      }
  }
  // OpenGL table 8.19: on +X, s grows toward -z and t toward -y; on +Z, s toward +x, t toward -y.
  EXPECT_LT(cloudlayer::cubeFaceDirection(0, 63, 32, size).z, 0.0);
  EXPECT_LT(cloudlayer::cubeFaceDirection(0, 32, 63, size).y, 0.0);
  EXPECT_GT(cloudlayer::cubeFaceDirection(4, 63, 32, size).x, 0.0);
  EXPECT_LT(cloudlayer::cubeFaceDirection(4, 32, 63, size).y, 0.0);
  EXPECT_GT(cloudlayer::cubeFaceDirection(2, 32, 63, size).z, 0.0); // +Y: t toward +z
}

// The face holds the exposed, clamped radiance, 8-bit, dithered: a face looking at the noon sun
// is white at the sun and darker elsewhere; each texel within half a code of its exact value
// (the dither); over a flat 64 x 64 patch at 3.25 codes the mean is 3.25 within 0.03 code (the
// dither's mean is 0; its standard error over 4096 texels is 0.007) and only the neighbours 3 and
// 4 (a quarter of the texels), occur; exposure 0 gives black.
TEST(SkyDome, FaceIsExposedAndClamped)
{
  const SkyDome dome(lights(89.0, 0.0));
  const int size = 32;
  const std::vector<std::uint8_t> up = cloudlayer::skyCubeFace(dome, 4, size, 3.0);
  ASSERT_EQ(up.size(), std::size_t(size * size * 3));
  const std::uint8_t brightest = *std::max_element(up.begin(), up.end());
  EXPECT_EQ(brightest, 255);
  const glm::dvec3 corner = dome.radiance(cloudlayer::cubeFaceDirection(4, 0, 0, size)) * 3.0;
  EXPECT_LE(std::abs(up[0] - 255.0 * std::min(1.0, corner.x)), 0.5 + 1e-9);
  // A flat patch: every texel of one radiance.
  const std::vector<glm::vec3> flat(64 * 64, glm::vec3(3.25f / 255.0f));
  const std::vector<std::uint8_t> block = cloudlayer::exposeCubeFace(flat, 64, 1.0);
  double sum = 0.0;
  int threes = 0;
  int fours = 0;
  for (std::size_t k = 0; k < block.size(); k += 3)
  {
    sum += block[k];
    threes += block[k] == 3;
    fours += block[k] == 4;
  }
  EXPECT_NEAR(sum / 4096.0, 3.25, 0.03);
  EXPECT_EQ(threes + fours, 4096);
  EXPECT_GT(fours, 700); // a quarter of them: 1024 expected
  EXPECT_LT(fours, 1350);
  EXPECT_THROW(cloudlayer::exposeCubeFace(flat, 5, 1.0), cloudlayer::InputError);
  const std::vector<std::uint8_t> black = cloudlayer::skyCubeFace(dome, 4, size, 0.0);
  EXPECT_EQ(*std::max_element(black.begin(), black.end()), 0);
}

TEST(SkyDome, RejectsBadInput)
{
  SkyDomeLights l = lights(10.0, 0.0);
  cloudlayer::SkyDomeSettings s;
  s.elevationNodes = 3;
  EXPECT_THROW(SkyDome(l, s), cloudlayer::InputError);
  s = {};
  s.steps = 2;
  EXPECT_THROW(SkyDome(l, s), cloudlayer::InputError);
  l.sunDir = glm::dvec3(0.0);
  EXPECT_THROW(SkyDome{ l }, cloudlayer::InputError);
  l = lights(10.0, 0.0);
  l.moonIlluminatedFraction = 1.5;
  EXPECT_THROW(SkyDome{ l }, cloudlayer::InputError);
  l = lights(10.0, 0.0);
  l.observerAltitudeM = std::nan("");
  EXPECT_THROW(SkyDome{ l }, cloudlayer::InputError);
  const SkyDome dome(lights(10.0, 0.0));
  EXPECT_THROW(cloudlayer::cubeFaceDirection(6, 0, 0, 8), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::cubeFaceDirection(0, 8, 0, 8), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::skyCubeFace(dome, 0, 0, 1.0), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::skyCubeFace(dome, 0, 8, -1.0), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::skyCubeFace(dome, 0, 8, std::nan("")), cloudlayer::InputError);
}

// The cost of one update, median of 5 (printed): the table, the six faces' radiance at 256
// texels (SkyBackground's default), and their exposure (all a new exposure costs):
//   cloudlayer_unit_tests --gtest_filter='SkyDome.DISABLED_*' --gtest_also_run_disabled_tests
TEST(SkyDome, DISABLED_UpdateCost)
{
  std::vector<double> tableMs;
  std::vector<double> facesMs;
  std::vector<double> exposeMs;
  std::size_t sink = 0;
  for (int run = 0; run < 5; ++run)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const SkyDome dome(lights(20.0 + run, 120.0, 900.0));
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<std::vector<glm::vec3>> faces;
    for (int face = 0; face < 6; ++face)
      faces.push_back(cloudlayer::skyCubeFaceRadiance(dome, face, 256));
    const auto t2 = std::chrono::steady_clock::now();
    for (int face = 0; face < 6; ++face)
      sink += cloudlayer::exposeCubeFace(faces[std::size_t(face)], 256, 3.0)[100];
    const auto t3 = std::chrono::steady_clock::now();
    tableMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    facesMs.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    exposeMs.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
  }
  std::sort(tableMs.begin(), tableMs.end());
  std::sort(facesMs.begin(), facesMs.end());
  std::sort(exposeMs.begin(), exposeMs.end());
  std::printf("sky dome update, median of 5: table %.1f ms, 6 faces of 256^2: radiance %.1f ms, "
              "exposure %.1f ms (sink %zu)\n",
    tableMs[2], facesMs[2], exposeMs[2], sink);
}
