// The re-shade rule (ReshadeRule.h; issue #8 part 2: "a sun that moves a hair each frame: no
// re-shade storm, no drift"), over a simulated day.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ReshadeRule.h"

namespace
{
using namespace cloudlayer;
constexpr double DEG = M_PI / 180.0;

// The sun's local east-north-up direction at hour angle h for declination d and latitude phi
// (all radians): the diurnal circle, computed from h directly so that the simulation itself
// accumulates nothing.
glm::dvec3 sunEnu(double h, double d, double phi)
{
  return { -std::cos(d) * std::sin(h),
    std::sin(d) * std::cos(phi) - std::cos(d) * std::cos(h) * std::sin(phi),
    std::sin(d) * std::sin(phi) + std::cos(d) * std::cos(h) * std::cos(phi) };
}

struct DayRun
{
  std::vector<long> reshadeFrames;
  double maxErrorDeg = 0.0; // largest angle between the shaded sun and the sun, after deciding
};

// One day at `hz` frames per second: the caller's loop as ReshadeRule.h describes it (the
// reference is replaced only on a re-shade).
DayRun simulateDay(double hz, double thresholdDeg, double declinationDeg, double latitudeDeg)
{
  const long frames = long(86400.0 * hz);
  const double dh = 2.0 * M_PI / (86400.0 * hz); // hour angle per frame
  DayRun run;
  glm::dvec3 shaded = sunEnu(0.0, declinationDeg * DEG, latitudeDeg * DEG);
  for (long i = 1; i <= frames; ++i)
  {
    const glm::dvec3 sun = sunEnu(double(i) * dh, declinationDeg * DEG, latitudeDeg * DEG);
    if (needsReshade(shaded, sun, thresholdDeg))
    {
      shaded = sun;
      run.reshadeFrames.push_back(i);
    }
    run.maxErrorDeg = std::max(run.maxErrorDeg, angleBetweenDeg(shaded, sun));
  }
  return run;
}
} // namespace

// The angle is accurate down to tiny angles and independent of the vectors' lengths: a rotation
// by a about z is measured as a within 1e-9 relative (acos of the dot product would give 0 below
// 1e-6 degrees); lengths 1e300 and 1e-300 neither overflow nor underflow.
TEST(ReshadeRule, AngleAccurateForTinyAnglesAndAnyLength)
{
  for (double a : { 1e-9, 1e-7, 1e-4, 0.5, 45.0, 90.0, 179.9999 })
  {
    const glm::dvec3 b(std::cos(a * DEG), std::sin(a * DEG), 0.0);
    EXPECT_NEAR(angleBetweenDeg({ 1.0, 0.0, 0.0 }, b), a, 1e-9 * a) << a;
  }
  EXPECT_EQ(angleBetweenDeg({ 0.0, 0.0, 1.0 }, { 0.0, 0.0, 1.0 }), 0.0);
  EXPECT_NEAR(angleBetweenDeg({ 1e300, 0.0, 0.0 }, { 0.0, 1e-300, 0.0 }), 90.0, 1e-12);
  EXPECT_NEAR(angleBetweenDeg({ 0.0, 0.0, 5.0 }, { 0.0, 0.0, -1e-3 }), 180.0, 1e-12);
}

// Exactly at the threshold re-shades; below it does not; the same direction never does.
TEST(ReshadeRule, FiresAtTheThresholdAgainstTheLastShadedSun)
{
  const glm::dvec3 up(0.0, 0.0, 1.0);
  EXPECT_FALSE(needsReshade(up, up, 0.5));
  EXPECT_FALSE(needsReshade(up, { std::sin(0.49 * DEG), 0.0, std::cos(0.49 * DEG) }, 0.5));
  EXPECT_TRUE(needsReshade(up, { std::sin(0.51 * DEG), 0.0, std::cos(0.51 * DEG) }, 0.5));
  EXPECT_TRUE(needsReshade(up, { 0.0, 0.0, -1.0 }, 180.0));
}

