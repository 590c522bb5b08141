// Unit tests of cloudlayer/SoftDepth.h: the fade weight (1) against the distance to the scene,
// the hard edge of D = 0, the settings' range, and the weight from depth-buffer values.
#include "cloudlayer/SoftDepth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cloudlayer/DepthPartitions.h"
#include "cloudlayer/Errors.h"

using namespace cloudlayer;

TEST(SoftDepth, LinearRampOverTheFadeDistance)
{
  const SoftDepthSettings s{ 200.0 };
  EXPECT_DOUBLE_EQ(softDepthWeight(5000.0, 5000.0, s), 0.0);  // touching the surface
  EXPECT_DOUBLE_EQ(softDepthWeight(5000.0, 4950.0, s), 0.25); // 50 m in front
  EXPECT_DOUBLE_EQ(softDepthWeight(5000.0, 4900.0, s), 0.5);
  EXPECT_DOUBLE_EQ(softDepthWeight(5000.0, 4800.0, s), 1.0);  // D in front
  EXPECT_DOUBLE_EQ(softDepthWeight(5000.0, 1000.0, s), 1.0);  // far in front
  EXPECT_DOUBLE_EQ(softDepthWeight(5000.0, 5100.0, s), 0.0);  // behind
  // Monotonic in the gap, never outside [0, 1].
  double last = -1.0;
  for (double gap = -300.0; gap <= 300.0; gap += 7.0)
  {
    const double w = softDepthWeight(1.0e4, 1.0e4 - gap, s);
    EXPECT_GE(w, last);
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 1.0);
    last = w;
  }
}

TEST(SoftDepth, ZeroDistanceIsTheHardEdge)
{
  const SoftDepthSettings off{ 0.0 };
  EXPECT_EQ(softDepthWeight(100.0, 99.999, off), 1.0);
  EXPECT_EQ(softDepthWeight(100.0, 100.0, off), 1.0);
  EXPECT_EQ(softDepthWeight(100.0, 100.001, off), 0.0);
}

TEST(SoftDepth, DefaultAndRange)
{
  EXPECT_EQ(SoftDepthSettings{}.fadeDistanceM, DEFAULT_SOFT_DEPTH_DISTANCE_M);
  EXPECT_NO_THROW(validateSoftDepthSettings(SoftDepthSettings{}));
  EXPECT_NO_THROW(validateSoftDepthSettings({ 0.0 }));
  EXPECT_NO_THROW(validateSoftDepthSettings({ MAX_SOFT_DEPTH_DISTANCE_M }));
  for (const double bad : { -1.0, MAX_SOFT_DEPTH_DISTANCE_M * 1.01,
         std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    try
    {
      validateSoftDepthSettings({ bad });
      ADD_FAILURE() << "accepted " << bad;
    }
    catch (const InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find("fadeDistanceM: expected"), std::string::npos)
        << e.what();
    }
  }
}

// The shaders linearise 24-bit depth values (DepthPartitions.h): with partitions a cloud 50 m in
// front of terrain at 100 km gets about the weight of the exact depths (one step, 1.3 m, is
// 0.7 % of D = 200 m); with the single range [1 m, 200 km] the same pair falls in one step.
TEST(SoftDepth, WeightFromDepthBufferValues)
{
  const SoftDepthSettings s{ 200.0 };
  const auto fromBuffer = [&](double scene, double fragment, double n, double f) {
    const double steps = std::ldexp(1.0, 24) - 1.0;
    const double ws = double(quantizedDepth(scene, n, f)) / steps;
    const double wf = double(quantizedDepth(fragment, n, f)) / steps;
    return softDepthWeight(depthFromWindow(ws, n, f), depthFromWindow(wf, n, f), s);
  };
  const double exact = softDepthWeight(100000.0, 99950.0, s);
  const double step = depthResolutionM(100000.0, 447.2, 200000.0);
  EXPECT_NEAR(fromBuffer(100000.0, 99950.0, 447.2, 200000.0), exact, 2.0 * step / 200.0);
  // One range: the two depths share one step or two adjacent ones (596 m): 0 or 1, not 0.25.
  const double coarse = fromBuffer(100000.0, 99950.0, 1.0, 200000.0);
  EXPECT_TRUE(coarse == 0.0 || coarse == 1.0) << coarse;
}
