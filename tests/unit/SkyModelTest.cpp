#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/SkyModel.h"

namespace
{
using cloudlayer::SkyIrradiance;
using cloudlayer::SkyModel;

constexpr double DEG = std::numbers::pi / 180.0;

// Unit vector at elevation and azimuth (degrees; azimuth from north = +y, clockwise to east = +x).
glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

double blueOverRed(const glm::dvec3& c)
{
  return c.z / c.x;
}
} // namespace

// Midday (sun 60 degrees up): the zenith is bluer than the sky 5 degrees above the horizon, which
// the long path whitens (aerosol and the extinction of blue).
TEST(SkyModel, ZenithBluerThanHorizonAtMidday)
{
  const SkyModel& sky = SkyModel::earth();
  const glm::dvec3 sun = direction(60.0, 180.0);
  for (double azimuth : { 0.0, 90.0, 180.0 })
  {
    const glm::dvec3 zenith = sky.skyRadiance({ 0.0, 0.0, 1.0 }, sun, 0.0);
    const glm::dvec3 horizon = sky.skyRadiance(direction(5.0, azimuth), sun, 0.0);
    EXPECT_GT(blueOverRed(zenith), 1.2 * blueOverRed(horizon)) << azimuth;
    EXPECT_GT(zenith.z, zenith.y);
    EXPECT_GT(zenith.y, zenith.x);
  }
}

// Sunset (sun 1 degree up): the sky toward the sun is red, redder than the zenith and than the
// sky opposite the sun.
TEST(SkyModel, RedderTowardTheSunAtSunset)
{
  const SkyModel& sky = SkyModel::earth();
  const glm::dvec3 sun = direction(1.0, 270.0);
  const glm::dvec3 towardSun = sky.skyRadiance(direction(3.0, 270.0), sun, 0.0);
  const glm::dvec3 away = sky.skyRadiance(direction(3.0, 90.0), sun, 0.0);
  const glm::dvec3 zenith = sky.skyRadiance({ 0.0, 0.0, 1.0 }, sun, 0.0);
  EXPECT_GT(towardSun.x, towardSun.y);
  EXPECT_GT(towardSun.y, towardSun.z);
  EXPECT_LT(blueOverRed(towardSun), 0.5 * blueOverRed(zenith));
  EXPECT_LT(blueOverRed(towardSun), 0.5 * blueOverRed(away));
  EXPECT_GT(towardSun.x, away.x);
}

// Finite and non-negative for every direction and sun, at sea level, cloud heights, the top of
// the atmosphere and outside the clamped range; the sun below the horizon darkens the sky.
TEST(SkyModel, RadianceFiniteAndNonNegative)
{
  const SkyModel& sky = SkyModel::earth();
  const double heights[] = { -100.0, 0.0, 1000.0, 10000.0, 100000.0, 200000.0 };
  const double elevations[] = { -90.0, -30.0, -5.0, -1.0, -0.5, 0.0, 0.5, 1.0, 5.0, 30.0, 90.0 };
  for (double h : heights)
    for (double se : elevations)
      for (double ve : elevations)
        for (double va : { 0.0, 45.0, 180.0 })
        {
          const glm::dvec3 l = sky.skyRadiance(direction(ve, va), direction(se, 0.0), h);
          for (int c = 0; c < 3; ++c)
            ASSERT_TRUE(std::isfinite(l[c]) && l[c] >= 0.0) << h << " " << se << " " << ve;
        }
  const glm::dvec3 day = sky.skyRadiance({ 0.0, 0.0, 1.0 }, direction(30.0, 0.0), 0.0);
  const glm::dvec3 dusk = sky.skyRadiance({ 0.0, 0.0, 1.0 }, direction(-6.0, 0.0), 0.0);
  const glm::dvec3 night = sky.skyRadiance({ 0.0, 0.0, 1.0 }, direction(-30.0, 0.0), 0.0);
  EXPECT_LT(dusk.y, 1e-2 * day.y);
  EXPECT_EQ(night, glm::dvec3(0.0)); // no sunlit air above sea level at 30 degrees depression
}

