// Unit tests of cloudlayer/FreeFlightCamera.h: the camera `sim_demo view` flies, moved from held
// keys and mouse drags. Tolerances: the motion is a few double operations a step, exact to about
// 1e-15 relative; 1e-9 (metres, unit vectors, degrees) leaves room for the thousands of steps the
// long tests take, and is still far below anything a user could see.
#include "cloudlayer/FreeFlightCamera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace
{

using cloudlayer::FreeFlightInput;
using cloudlayer::FreeFlightSettings;
using cloudlayer::FreeFlightState;

constexpr double TOL = 1e-9;
constexpr double PI = 3.14159265358979323846;

void expectVec(const glm::dvec3& a, const glm::dvec3& b, double tol = TOL)
{
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / PI;
}

FreeFlightState fly(FreeFlightState s, const FreeFlightInput& in, double seconds, int steps,
  const FreeFlightSettings& settings = {})
{
  for (int i = 0; i < steps; ++i)
  {
    s = cloudlayer::stepFreeFlight(s, in, seconds / steps, settings);
  }
  return s;
}

TEST(FreeFlightCamera, DefaultLooksNorthLevel)
{
  const FreeFlightState s;
  expectVec(cloudlayer::freeFlightForward(s), { 0.0, 1.0, 0.0 }, 1e-15);
  expectVec(cloudlayer::freeFlightRight(s), { 1.0, 0.0, 0.0 }, 1e-15);
  expectVec(cloudlayer::freeFlightUp(s), { 0.0, 0.0, 1.0 }, 1e-15);
  const auto a = cloudlayer::freeFlightAttitude(s);
  EXPECT_NEAR(a.headingDeg, 0.0, TOL);
  EXPECT_NEAR(a.pitchDeg, 0.0, TOL);
  EXPECT_NEAR(a.rollDeg, 0.0, TOL);
}

TEST(FreeFlightCamera, FromPoseKeepsForwardAndTheUpAcrossIt)
{
  // Up not across forward: its part across forward is the camera's up.
  const FreeFlightState s =
    cloudlayer::freeFlightFromPose({ 10.0, 20.0, 300.0 }, { 3.0, 4.0, 0.0 }, { 0.3, 0.4, 2.0 }, 80.0);
  expectVec(s.positionM, { 10.0, 20.0, 300.0 }, 0.0);
  expectVec(cloudlayer::freeFlightForward(s), { 0.6, 0.8, 0.0 });
  expectVec(cloudlayer::freeFlightUp(s), { 0.0, 0.0, 1.0 }, 1e-12);
  EXPECT_EQ(s.speedMps, 80.0);
  // Right-handed: right = forward x up.
  expectVec(cloudlayer::freeFlightRight(s), glm::cross(glm::dvec3(0.6, 0.8, 0.0), glm::dvec3(0, 0, 1)));
  const auto a = cloudlayer::freeFlightAttitude(s);
  EXPECT_NEAR(a.headingDeg, std::atan2(0.6, 0.8) * 180.0 / PI, TOL);

  // Straight up is a pose like any other.
  const FreeFlightState up = cloudlayer::freeFlightFromPose({}, { 0, 0, 1 }, { 0, -1, 0 });
  expectVec(cloudlayer::freeFlightForward(up), { 0, 0, 1 });
  expectVec(cloudlayer::freeFlightUp(up), { 0, -1, 0 });
}

TEST(FreeFlightCamera, FromPoseRejectsDegeneratePoses)
{
  EXPECT_THROW(cloudlayer::freeFlightFromPose({}, { 0, 0, 0 }, { 0, 0, 1 }), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::freeFlightFromPose({}, { 0, 0, 2 }, { 0, 0, 1 }), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::freeFlightFromPose({ NAN, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }),
    cloudlayer::InputError);
}

TEST(FreeFlightCamera, ThrustAndClimbMoveAtTheirSpeeds)
{
  FreeFlightState s = cloudlayer::freeFlightFromPose({ 0, 0, 500 }, { 1, 0, 0 }, { 0, 0, 1 }, 60.0);
  FreeFlightInput w;
  w.thrust = 1.0;
  expectVec(fly(s, w, 1.0, 30).positionM, { 60.0, 0.0, 500.0 });
  w.fast = true; // 5x
  expectVec(fly(s, w, 1.0, 30).positionM, { 300.0, 0.0, 500.0 });
  FreeFlightInput back;
  back.thrust = -1.0;
  expectVec(fly(s, back, 2.0, 60).positionM, { -120.0, 0.0, 500.0 });
  FreeFlightInput climb;
  climb.climb = 1.0;
  expectVec(fly(s, climb, 1.0, 10).positionM, { 0.0, 0.0, 520.0 });
  // Axis values beyond [-1, 1] are clamped: no faster than full deflection.
  FreeFlightInput hard;
  hard.thrust = 7.0;
  expectVec(fly(s, hard, 1.0, 1).positionM, { 60.0, 0.0, 500.0 });
}

TEST(FreeFlightCamera, StaysAboveTheGround)
{
  FreeFlightState s = cloudlayer::freeFlightFromPose({ 0, 0, 10 }, { 0, 1, -1 }, { 0, 0, 1 }, 60.0);
  FreeFlightInput dive;
  dive.thrust = 1.0;
  dive.climb = -1.0;
  const FreeFlightState after = fly(s, dive, 5.0, 50);
  EXPECT_NEAR(after.positionM.z, FreeFlightSettings{}.minHeightM, 1e-12);
  EXPECT_GT(after.positionM.y, 100.0); // still flies on along the ground
}

TEST(FreeFlightCamera, RudderElevatorAileronsTurnAtTheirRates)
{
  const FreeFlightState level;
  FreeFlightInput d;
  d.yaw = 1.0;
  auto a = cloudlayer::freeFlightAttitude(fly(level, d, 1.0, 30));
  EXPECT_NEAR(a.headingDeg, 30.0, TOL);
  EXPECT_NEAR(a.pitchDeg, 0.0, TOL);
  EXPECT_NEAR(a.rollDeg, 0.0, TOL);
  d.yaw = -1.0;
  EXPECT_NEAR(cloudlayer::freeFlightAttitude(fly(level, d, 1.0, 30)).headingDeg, 330.0, TOL);
  FreeFlightInput up;
  up.pitch = 1.0;
  a = cloudlayer::freeFlightAttitude(fly(level, up, 1.0, 30));
  EXPECT_NEAR(a.pitchDeg, 30.0, TOL);
  EXPECT_NEAR(a.headingDeg, 0.0, TOL);
  FreeFlightInput right;
  right.roll = 1.0;
  a = cloudlayer::freeFlightAttitude(fly(level, right, 1.0, 30));
  EXPECT_NEAR(a.rollDeg, 60.0, TOL);
  EXPECT_NEAR(a.pitchDeg, 0.0, TOL);
  // Turn rates do not scale with shift.
  right.fast = true;
  EXPECT_NEAR(cloudlayer::freeFlightAttitude(fly(level, right, 1.0, 30)).rollDeg, 60.0, TOL);
}

TEST(FreeFlightCamera, PitchingThroughTheVerticalDoesNotFlip)
{
  // Pull up for 6 s at 30 deg/s, 30 steps a second: a half loop. Every step turns the view by
  // exactly 1 degree, the up vector too, at the vertical as anywhere else.
  FreeFlightState s;
  FreeFlightInput pull;
  pull.pitch = 1.0;
  glm::dvec3 forward = cloudlayer::freeFlightForward(s);
  glm::dvec3 up = cloudlayer::freeFlightUp(s);
  for (int i = 1; i <= 180; ++i)
  {
    s = cloudlayer::stepFreeFlight(s, pull, 1.0 / 30.0);
    const glm::dvec3 f = cloudlayer::freeFlightForward(s);
    const glm::dvec3 u = cloudlayer::freeFlightUp(s);
    ASSERT_NEAR(angleDeg(forward, f), 1.0, TOL) << "step " << i;
    ASSERT_NEAR(angleDeg(up, u), 1.0, TOL) << "step " << i;
    ASSERT_NEAR(glm::dot(f, u), 0.0, TOL);
    ASSERT_NEAR(f.x, 0.0, TOL); // stays in the north-up plane
    forward = f;
    up = u;
    if (i == 90)
    {
      expectVec(f, { 0.0, 0.0, 1.0 });  // straight up
      expectVec(u, { 0.0, -1.0, 0.0 }); // the camera's top points back, south
      const auto a = cloudlayer::freeFlightAttitude(s);
      EXPECT_NEAR(a.pitchDeg, 90.0, TOL);
      EXPECT_NEAR(a.headingDeg, 0.0, TOL); // the heading it had before
    }
  }
  // Over the top: inverted, heading south.
  expectVec(forward, { 0.0, -1.0, 0.0 });
  expectVec(up, { 0.0, 0.0, -1.0 });
  const auto a = cloudlayer::freeFlightAttitude(s);
  EXPECT_NEAR(a.headingDeg, 180.0, TOL);
  EXPECT_NEAR(std::abs(a.rollDeg), 180.0, TOL);
}

TEST(FreeFlightCamera, MouseLookTurnsAboutTheVerticalAndTheRightAxis)
{
  const FreeFlightSettings settings; // 0.2 degrees a pixel
  FreeFlightState s = cloudlayer::mouseLookFreeFlight(FreeFlightState{}, 150.0, 0.0, settings);
  auto a = cloudlayer::freeFlightAttitude(s);
  EXPECT_NEAR(a.headingDeg, 30.0, TOL); // drag right: turn right
  s = cloudlayer::mouseLookFreeFlight(s, 0.0, 100.0, settings);
  a = cloudlayer::freeFlightAttitude(s);
  EXPECT_NEAR(a.pitchDeg, 20.0, TOL); // drag up: look up
  EXPECT_NEAR(a.headingDeg, 30.0, TOL);
  // Sideways drags while looking up keep the horizon level (yaw about the world vertical).
  for (int i = 0; i < 100; ++i)
  {
    s = cloudlayer::mouseLookFreeFlight(s, 37.0, 0.0, settings);
  }
  a = cloudlayer::freeFlightAttitude(s);
  EXPECT_NEAR(a.rollDeg, 0.0, TOL);
  EXPECT_NEAR(a.pitchDeg, 20.0, TOL);
  EXPECT_NEAR(a.headingDeg, std::fmod(30.0 + 100 * 37.0 * 0.2, 360.0), TOL);
}

TEST(FreeFlightCamera, MouseLookUpPastTheZenithIsContinuous)
{
  FreeFlightState s;
  glm::dvec3 forward = cloudlayer::freeFlightForward(s);
  for (int i = 1; i <= 600; ++i) // 5 pixels (1 degree) a step, 120 degrees up
  {
    s = cloudlayer::mouseLookFreeFlight(s, 0.0, 5.0);
    const glm::dvec3 f = cloudlayer::freeFlightForward(s);
    ASSERT_NEAR(angleDeg(forward, f), 1.0, TOL) << "step " << i;
    forward = f;
    if (i == 90)
    {
      expectVec(f, { 0.0, 0.0, 1.0 });
    }
  }
}

TEST(FreeFlightCamera, OrientationStaysUnitOverManySteps)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> axis(-1.0, 1.0);
  FreeFlightState s;
  for (int i = 0; i < 20000; ++i)
  {
    FreeFlightInput in;
    in.yaw = axis(rng);
    in.pitch = axis(rng);
    in.roll = axis(rng);
    s = cloudlayer::stepFreeFlight(s, in, 1.0 / 60.0);
    if (i % 7 == 0)
    {
      s = cloudlayer::mouseLookFreeFlight(s, 40.0 * axis(rng), 40.0 * axis(rng));
    }
  }
  EXPECT_NEAR(glm::length(s.orientation), 1.0, 1e-12);
  const glm::dvec3 f = cloudlayer::freeFlightForward(s);
  const glm::dvec3 u = cloudlayer::freeFlightUp(s);
  const glm::dvec3 r = cloudlayer::freeFlightRight(s);
  EXPECT_NEAR(glm::dot(f, u), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(f, r), 0.0, 1e-12);
  expectVec(glm::cross(f, u), r, 1e-12);
}

