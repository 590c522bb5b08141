#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cloudlayer/CloudDrawMode.h"
#include "cloudlayer/Errors.h"

using namespace cloudlayer;

TEST(CloudDrawMode, SwitchesAtTheDistanceWithHysteresis)
{
  const DrawModeRule rule{ 200.0, 50.0 };
  EXPECT_EQ(chooseCloudDrawMode(-10.0, CloudDrawMode::Impostor, rule), CloudDrawMode::Splats);
  EXPECT_EQ(chooseCloudDrawMode(199.0, CloudDrawMode::Impostor, rule), CloudDrawMode::Splats);
  EXPECT_EQ(chooseCloudDrawMode(201.0, CloudDrawMode::Impostor, rule), CloudDrawMode::Impostor);
  EXPECT_EQ(chooseCloudDrawMode(240.0, CloudDrawMode::Splats, rule), CloudDrawMode::Splats);
  EXPECT_EQ(chooseCloudDrawMode(251.0, CloudDrawMode::Splats, rule), CloudDrawMode::Impostor);
  EXPECT_EQ(chooseCloudDrawMode(std::numeric_limits<double>::infinity(), CloudDrawMode::Splats, rule),
    CloudDrawMode::Impostor);
  EXPECT_EQ(chooseCloudDrawMode(std::nan(""), CloudDrawMode::Splats, rule), CloudDrawMode::Splats);
  EXPECT_THROW(chooseCloudDrawMode(0.0, CloudDrawMode::Splats, { -1.0, 0.0 }), InputError);
  EXPECT_THROW(chooseCloudDrawMode(0.0, CloudDrawMode::Splats, { 1.0, std::nan("") }), InputError);
}

TEST(CloudDrawMode, NoFlipFlopForADistanceOscillatingInsideTheBand)
{
  const DrawModeRule rule{ 200.0, 50.0 };
  // Approach to 190 m (switch), then oscillate between 201 and 249 m: stays splats.
  CloudDrawMode mode = CloudDrawMode::Impostor;
  int switches = 0;
  auto step = [&](double d) {
    const CloudDrawMode next = chooseCloudDrawMode(d, mode, rule);
    switches += next != mode;
    mode = next;
  };
  for (double d = 400.0; d >= 190.0; d -= 5.0)
  {
    step(d);
  }
  EXPECT_EQ(mode, CloudDrawMode::Splats);
  EXPECT_EQ(switches, 1);
  for (int i = 0; i < 1000; ++i)
  {
    step(225.0 + 24.0 * std::sin(i * 0.7));
  }
  EXPECT_EQ(switches, 1);
  step(260.0);
  EXPECT_EQ(mode, CloudDrawMode::Impostor);
  for (int i = 0; i < 1000; ++i) // and back in the band from above: stays an impostor
  {
    step(225.0 + 24.0 * std::sin(i * 0.7));
  }
  EXPECT_EQ(switches, 2);
}

TEST(CloudDrawMode, CrossFadeWeightRisesSmoothlyFromZeroToOne)
{
  EXPECT_EQ(crossFadeWeight(-0.1, 0.5), 0.0);
  EXPECT_EQ(crossFadeWeight(0.0, 0.5), 0.0);
  EXPECT_NEAR(crossFadeWeight(0.25, 0.5), 0.5, 1e-12);
  EXPECT_EQ(crossFadeWeight(0.5, 0.5), 1.0);
  EXPECT_EQ(crossFadeWeight(3.0, 0.5), 1.0);
  EXPECT_EQ(crossFadeWeight(0.0, 0.0), 1.0);
  double previous = 0.0;
  for (int i = 1; i <= 50; ++i)
  {
    const double w = crossFadeWeight(i * 0.01, 0.5);
    EXPECT_GE(w, previous);
    EXPECT_LE(w - previous, 0.031); // smoothstep's steepest step: 1.5 * 0.02
    previous = w;
  }
  EXPECT_THROW(crossFadeWeight(0.1, -1.0), InputError);
  EXPECT_EQ(cloudDrawModeName(CloudDrawMode::Splats), "splats");
}
