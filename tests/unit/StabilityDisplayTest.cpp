// Issue #8 part 2, "hard cases stay numerically stable": what happens to a cloud's light on its
// way to the display: aerial perspective over zero to hundreds of km, with the sun at the
// zenith, on the horizon and below it, and exposure and tone mapping from noon to a moonless
// night, down to zero and up to overflow. Each test is named by the property it keeps.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/AerialPerspective.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/SrgbTransfer.h"
#include "cloudlayer/ToneMapping.h"

namespace
{
using namespace cloudlayer;
constexpr double DEG = M_PI / 180.0;

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

// Aerial perspective from 0 m to 400 km, looking up, down (the segment ends at the ground),
// level and a hair below level, from sea level and 30 km, with the sun at the zenith, on the
// horizon, below it and at the nadir: transmittance finite in [0, 1], in-scattered light finite
// and >= 0; at distance 0 nothing changes (transmittance 1, in-scattering 0, to 1e-12); and the
// transmittance never increases with distance (relative 1e-9: it is exp of an integral of a
// positive extinction, and the segment's samples move with its length).
TEST(StabilityDisplay, AerialPerspectiveFiniteBoundedMonotone)
{
  const std::vector<double> distances = { 0.0, 1.0, 100.0, 1e3, 1e4, 5e4, 1e5, 2e5, 4e5 };
  for (double altitude : { 0.0, 30000.0 })
  {
    for (const glm::dvec3& view : { glm::dvec3(0, 0, 1),
           glm::dvec3(0, 0, -1),
           direction(0.0, 90.0),
           direction(-1e-6, 90.0),
           direction(-3.0, 0.0) })
    {
      for (const glm::dvec3& sun :
        { glm::dvec3(0, 0, 1), direction(0.0, 90.0), direction(-4.0, 270.0), glm::dvec3(0, 0, -1) })
      {
        glm::dvec3 previous(1.0);
        for (double d : distances)
        {
          const AerialPerspective air = aerialPerspective(d, view, sun, altitude);
          ASSERT_TRUE(finite(air.transmittance) && finite(air.inScattered)) << d;
          for (int c = 0; c < 3; ++c)
          {
            ASSERT_GE(air.transmittance[c], 0.0) << d;
            ASSERT_LE(air.transmittance[c], 1.0) << d;
            ASSERT_GE(air.inScattered[c], 0.0) << d;
            ASSERT_LE(air.transmittance[c], previous[c] * (1.0 + 1e-9)) << "distance " << d;
          }
          if (d == 0.0)
          {
            EXPECT_NEAR(air.transmittance.x, 1.0, 1e-12);
            EXPECT_NEAR(air.inScattered.x, 0.0, 1e-12);
          }
          previous = air.transmittance;
        }
      }
    }
  }
}

// Tone curves over 0, denormals, 1e-30 ... 1e30, the largest double and infinity: in [0, 1],
// never NaN, non-decreasing (a sweep of 600 values over 60 decades), 0 at 0 and 1 for the
// largest inputs; NaN and negative inputs give 0 (ToneMapping.h). Then sRGB encoding of the
// result stays in [0, 1].
TEST(StabilityDisplay, ToneCurvesBoundedMonotoneForAnyInput)
{
  const double inf = std::numeric_limits<double>::infinity();
  for (ToneCurve curve : { ToneCurve::AcesFit, ToneCurve::Reinhard, ToneCurve::Clamp })
  {
    double previous = 0.0;
    for (int i = 0; i <= 600; ++i)
    {
      const double x = std::pow(10.0, -30.0 + 0.1 * i);
      const double y = toneMap(x, curve);
      ASSERT_FALSE(std::isnan(y)) << x;
      ASSERT_GE(y, previous) << x;
      ASSERT_LE(y, 1.0) << x;
      previous = y;
      const double srgb = srgbEncode(y);
      ASSERT_GE(srgb, 0.0);
      ASSERT_LE(srgb, 1.0);
    }
    EXPECT_EQ(toneMap(0.0, curve), 0.0);
    EXPECT_GE(toneMap(std::numeric_limits<double>::denorm_min(), curve), 0.0);
    EXPECT_EQ(toneMap(std::numeric_limits<double>::max(), curve), 1.0);
    EXPECT_EQ(toneMap(inf, curve), 1.0);
    EXPECT_EQ(toneMap(std::nan(""), curve), 0.0);
    EXPECT_EQ(toneMap(-1.0, curve), 0.0);
  }
}

// Automatic exposure from noon to a moonless night, with the light exactly on the horizon
// (cos zenith 0) and below it: finite and > 0; the night's exposure is capped by minLuminance
// (night stays dark), so a moonless night's cloud maps to a small display value, not to grey.
TEST(StabilityDisplay, AutoExposureFiniteFromNoonToMoonlessNight)
{
  const glm::dvec3 moonDown = direction(-50.0, 0.0);
  double noonExposure = 0.0;
  for (double elevation : { 90.0, 30.0, 0.0, -4.0, -12.0, -30.0 })
  {
    const CloudLight light = lightForCloud(direction(elevation, 180.0), moonDown, 0.0, 1500.0);
    const double cosZenith = light.directionToLight.z;
    const double e = autoExposure(light.direct, cosZenith, light.sky.fromAbove);
    ASSERT_TRUE(std::isfinite(e)) << elevation;
    ASSERT_GT(e, 0.0) << elevation;
    if (elevation == 90.0)
    {
      noonExposure = e;
    }
    // White lit by the night-sky floor alone stays far below white on the display.
    if (elevation == -30.0)
    {
      const double white = relativeLuminance(light.sky.fromAbove) / M_PI;
      EXPECT_LT(toneMap(white * e, ToneCurve::AcesFit), 0.05);
      EXPECT_GT(e, noonExposure);
    }
  }
}