TEST(FreeFlightCamera, LevelKeepsTheHeading)
{
  FreeFlightState s;
  FreeFlightInput in;
  in.yaw = 1.0;
  s = fly(s, in, 1.5, 10); // heading 45
  in = {};
  in.pitch = 1.0;
  in.roll = 1.0;
  s = fly(s, in, 0.5, 10);
  s.positionM = { 1, 2, 3 };
  const FreeFlightState levelled = cloudlayer::levelFreeFlight(s);
  const auto before = cloudlayer::freeFlightAttitude(s);
  const auto a = cloudlayer::freeFlightAttitude(levelled);
  EXPECT_NEAR(a.headingDeg, before.headingDeg, TOL);
  EXPECT_NEAR(a.pitchDeg, 0.0, TOL);
  EXPECT_NEAR(a.rollDeg, 0.0, TOL);
  expectVec(levelled.positionM, { 1, 2, 3 }, 0.0);
  // Straight up after pulling up from a heading of east: level again heading east.
  FreeFlightState east = cloudlayer::freeFlightFromPose({}, { 1, 0, 0 }, { 0, 0, 1 });
  FreeFlightInput pull;
  pull.pitch = 1.0;
  east = fly(east, pull, 3.0, 90);
  ASSERT_NEAR(cloudlayer::freeFlightForward(east).z, 1.0, TOL);
  expectVec(cloudlayer::freeFlightForward(cloudlayer::levelFreeFlight(east)), { 1, 0, 0 });
}

