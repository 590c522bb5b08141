#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/SrgbTransfer.h"

using cloudlayer::srgbDecode;
using cloudlayer::srgbEncode;

// Every 8-bit code survives decode then encode.
TEST(SrgbTransfer, EightBitRoundTrip)
{
  for (int code = 0; code < 256; ++code)
  {
    const double linear = cloudlayer::srgb8ToLinear(static_cast<std::uint8_t>(code));
    EXPECT_EQ(cloudlayer::srgb8(glm::dvec3(linear))[0], code);
  }
}

TEST(SrgbTransfer, ContinuousRoundTripAndMonotone)
{
  double previous = -1.0;
  for (int i = 0; i <= 100000; ++i)
  {
    const double x = i / 100000.0;
    const double v = srgbEncode(x);
    ASSERT_GT(v, previous) << x;
    ASSERT_NEAR(srgbDecode(v), x, 1e-12) << x;
    previous = v;
  }
}

// IEC 61966-2-1 reference points: black 0, white 1 (255); the two pieces meet at 0.0031308
// within 1e-7 (the standard's own rounding of the constants); linear 0.5 encodes to 0.735357;
// 18 % grey is code 118; out-of-range and NaN inputs clamp.
TEST(SrgbTransfer, ReferencePoints)
{
  EXPECT_EQ(srgbEncode(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgbEncode(1.0), 1.0);
  EXPECT_EQ(cloudlayer::srgb8(glm::dvec3(1.0))[1], 255);
  EXPECT_EQ(cloudlayer::srgb8(glm::dvec3(0.0))[2], 0);
  const double knee = 0.0031308;
  EXPECT_NEAR(12.92 * knee, 1.055 * std::pow(knee, 1.0 / 2.4) - 0.055, 1e-7);
  EXPECT_NEAR(srgbEncode(0.5), 0.735357, 1e-6);
  EXPECT_EQ(cloudlayer::srgb8(glm::dvec3(0.18))[0], 118);
  EXPECT_NEAR(srgbDecode(0.04045), 0.04045 / 12.92, 1e-15);
  EXPECT_EQ(srgbEncode(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(srgbEncode(2.0), 1.0);
  EXPECT_EQ(srgbEncode(std::nan("")), 0.0);
}
