#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/FrameExposure.h"
#include "cloudlayer/FrameMetering.h"

namespace
{
constexpr double DEG = std::numbers::pi / 180.0;

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

// A frame of n pixels of one relative radiance, exposed and quantised as the renderer does it.
std::vector<std::uint8_t> uniformFrame(const glm::dvec3& radiance, double exposure, std::size_t n)
{
  std::vector<std::uint8_t> rgb;
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c)
      rgb.push_back(cloudlayer::exposeTo8Bit(radiance[c], exposure));
  return rgb;
}
} // namespace

TEST(FrameMetering, StatisticsOfAKnownFrame)
{
  // Half the pixels black, half white: log-average sqrt(delta (1 + delta)), mean 0.5.
  std::vector<std::uint8_t> rgb;
  for (int p = 0; p < 100; ++p)
    for (int c = 0; c < 3; ++c)
      rgb.push_back(p % 2 ? 255 : 0);
  const cloudlayer::FrameLuminance f = cloudlayer::measureFrameLuminance(rgb);
  const double d = cloudlayer::METERING_DELTA;
  EXPECT_NEAR(f.logAverage, std::sqrt(d * (1.0 + d)), 1e-12);
  EXPECT_NEAR(f.mean, 0.5, 1e-12);
  EXPECT_NEAR(f.clippedFraction, 0.5, 1e-12);
  EXPECT_NEAR(f.p95, 1.0, 1e-12);
  EXPECT_EQ(f.pixels, 100u);
  EXPECT_THROW(cloudlayer::measureFrameLuminance(std::vector<std::uint8_t>{}), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::measureFrameLuminance(std::vector<std::uint8_t>{ 1, 2 }), cloudlayer::InputError);
}

// A grey world (an 18 % Lambertian surface under the sun's direct light and the sky's, the
// world's average) metered from a frame rendered at a wrong exposure (twice too bright) comes out
// at the key, 0.18, at sunrise, noon and sunset: within 3 % (8-bit quantisation of the metering
// frame: the sunrise grey's blue channel sits at code 14, +-3.6 % in that channel, 0.3 % in Y;
// Reinhard's delta adds 0.5 %). At night the scene is below the floor: the exposure is the
// floor's, and the grey shows darker than by day — under a bright moon (0.8 lit, 30 degrees up:
// measured 0.013) below 10 % of the key, on a moonless night (the night-sky floor's light) below
// 0.2 % of it.
TEST(FrameMetering, GreyWorldLandsOnTheKeyByDayAndStaysDarkAtNight)
{
  struct Case
  {
    const char* name;
    double sunElevationDeg;
    bool day;
    double moonFraction;
    double darkerThan; // night: the grey shows below this fraction of the key
  };
  for (const Case& c : { Case{ "sunrise", 2.0, true, 0.8, 1.0 }, Case{ "noon", 64.0, true, 0.8, 1.0 },
         Case{ "sunset", 1.0, true, 0.8, 1.0 }, Case{ "moonlit night", -30.0, false, 0.8, 0.1 },
         Case{ "moonless night", -30.0, false, 0.0, 0.002 } })
  {
    const glm::dvec3 sun = direction(c.sunElevationDeg, c.sunElevationDeg > 30 ? 180.0 : 70.0);
    const cloudlayer::CloudLight light =
      cloudlayer::lightForCloud(sun, direction(30.0, 250.0), c.moonFraction, 600.0);
    const double mu = std::max(0.0, light.directionToLight.z);
    const glm::dvec3 grey = 0.18 * (light.direct * mu + light.sky.fromAbove) / std::numbers::pi;
    const double y = cloudlayer::relativeLuminance(grey);
    // The metering frame: exposed to show the grey at 0.36.
    const double e0 = 0.36 / y;
    const cloudlayer::FrameLuminance f = cloudlayer::measureFrameLuminance(uniformFrame(grey, e0, 64));
    const double e = cloudlayer::meteredExposure(f.logAverage / e0);
    if (c.day)
    {
      EXPECT_NEAR(y * e, cloudlayer::METERING_KEY, 0.03 * cloudlayer::METERING_KEY) << c.name;
    }
    else
    {
      EXPECT_LT(y, cloudlayer::MIN_METERED_LUMINANCE) << c.name;
      EXPECT_DOUBLE_EQ(e, cloudlayer::METERING_KEY / cloudlayer::MIN_METERED_LUMINANCE) << c.name;
      EXPECT_LT(y * e, c.darkerThan * cloudlayer::METERING_KEY) << c.name;
    }
  }
}

TEST(FrameMetering, RejectsBadInput)
{
  EXPECT_THROW(cloudlayer::meteredExposure(-1.0), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::meteredExposure(std::nan("")), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::meteredExposure(0.1, 0.0), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::meteredExposure(0.1, 0.18, 0.0), cloudlayer::InputError);
  EXPECT_DOUBLE_EQ(cloudlayer::meteredExposure(0.0), cloudlayer::METERING_KEY / cloudlayer::MIN_METERED_LUMINANCE);
}
