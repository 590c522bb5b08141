// Linear radiance to the 8-bit frame: exposure, clamp, round to nearest.
#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/FrameExposure.h"

using namespace cloudlayer;

TEST(FrameExposure, TableOfValues)
{
  struct Case
  {
    double value, exposure;
    int expected;
  };
  const Case cases[] = {
    { 0.0, 1.0, 0 },
    { 1.0, 1.0, 255 },
    { 0.5, 1.0, 128 },          // 127.5 rounds up
    { 0.5 / 255.0, 1.0, 1 },    // half a level rounds up
    { 0.49 / 255.0, 1.0, 0 },
    { 0.01, 40.0, 102 },        // 0.4 * 255 = 102
    { 2.0, 1.0, 255 },          // clamped
    { -0.3, 1.0, 0 },
    { 0.2, 0.0, 0 },
    { NAN, 1.0, 0 },
    { INFINITY, 1.0, 255 },
  };
  for (const Case& c : cases)
  {
    EXPECT_EQ(int(exposeTo8Bit(c.value, c.exposure)), c.expected) << c.value << " x " << c.exposure;
  }
}

TEST(FrameExposure, ImageKeepsLayout)
{
  LinearImage image;
  image.width = 2;
  image.height = 1;
  image.rgb = { 0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f };
  const auto out = exposeTo8Bit(image, 2.0);
  const std::vector<std::uint8_t> expected{ 0, 51, 102, 153, 204, 255 };
  EXPECT_EQ(out, expected);
}
