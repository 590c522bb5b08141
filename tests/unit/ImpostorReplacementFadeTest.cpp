#include <gtest/gtest.h>

#include <cmath>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ImpostorReplacementFade.h"

using namespace cloudlayer;

TEST(ImpostorReplacementFade, WeightsGoFromTheOldToTheNewAndSumToOne)
{
  const double fade = 0.2;
  const auto before = impostorReplacementWeights(-0.01, fade);
  EXPECT_EQ(before.newWeight, 0.0);
  EXPECT_EQ(before.oldWeight, 1.0);
  EXPECT_FALSE(before.finished);
  const auto start = impostorReplacementWeights(0.0, fade);
  EXPECT_EQ(start.newWeight, 0.0);
  EXPECT_FALSE(start.finished);
  const auto mid = impostorReplacementWeights(0.1, fade);
  EXPECT_NEAR(mid.newWeight, 0.5, 1e-12); // the smoothstep's middle
  EXPECT_FALSE(mid.finished);
  double last = -1.0;
  for (int k = 0; k <= 20; ++k)
  {
    const auto w = impostorReplacementWeights(k * 0.01, fade);
    EXPECT_NEAR(w.newWeight + w.oldWeight, 1.0, 1e-12);
    EXPECT_GE(w.newWeight, last); // never back
    last = w.newWeight;
  }
  const auto end = impostorReplacementWeights(0.2, fade);
  EXPECT_EQ(end.newWeight, 1.0);
  EXPECT_EQ(end.oldWeight, 0.0);
  EXPECT_TRUE(end.finished);
  // A smoothstep: the first step after the capture moves the image less than a linear ramp
  // would (1/30 s of 0.2 s: linear 1/6; smoothstep 3/36 - 2/216 = 0.0741).
  EXPECT_NEAR(impostorReplacementWeights(1.0 / 30.0, fade).newWeight, 0.0740741, 1e-6);
}

TEST(ImpostorReplacementFade, NoFadeFinishesAtOnce)
{
  const auto w = impostorReplacementWeights(0.0, 0.0);
  EXPECT_EQ(w.newWeight, 1.0);
  EXPECT_EQ(w.oldWeight, 0.0);
  EXPECT_TRUE(w.finished);
}

TEST(ImpostorReplacementFade, OnlyACloudWithSomethingToDrawWaits)
{
  EXPECT_TRUE(impostorCaptureWaitsForFade(true, true));
  EXPECT_FALSE(impostorCaptureWaitsForFade(true, false));
  EXPECT_FALSE(impostorCaptureWaitsForFade(false, true));
  EXPECT_FALSE(impostorCaptureWaitsForFade(false, false));
}

TEST(ImpostorReplacementFade, BadInputIsRefused)
{
  EXPECT_THROW(impostorReplacementWeights(0.0, -1.0), InputError);
  EXPECT_THROW(impostorReplacementWeights(0.0, std::nan("")), InputError);
  EXPECT_THROW(impostorReplacementWeights(0.0, INFINITY), InputError);
  EXPECT_THROW(impostorReplacementWeights(std::nan(""), 0.2), InputError);
}
