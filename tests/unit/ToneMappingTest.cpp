#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/ToneMapping.h"

using cloudlayer::ToneCurve;
using cloudlayer::toneMap;

TEST(ToneMapping, BlackIsZero)
{
  for (ToneCurve c : { ToneCurve::AcesFit, ToneCurve::Reinhard, ToneCurve::Clamp })
  {
    EXPECT_EQ(toneMap(0.0, c), 0.0);
    EXPECT_EQ(toneMap(-1.0, c), 0.0);
    EXPECT_EQ(toneMap(std::nan(""), c), 0.0);
  }
  EXPECT_EQ(toneMap(glm::dvec3(0.0), 3.0, ToneCurve::AcesFit), glm::dvec3(0.0));
}

TEST(ToneMapping, MonotoneAndBounded)
{
  for (ToneCurve c : { ToneCurve::AcesFit, ToneCurve::Reinhard, ToneCurve::Clamp })
  {
    double previous = 0.0;
    for (double x = 0.0; x <= 50.0; x += 0.001)
    {
      const double y = toneMap(x, c);
      ASSERT_GE(y, previous) << x;
      ASSERT_LE(y, 1.0) << x;
      previous = y;
    }
    EXPECT_EQ(toneMap(1e30, c), 1.0);
  }
}

// White points: Reinhard's Lw maps to 1 exactly and everything below it stays below 1; the
// ACES fit reaches 1 at the root 7.2417 of 0.08 x^2 - 0.56 x - 0.14 (checked by substitution).
TEST(ToneMapping, WhitePoints)
{
  EXPECT_EQ(toneMap(4.0, ToneCurve::Reinhard, 4.0), 1.0);
  EXPECT_LT(toneMap(3.99, ToneCurve::Reinhard, 4.0), 1.0);
  EXPECT_NEAR(toneMap(2.0, ToneCurve::Reinhard, 4.0), 2.0 * (1.0 + 2.0 / 16.0) / 3.0, 1e-15);
  const double w = cloudlayer::acesFitWhite();
  EXPECT_NEAR(0.08 * w * w - 0.56 * w - 0.14, 0.0, 1e-12);
  EXPECT_NEAR(w, 7.2417, 1e-4);
  const double justBelow = w * (1.0 - 1e-9);
  const double formula =
    justBelow * (2.51 * justBelow + 0.03) / (justBelow * (2.43 * justBelow + 0.59) + 0.14);
  EXPECT_NEAR(formula, 1.0, 1e-8);
  EXPECT_EQ(toneMap(w, ToneCurve::AcesFit), 1.0);
  // Narkowicz's fit: mid grey 0.18 maps to 0.267.
  EXPECT_NEAR(toneMap(0.18, ToneCurve::AcesFit), 0.2669, 1e-4);
}

// EV100 15 ("sunny 16"): a white surface under a high sun (direct 0.8 of the sun above the
// atmosphere, sky 0.1) comes out near 1 (0.94); each EV halves the exposure.
TEST(ToneMapping, Exposure)
{
  const double whiteLuminance = (0.8 + 0.1) / std::numbers::pi;
  const double exposed = whiteLuminance * cloudlayer::exposureFromEv100(15.0);
  EXPECT_GT(exposed, 0.7);
  EXPECT_LT(exposed, 1.2);
  EXPECT_NEAR(
    cloudlayer::exposureFromEv100(16.0) / cloudlayer::exposureFromEv100(15.0), 0.5, 1e-15);
  // Auto exposure maps the lit white surface to the key; night is held at the floor.
  const glm::dvec3 direct(0.8);
  const glm::dvec3 sky(0.1);
  const double e = cloudlayer::autoExposure(direct, 1.0, sky, 0.8);
  EXPECT_NEAR(cloudlayer::relativeLuminance(direct + sky) / std::numbers::pi * e, 0.8, 1e-12);
  const double night = cloudlayer::autoExposure(glm::dvec3(1e-9), 1.0, glm::dvec3(1e-9), 0.8, 1e-6);
  EXPECT_NEAR(night, 0.8 / 1e-6, 1e-6);
}
