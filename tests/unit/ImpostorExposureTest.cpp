#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ImpostorExposure.h"

using namespace cloudlayer;

TEST(ImpostorExposure, ScalesByTheRatioOfExposures)
{
  ASSERT_TRUE(impostorExposureScale(2.0, 3.0).has_value());
  EXPECT_DOUBLE_EQ(*impostorExposureScale(2.0, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(*impostorExposureScale(4.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(*impostorExposureScale(0.7, 0.7), 1.0);
  // Exposure 0: black RGB (alpha kept) from any capture.
  EXPECT_DOUBLE_EQ(*impostorExposureScale(0.7, 0.0), 0.0);
  // The captured colours are c * e0; scaled they are c * e1 (what a capture at e1 holds).
  const double c = 0.37, e0 = 1.3, e1 = 2.9;
  EXPECT_NEAR(c * e0 * *impostorExposureScale(e0, e1), c * e1, 1e-15);
}

TEST(ImpostorExposure, ACaptureAtExposureZeroCannotBeScaled)
{
  EXPECT_FALSE(impostorExposureScale(0.0, 1.0).has_value());
  ASSERT_TRUE(impostorExposureScale(0.0, 0.0).has_value());
  EXPECT_DOUBLE_EQ(*impostorExposureScale(0.0, 0.0), 1.0);
}

TEST(ImpostorExposure, RejectsNegativeOrNonFiniteExposures)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)impostorExposureScale(-1.0, 1.0), InputError);
  EXPECT_THROW((void)impostorExposureScale(1.0, -0.5), InputError);
  EXPECT_THROW((void)impostorExposureScale(nan, 1.0), InputError);
  EXPECT_THROW((void)impostorExposureScale(1.0, inf), InputError);
}
