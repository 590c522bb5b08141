#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/UtcTime.h"
#include "cloudlayer/Errors.h"

namespace
{
using cloudlayer::CloudLight;
using cloudlayer::lightForCloud;
using cloudlayer::LightSource;

constexpr double DEG = std::numbers::pi / 180.0;

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

const glm::dvec3 MOON_DOWN = direction(-40.0, 0.0);
} // namespace

// Sun at the zenith, cloud at sea level: the direct light is the zenith transmittance,
// exp(-(0.097 + 0.1 + 0.028)) = 0.80 in green (within 1e-3: the disc average against the point
// value and the table's interpolation), reddened (red > green > blue).
TEST(CloudLight, NoonSunlight)
{
  const CloudLight light = lightForCloud({ 0.0, 0.0, 1.0 }, MOON_DOWN, 0.5, 0.0);
  EXPECT_EQ(light.source, LightSource::Sun);
  EXPECT_EQ(light.directionToLight, glm::dvec3(0.0, 0.0, 1.0));
  const glm::dvec3 tau = cloudlayer::Atmosphere::earth().opticalDepth(0.0, 1.0);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(light.direct[c], std::exp(-tau[c]), 1e-3) << c;
  EXPECT_NEAR(light.direct.y, 0.80, 0.02);
  EXPECT_GT(light.direct.x, light.direct.y);
  EXPECT_GT(light.direct.y, light.direct.z);
  // Higher clouds get more light.
  const CloudLight high = lightForCloud({ 0.0, 0.0, 1.0 }, MOON_DOWN, 0.5, 10000.0);
  EXPECT_GT(high.direct.z, light.direct.z);
}

// Sun 2 degrees below the sea-level horizon: a cloud at 10 km (horizon dip 3.2 degrees) is still
// in sunlight, red; one at 1 km (dip 1.0 degree) is in the Earth's shadow.
TEST(CloudLight, HighCloudStaysLitAfterSunset)
{
  const glm::dvec3 sun = direction(-2.0, 270.0);
  const CloudLight high = lightForCloud(sun, MOON_DOWN, 0.0, 10000.0);
  const CloudLight low = lightForCloud(sun, MOON_DOWN, 0.0, 1000.0);
  EXPECT_EQ(high.source, LightSource::Sun);
  EXPECT_GT(high.direct.x, 1e-3);
  EXPECT_GT(high.direct.x, high.direct.z);
  EXPECT_EQ(low.direct, glm::dvec3(0.0));
  EXPECT_EQ(low.source, LightSource::None);
  // Sky light is still there for the cloud in the shadow.
  EXPECT_GT(low.sky.fromAbove.y, 0.0);
}

// Sunset at each altitude: the direct light falls continuously to 0 (no step over 0.01 degrees
// larger than 2 % of the light at 2 degrees above that altitude's horizon), and the lower the
// cloud, the higher the sun is when its light ends.
TEST(CloudLight, TwilightFallsContinuouslyAndEndsLaterHigher)
{
  double previousEnd = 90.0;
  for (double h : { 0.0, 1000.0, 5000.0, 10000.0 })
  {
    double last = lightForCloud(direction(5.0, 0.0), MOON_DOWN, 0.0, h).direct.x;
    const double reference =
      lightForCloud(direction(2.0 - 3.2 * std::sqrt(h / 1e4), 0.0), MOON_DOWN, 0.0, h).direct.x;
    double end = 90.0;
    for (double e = 5.0; e >= -6.0; e -= 0.01)
    {
      const double v = lightForCloud(direction(e, 0.0), MOON_DOWN, 0.0, h).direct.x;
      EXPECT_LE(v, last + 1e-15) << h << " " << e;
      EXPECT_LT(last - v, 0.02 * reference) << h << " " << e;
      if (v == 0.0 && end == 90.0)
        end = e;
      last = v;
    }
    EXPECT_LT(end, previousEnd) << h;
    EXPECT_EQ(last, 0.0) << h;
    previousEnd = end;
  }
}