// 32 samples (the default) against 1024 along the ray: within 2 % away from the sun's grazing
// shadow line (measured: 0.51 % worst).
TEST(SkyModel, ViewRayIntegrationConverged)
{
  const SkyModel& sky = SkyModel::earth();
  double worst = 0.0;
  for (double h : { 0.0, 1000.0, 10000.0 })
    for (double se : { 60.0, 10.0, 2.0 })
      for (double ve : { 90.0, 30.0, 10.0, 2.0, 0.0, -0.5, -10.0, -60.0 })
        for (double va : { 0.0, 90.0, 180.0 })
        {
          const glm::dvec3 a = sky.skyRadiance(direction(ve, va), direction(se, 0.0), h);
          const glm::dvec3 b = sky.skyRadiance(direction(ve, va), direction(se, 0.0), h, 1024);
          for (int c = 0; c < 3; ++c)
            if (b[c] > 1e-6)
              worst = std::max(worst, std::abs(a[c] / b[c] - 1.0));
        }
  EXPECT_LT(worst, 0.02);
  RecordProperty("worst_relative", std::to_string(worst));
}

// The table against a fine quadrature (16 x 32 directions, 64 samples per ray), for the sun at
// and above the horizon: within 7 % (the table's 6 x 8 directions miss part of the aureole; the
// measured worst is 5.3 %, red, 1 km, noon); light from below, which falls by orders of magnitude
// in twilight, within 7 % of itself plus 1 % of the light from above.
TEST(SkyModel, IrradianceTableMatchesFineQuadrature)
{
  const SkyModel& sky = SkyModel::earth();
  for (double h : { 0.0, 1000.0, 5000.0, 10000.0 })
    for (double se : { 0.0, 1.0, 3.0, 7.5, 12.0, 25.0, 45.0, 72.5, 90.0 })
    {
      const double mu = std::sin(se * DEG);
      const SkyIrradiance t = sky.skyIrradiance(h, mu);
      const SkyIrradiance q = sky.skyIrradianceQuadrature(h, mu, 16, 32, 64);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(t.fromAbove[c], q.fromAbove[c], 0.07 * q.fromAbove[c]) << h << " " << se;
        EXPECT_NEAR(t.meanRadiance[c], q.meanRadiance[c], 0.07 * q.meanRadiance[c])
          << h << " " << se;
        EXPECT_NEAR(t.fromBelow[c], q.fromBelow[c], 0.07 * q.fromBelow[c] + 0.01 * q.fromAbove[c])
          << h << " " << se;
      }
    }
}

// Energy: at noon with the sun at the zenith the diffuse sky irradiance on a horizontal surface
// is a plausible fraction of the direct beam. Measured (green, sea level): 0.12 (red 0.08,
// blue 0.20). Clear-sky measurements give diffuse / direct of about 0.1-0.2 at high sun
// (single scattering here, a little low). Bounds 0.05-0.3 per channel, blue > green > red.
TEST(SkyModel, NoonSkyIrradianceIsAPlausibleFractionOfDirect)
{
  const SkyModel& sky = SkyModel::earth();
  const SkyIrradiance e = sky.skyIrradiance(0.0, 1.0);
  const glm::dvec3 direct = sky.atmosphere().discTransmittance(0.0, 1.0);
  const glm::dvec3 ratio = e.fromAbove / direct;
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_GT(ratio[c], 0.05) << c;
    EXPECT_LT(ratio[c], 0.3) << c;
  }
  EXPECT_GT(ratio.z, ratio.y);
  EXPECT_GT(ratio.y, ratio.x);
  RecordProperty("noon_ratio_green", std::to_string(ratio.y));
  // The upward-facing irradiance falls from 70 degrees down through twilight and vanishes at
  // night. (Above 70 degrees the table's value varies by 2 % without a trend: the 6 x 8
  // quadrature against the aureole around a high sun.)
  double previous = sky.skyIrradiance(0.0, std::sin(70.0 * DEG)).fromAbove.y;
  for (double se = 69.0; se >= -25.0; se -= 1.0)
  {
    const double v = sky.skyIrradiance(0.0, std::sin(se * DEG)).fromAbove.y;
    EXPECT_LE(v, previous * (1.0 + 0.02)) << se; // 2 %: the coarse quadrature near the aureole
    previous = std::min(previous, v);
  }
  EXPECT_EQ(sky.skyIrradiance(0.0, std::sin(-25.0 * DEG)).fromAbove, glm::dvec3(0.0));
}

TEST(SkyModel, RejectsInvalidSettings)
{
  cloudlayer::SkyModelSettings s;
  s.viewSteps = 2;
  EXPECT_THROW(SkyModel(cloudlayer::Atmosphere::earth(), s), cloudlayer::InputError);
  s = {};
  s.groundAlbedo = std::nan("");
  EXPECT_THROW(SkyModel(cloudlayer::Atmosphere::earth(), s), cloudlayer::InputError);
}