// Bad input is refused with one clear line, never a silent default.
TEST(ReshadeRule, RefusesBadInput)
{
  const glm::dvec3 up(0.0, 0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(needsReshade(glm::dvec3(0.0), up), InputError);
  EXPECT_THROW(needsReshade(up, { nan, 0.0, 1.0 }), InputError);
  EXPECT_THROW(needsReshade(up, { inf, 0.0, 1.0 }), InputError);
  EXPECT_THROW(needsReshade(up, up, 0.0), InputError);
  EXPECT_THROW(needsReshade(up, up, -1.0), InputError);
  EXPECT_THROW(needsReshade(up, up, 180.5), InputError);
  EXPECT_THROW(needsReshade(up, up, nan), InputError);
  EXPECT_THROW(angleBetweenDeg(up, glm::dvec3(0.0)), InputError);
  try
  {
    needsReshade(up, up, 0.0);
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(
      e.what(), "error: re-shade rule: threshold: expected (0, 180] degrees, found 0.000000");
  }
}

// A day of the sun at 30 Hz (0.00014 degrees per frame in hour angle, 2,592,000 frames) at 47N on
// the June solstice, threshold 0.5 degrees: no storm and no drift. The sun's angular step per
// frame is constant along its diurnal circle (the chord between hour angles h and h + n dh
// depends on n only), so the re-shades come at a fixed interval N, the first n with
// 2 asin(cos(d) sin(n dh / 2)) >= threshold (asserted N or N + 1 for rounding at the boundary),
// about 660 a day (360 cos(23.44) / 0.5) instead of 2.6 million; and the shaded sun is never
// 0.5 degrees or more from the sun.
TEST(ReshadeRule, SunMovingAHairEachFrameReshadesAtAFixedIntervalWithoutDrift)
{
  const double hz = 30.0;
  const double threshold = 0.5;
  const double declination = 23.44;
  const DayRun run = simulateDay(hz, threshold, declination, 47.0);
  const double dh = 2.0 * M_PI / (86400.0 * hz);
  long expected = 1;
  while (
    2.0 * std::asin(std::cos(declination * DEG) * std::sin(double(expected) * dh / 2.0)) / DEG <
    threshold)
  {
    ++expected;
  }
  ASSERT_FALSE(run.reshadeFrames.empty());
  EXPECT_NEAR(
    double(run.reshadeFrames.size()), 360.0 * std::cos(declination * DEG) / threshold, 2.0);
  long previous = 0;
  for (long frame : run.reshadeFrames)
  {
    const long interval = frame - previous;
    ASSERT_GE(interval, expected) << "re-shade at frame " << frame;
    ASSERT_LE(interval, expected + 1) << "re-shade at frame " << frame;
    previous = frame;
  }
  EXPECT_LT(run.maxErrorDeg, threshold);
  EXPECT_GT(run.maxErrorDeg, 0.99 * threshold); // the bound is reached: the rule is not stricter
}

// Comparing with the previous frame instead (storm-free but drifting) never fires for this sun,
// so after three hours a shading never refreshed is over 40 degrees off: the reason the rule
// compares with the direction of the last re-shade.
TEST(ReshadeRule, ComparingWithThePreviousFrameWouldDrift)
{
  const double dh = 2.0 * M_PI / (86400.0 * 30.0);
  const double d = 23.44 * DEG;
  const double phi = 47.0 * DEG;
  const glm::dvec3 start = sunEnu(0.0, d, phi);
  long fired = 0;
  for (long i = 1; i <= 3 * 3600 * 30; ++i) // three hours
  {
    fired += needsReshade(sunEnu(double(i - 1) * dh, d, phi), sunEnu(double(i) * dh, d, phi), 0.5);
  }
  EXPECT_EQ(fired, 0);
  // Meanwhile the sun has moved 41 degrees from where it was (45 degrees of hour angle on a
  // circle of radius cos(d)): a shading never refreshed would be that far off.
  EXPECT_GT(angleBetweenDeg(start, sunEnu(3.0 * 3600.0 * 30.0 * dh, d, phi)), 40.0);
}

// A sun that moves a hair (1e-9 degrees a frame, a million frames) or not at all never
// re-shades: no storm from rounding.
TEST(ReshadeRule, HairAndZeroStepsNeverReshade)
{
  for (double stepDeg : { 0.0, 1e-9 })
  {
    const glm::dvec3 shaded(1.0, 0.0, 0.0);
    long fired = 0;
    for (long i = 1; i <= 1000000; ++i)
    {
      const double a = double(i) * stepDeg * DEG;
      fired += needsReshade(shaded, { std::cos(a), std::sin(a), 0.0 }, 0.5);
    }
    EXPECT_EQ(fired, 0) << stepDeg;
  }
}
