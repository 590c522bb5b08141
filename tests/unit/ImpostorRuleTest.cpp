#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ImpostorRule.h"

using namespace cloudlayer;

namespace
{
const glm::dvec3 CENTRE{ 0.0, 5000.0, 1500.0 };
constexpr double RADIUS = 400.0;
const glm::dvec3 EYE{ 0.0, 0.0, 1500.0 };
} // namespace

TEST(ImpostorRule, ErrorIsZeroAtTheCaptureEyeAndGrowsWithTheMove)
{
  const ImpostorCapture c = makeImpostorCapture(EYE, CENTRE, RADIUS, 128, 0);
  EXPECT_NEAR(glm::length(c.nearPoint - CENTRE), RADIUS, 1e-9);
  EXPECT_LT(glm::length(c.nearPoint - EYE), glm::length(c.farPoint - EYE));
  EXPECT_NEAR(impostorAngularErrorDeg(c, EYE), 0.0, 1e-12);
  // Along the capture line the two points stay on one ray: no error.
  EXPECT_NEAR(impostorAngularErrorDeg(c, EYE + glm::dvec3(0.0, 1000.0, 0.0)), 0.0, 1e-9);
  double previous = 0.0;
  for (double move : { 1.0, 5.0, 20.0, 80.0, 300.0 })
  {
    const double e = impostorAngularErrorDeg(c, EYE + glm::dvec3(move, 0.0, 0.0));
    EXPECT_GT(e, previous) << move;
    previous = e;
  }
  // Small moves: the angle subtended by the near/far separation, move * (1/dn - 1/df) radians.
  const double move = 10.0;
  const double dn = 5000.0 - RADIUS, df = 5000.0 + RADIUS;
  const double expected = move * (1.0 / dn - 1.0 / df) * 180.0 / 3.14159265358979323846;
  EXPECT_NEAR(impostorAngularErrorDeg(c, EYE + glm::dvec3(0.0, 0.0, move)), expected, expected * 1e-3);
  EXPECT_DOUBLE_EQ(impostorAngularErrorDeg(c, c.nearPoint), 180.0);
}

TEST(ImpostorRule, CaptureRefusesBadInput)
{
  EXPECT_THROW(makeImpostorCapture(EYE, CENTRE, 0.0, 128, 0), InputError);
  EXPECT_THROW(makeImpostorCapture(EYE, CENTRE, RADIUS, 0, 0), InputError);
  EXPECT_THROW(makeImpostorCapture(glm::dvec3(std::nan("")), CENTRE, RADIUS, 16, 0), InputError);
}

TEST(ImpostorRule, ResolutionIsTheProjectedDiameterRoundedUpToAPowerOfTwo)
{
  // (2R/d)(H/2)/tan(fovy/2) with R 400, d 5000, H 720, fovy 60: 99.77 px -> 128.
  const double projected = (2.0 * 400.0 / 5000.0) * 360.0 / std::tan(30.0 * 3.14159265358979323846 / 180.0);
  ASSERT_GT(projected, 64.0);
  ASSERT_LT(projected, 128.0);
  EXPECT_EQ(requiredImpostorResolution(400.0, 5000.0, 720, 60.0, 16, 512), 128);
  // Twice as near: twice the size.
  EXPECT_EQ(requiredImpostorResolution(400.0, 2500.0, 720, 60.0, 16, 512), 256);
  // Clamped at both ends, and max inside the sphere.
  EXPECT_EQ(requiredImpostorResolution(400.0, 1.0e6, 720, 60.0, 16, 512), 16);
  EXPECT_EQ(requiredImpostorResolution(400.0, 450.0, 720, 60.0, 16, 512), 512);
  EXPECT_EQ(requiredImpostorResolution(400.0, 100.0, 720, 60.0, 16, 512), 512);
  // Never below the projected size (unless clamped), never twice above it.
  for (double d = 500.0; d < 200000.0; d *= 1.37)
  {
    const int r = requiredImpostorResolution(400.0, d, 720, 60.0, 4, 4096);
    const double p = (800.0 / d) * 360.0 / std::tan(30.0 * 3.14159265358979323846 / 180.0);
    EXPECT_EQ(r & (r - 1), 0);
    if (p >= 4.0 && p <= 4096.0)
    {
      EXPECT_GE(r, p);
      EXPECT_LT(r, 2.0 * p);
    }
  }
  EXPECT_EQ(nextPowerOfTwo(1.0), 1);
  EXPECT_EQ(nextPowerOfTwo(64.0), 64);
  EXPECT_EQ(nextPowerOfTwo(64.01), 128);
  EXPECT_THROW(requiredImpostorResolution(400.0, 5000.0, 720, 60.0, 24, 512), InputError);
  EXPECT_THROW(requiredImpostorResolution(400.0, 5000.0, 720, 60.0, 512, 256), InputError);
  EXPECT_THROW(requiredImpostorResolution(400.0, 5000.0, 0, 60.0, 16, 512), InputError);
  EXPECT_THROW(requiredImpostorResolution(400.0, 5000.0, 720, 180.0, 16, 512), InputError);
  EXPECT_THROW(requiredImpostorResolution(-1.0, 5000.0, 720, 60.0, 16, 512), InputError);
}