// Night: with the sun far below the horizon the full moon is the source, 2.5e-6 of sunlight
// times its own transmittance; a half moon gives about a tenth of that (Krisciunas-Schaefer);
// with no moon, only the night-sky floor is left.
TEST(CloudLight, MoonlightAndNightFloor)
{
  const glm::dvec3 sun = direction(-30.0, 0.0);
  const glm::dvec3 moon = direction(45.0, 180.0);
  const CloudLight full = lightForCloud(sun, moon, 1.0, 2000.0);
  EXPECT_EQ(full.source, LightSource::Moon);
  EXPECT_NEAR(glm::length(full.directionToLight - moon), 0.0, 1e-12);
  const glm::dvec3 t = cloudlayer::Atmosphere::earth().discTransmittance(
    2000.0, moon.z, cloudlayer::MOON_ANGULAR_RADIUS_DEG);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(full.direct[c], cloudlayer::moonIrradianceRatio(1.0) * t[c], 1e-15) << c;
  // Full moon above the atmosphere: 0.32 lux against published 0.25-0.3 at the ground.
  EXPECT_NEAR(cloudlayer::moonIrradianceRatio(1.0), 2.5e-6, 0.1e-6);
  const double luxAboveAtmosphere =
    cloudlayer::moonIrradianceRatio(1.0) * cloudlayer::SOLAR_ILLUMINANCE_TOA_LUX;
  EXPECT_GT(luxAboveAtmosphere, 0.2);
  EXPECT_LT(luxAboveAtmosphere, 0.4);
  const double half = cloudlayer::moonIrradianceRatio(0.5) / cloudlayer::moonIrradianceRatio(1.0);
  EXPECT_GT(half, 0.06);
  EXPECT_LT(half, 0.12);
  EXPECT_EQ(cloudlayer::moonIrradianceRatio(0.0), 0.0);
  // The moonlit sky adds to the floor.
  const CloudLight none = lightForCloud(sun, direction(-30.0, 180.0), 1.0, 2000.0);
  EXPECT_EQ(none.source, LightSource::None);
  EXPECT_EQ(none.direct, glm::dvec3(0.0));
  EXPECT_NEAR(none.sky.fromAbove.y, std::numbers::pi * cloudlayer::NIGHT_SKY_RADIANCE, 1e-15);
  EXPECT_GT(full.sky.fromAbove.y, 2.0 * none.sky.fromAbove.y);
  // In daylight the moon does not take over.
  EXPECT_EQ(lightForCloud(direction(10.0, 0.0), moon, 1.0, 2000.0).source, LightSource::Sun);
}

TEST(CloudLight, RejectsBadInput)
{
  const glm::dvec3 up(0.0, 0.0, 1.0);
  EXPECT_THROW(lightForCloud(glm::dvec3(0.0), up, 0.5, 0.0), cloudlayer::InputError);
  EXPECT_THROW(
    lightForCloud(up, glm::dvec3(std::nan(""), 0.0, 1.0), 0.5, 0.0), cloudlayer::InputError);
  EXPECT_THROW(lightForCloud(up, up, 1.5, 0.0), cloudlayer::InputError);
  EXPECT_THROW(lightForCloud(up, up, std::nan(""), 0.0), cloudlayer::InputError);
  EXPECT_THROW(lightForCloud(up, up, 0.5, std::nan("")), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::moonIrradianceRatio(-0.1), cloudlayer::InputError);
  // Altitudes out of range are clamped.
  EXPECT_EQ(lightForCloud(up, up, 0.5, -50.0).direct, lightForCloud(up, up, 0.5, 0.0).direct);
}

// From the ephemeris to the light: Zurich on 2024-06-21. Minute by minute after sunset, at the
// first minute the sun is 2 degrees below the horizon a cloud at 10 km over the observer is still
// lit and one at 1 km is not; at 23:00 UTC the almost full moon (full on the 22nd) is up in the
// south and lights the clouds.
TEST(CloudLight, FromEphemerisAtSunsetAndNight)
{
  const cloudlayer::GeodeticObserver zurich{ 47.37, 8.54, 400.0 };
  bool found = false;
  for (int minute = 0; minute < 120 && !found; ++minute)
  {
    cloudlayer::UtcTime utc = cloudlayer::parseUtcTime("2024-06-21T19:00:00Z");
    utc.minute = minute % 60;
    utc.hour = 19 + minute / 60;
    const cloudlayer::SunMoonPosition sm = cloudlayer::sunAndMoonPosition(utc, zurich);
    if (sm.sun.elevationDeg > -2.0)
      continue;
    found = true;
    const CloudLight high =
      lightForCloud(sm.sun.enu, sm.moon.enu, sm.moonIlluminatedFraction, 10000.0);
    const CloudLight low =
      lightForCloud(sm.sun.enu, sm.moon.enu, sm.moonIlluminatedFraction, 1000.0);
    EXPECT_EQ(high.source, LightSource::Sun) << minute;
    EXPECT_GT(high.direct.x, 1e-3) << minute;
    EXPECT_NE(low.source, LightSource::Sun) << minute;
  }
  EXPECT_TRUE(found);
  const cloudlayer::SunMoonPosition night =
    cloudlayer::sunAndMoonPosition(cloudlayer::parseUtcTime("2024-06-21T23:00:00Z"), zurich);
  ASSERT_LT(night.sun.elevationDeg, -15.0);
  ASSERT_GT(night.moon.elevationDeg, 5.0);
  ASSERT_GT(night.moonIlluminatedFraction, 0.95);
  const CloudLight moonlit =
    lightForCloud(night.sun.enu, night.moon.enu, night.moonIlluminatedFraction, 2000.0);
  EXPECT_EQ(moonlit.source, LightSource::Moon);
  EXPECT_GT(moonlit.direct.y, 0.2 * cloudlayer::moonIrradianceRatio(1.0));
  EXPECT_LT(moonlit.direct.y, cloudlayer::moonIrradianceRatio(1.0));
}