TEST(FreeFlightCamera, SpeedScalesWithinItsRange)
{
  FreeFlightState s;
  EXPECT_EQ(cloudlayer::scaleFreeFlightSpeed(s, 2.0).speedMps, 120.0);
  EXPECT_EQ(cloudlayer::scaleFreeFlightSpeed(s, 1000.0).speedMps, 2000.0);
  EXPECT_EQ(cloudlayer::scaleFreeFlightSpeed(s, 1e-6).speedMps, 1.0);
  EXPECT_THROW(cloudlayer::scaleFreeFlightSpeed(s, 0.0), cloudlayer::InputError);
}

TEST(FreeFlightCamera, RejectsBadStepsAndSettings)
{
  const FreeFlightState s;
  EXPECT_THROW(cloudlayer::stepFreeFlight(s, {}, NAN), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::stepFreeFlight(s, {}, -0.1), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::mouseLookFreeFlight(s, INFINITY, 0.0), cloudlayer::InputError);
  FreeFlightSettings bad;
  bad.rollRateDegPerS = 0.0;
  try
  {
    cloudlayer::stepFreeFlight(s, {}, 0.1, bad);
    FAIL() << "expected InputError";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_STREQ(e.what(), "error: free flight: rollRateDegPerS: expected a finite number > 0, found 0");
  }
  // dt 0: nothing moves.
  FreeFlightInput all;
  all.thrust = all.climb = all.yaw = all.pitch = all.roll = 1.0;
  const FreeFlightState same = cloudlayer::stepFreeFlight(s, all, 0.0);
  expectVec(same.positionM, s.positionM, 0.0);
  EXPECT_EQ(same.orientation, s.orientation);
}

} // namespace
