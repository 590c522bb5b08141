// When a cloud gets new air (AirRefreshRule.h): the bound |dT| + e |dL| on a pixel's change,
// the tolerance, drift measured against the air last given, bad input.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cloudlayer/AirRefreshRule.h"
#include "cloudlayer/Errors.h"

namespace
{
using namespace cloudlayer;

TEST(AirRefreshRule, BoundIsTransmittanceChangePlusExposedLightChangeInTheWorstChannel)
{
  // Channel g: |0.9 - 0.8| + 2 * |0.05 - 0.02| = 0.1 + 0.06 = 0.16; r: 0.01 + 0; b: 0.
  const double bound = airPixelChangeBound(
    { 0.5f, 0.8f, 0.7f }, { 0.1f, 0.02f, 0.3f }, { 0.51f, 0.9f, 0.7f }, { 0.1f, 0.05f, 0.3f }, 2.0);
  EXPECT_NEAR(bound, 0.16, 1e-6); // float inputs: 1e-6 covers their rounding
}

TEST(AirRefreshRule, SameAirNeedsNoRefresh)
{
  const glm::vec3 t(0.7f), l(0.2f);
  EXPECT_EQ(airPixelChangeBound(t, l, t, l, 5.0), 0.0);
  EXPECT_FALSE(needsAirRefresh(t, l, t, l, 5.0));
}

TEST(AirRefreshRule, RefreshesJustAboveTheToleranceOnly)
{
  const glm::vec3 l(0.0f);
  const float below = float(DEFAULT_AIR_REFRESH_TOLERANCE * 0.9);
  const float above = float(DEFAULT_AIR_REFRESH_TOLERANCE * 1.1);
  EXPECT_FALSE(needsAirRefresh(glm::vec3(0.5f), l, glm::vec3(0.5f + below), l, 1.0));
  EXPECT_TRUE(needsAirRefresh(glm::vec3(0.5f), l, glm::vec3(0.5f + above), l, 1.0));
  // The light's change counts times the exposure: 0.001 of light is 0.004 at exposure 4.
  EXPECT_FALSE(needsAirRefresh(glm::vec3(1.0f), l, glm::vec3(1.0f), glm::vec3(0.001f), 1.0));
  EXPECT_TRUE(needsAirRefresh(glm::vec3(1.0f), l, glm::vec3(1.0f), glm::vec3(0.001f), 4.0));
}

TEST(AirRefreshRule, SlowDriftAgainstTheAppliedAirIsBoundedByTheTolerance)
{
  // A transmittance falling 1e-4 a frame (a camera receding at 80 m/s, 30 fps, from a cloud in
  // 30 km visibility: about that): compared with the air last given, it is refreshed before
  // the drift passes the tolerance, and not every frame.
  glm::vec3 applied(0.9f);
  const glm::vec3 l(0.0f);
  int refreshes = 0;
  double worst = 0.0;
  for (int frame = 1; frame <= 1000; ++frame)
  {
    const glm::vec3 now(0.9f - 1e-4f * float(frame));
    worst = std::max(worst, airPixelChangeBound(applied, l, now, l, 1.0));
    if (needsAirRefresh(applied, l, now, l, 1.0))
    {
      applied = now;
      ++refreshes;
    }
    else
    {
      EXPECT_LE(airPixelChangeBound(applied, l, now, l, 1.0), DEFAULT_AIR_REFRESH_TOLERANCE);
    }
  }
  // 0.1 of total drift in steps of just over 1/510: about 51 refreshes (+-2 for float steps).
  EXPECT_NEAR(refreshes, 0.1 / DEFAULT_AIR_REFRESH_TOLERANCE, 2.0);
  // Never more than the tolerance plus one frame's step away.
  EXPECT_LE(worst, DEFAULT_AIR_REFRESH_TOLERANCE + 1.1e-4);
}

TEST(AirRefreshRule, NonFiniteAirRefreshesBadExposureOrToleranceThrows)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(
    needsAirRefresh(glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(nan), glm::vec3(0.0f), 1.0));
  EXPECT_THROW(
    needsAirRefresh(glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(0.0f), -1.0),
    InputError);
  EXPECT_THROW(airPixelChangeBound(glm::vec3(1.0f),
                 glm::vec3(0.0f),
                 glm::vec3(1.0f),
                 glm::vec3(0.0f),
                 std::numeric_limits<double>::infinity()),
    InputError);
  EXPECT_THROW(
    needsAirRefresh(
      glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(0.0f), 1.0, std::nan("")),
    InputError);
}

} // namespace