TEST(ImpostorRule, DecisionNamesTheReason)
{
  const ImpostorDecision none = decideImpostor(std::nullopt, EYE, 128, 0);
  EXPECT_TRUE(none.regenerate);
  EXPECT_EQ(none.reason, ImpostorReason::NoCapture);
  EXPECT_TRUE(std::isinf(none.urgency));

  const ImpostorCapture c = makeImpostorCapture(EYE, CENTRE, RADIUS, 128, 3);
  const ImpostorDecision kept = decideImpostor(c, EYE, 128, 3);
  EXPECT_FALSE(kept.regenerate);
  EXPECT_EQ(kept.reason, ImpostorReason::Valid);
  EXPECT_EQ(kept.urgency, 0.0);
  // A lower resolution is no reason.
  EXPECT_FALSE(decideImpostor(c, EYE, 64, 3).regenerate);

  const ImpostorDecision shading = decideImpostor(c, EYE, 128, 4);
  EXPECT_TRUE(shading.regenerate);
  EXPECT_EQ(shading.reason, ImpostorReason::ShadingChanged);
  EXPECT_GE(shading.urgency, 1.0);

  const ImpostorDecision rose = decideImpostor(c, EYE, 256, 3);
  EXPECT_EQ(rose.reason, ImpostorReason::ResolutionRose);
  EXPECT_DOUBLE_EQ(rose.urgency, 2.0);

  // The tolerance: the move giving just below / above 0.125 degrees.
  const double dn = 5000.0 - RADIUS, df = 5000.0 + RADIUS;
  const double perMetre = (1.0 / dn - 1.0 / df) * 180.0 / 3.14159265358979323846;
  const double limit = DEFAULT_IMPOSTOR_TOLERANCE_DEG / perMetre;
  const ImpostorDecision below = decideImpostor(c, EYE + glm::dvec3(0.99 * limit, 0, 0), 128, 3);
  EXPECT_FALSE(below.regenerate);
  EXPECT_NEAR(below.angularErrorDeg, 0.99 * DEFAULT_IMPOSTOR_TOLERANCE_DEG, 0.01 * DEFAULT_IMPOSTOR_TOLERANCE_DEG);
  const ImpostorDecision above = decideImpostor(c, EYE + glm::dvec3(1.02 * limit, 0, 0), 128, 3);
  EXPECT_TRUE(above.regenerate);
  EXPECT_EQ(above.reason, ImpostorReason::AngularError);
  EXPECT_GT(above.urgency, 1.0);
  // A looser tolerance keeps it.
  EXPECT_FALSE(decideImpostor(c, EYE + glm::dvec3(1.02 * limit, 0, 0), 128, 3, 0.5).regenerate);
  EXPECT_THROW(decideImpostor(c, EYE, 128, 3, 0.0), InputError);
  EXPECT_THROW(decideImpostor(c, EYE, 128, 3, std::numeric_limits<double>::infinity()), InputError);
  EXPECT_EQ(impostorReasonName(ImpostorReason::AngularError), "angular_error");
}

TEST(ImpostorRule, ParallaxErrorSeesAMoveAlongTheLineOfSight)
{
  const ImpostorCapture c = makeImpostorCapture(EYE, CENTRE, RADIUS, 128, 0);
  EXPECT_NEAR(impostorParallaxErrorDeg(c, EYE), 0.0, 1e-9);
  const glm::dvec3 forward = glm::normalize(CENTRE - EYE);
  // Straight at the cloud: the near/far angle stays 0, the parallax error grows.
  double previous = 0.0;
  for (double move : { 10.0, 50.0, 200.0, 1000.0, 3000.0 })
  {
    const glm::dvec3 e = EYE + forward * move;
    EXPECT_NEAR(impostorAngularErrorDeg(c, e), 0.0, 1e-9);
    const double p = impostorParallaxErrorDeg(c, e);
    EXPECT_GT(p, previous) << move;
    previous = p;
  }
  // Sideways it grows too, and stays below the near/far angle (which then decides).
  for (double move : { 1.0, 10.0, 100.0 })
  {
    const glm::dvec3 e = EYE + glm::dvec3(move, 0.0, 0.0);
    EXPECT_GT(impostorParallaxErrorDeg(c, e), 0.0);
    EXPECT_LT(impostorParallaxErrorDeg(c, e), impostorAngularErrorDeg(c, e));
  }
  // The decision regenerates on a long enough move along the line of sight.
  EXPECT_FALSE(decideImpostor(c, EYE + forward * 1.0, 128, 0).regenerate);
  const ImpostorDecision far = decideImpostor(c, EYE + forward * 3000.0, 256, 0);
  EXPECT_TRUE(far.regenerate);
  EXPECT_EQ(far.reason, ImpostorReason::ResolutionRose); // 2.6x nearer: 256 texels needed
  const ImpostorDecision sameRes = decideImpostor(c, EYE + forward * 3000.0, 64, 0);
  EXPECT_EQ(sameRes.reason, ImpostorReason::AngularError);
  EXPECT_EQ(impostorParallaxErrorDeg(c, CENTRE), 180.0);
}
