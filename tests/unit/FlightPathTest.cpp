// Unit tests of cloudlayer/FlightPath.h: positions along GeographicLib geodesics, the time to
// distance and altitude Hermites, attitude continuity (along the path, explicit, look-at), the
// antimeridian and the poles, clamping, and waypoint validation.
#include "cloudlayer/FlightPath.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace
{

using cloudlayer::AttitudeMode;
using cloudlayer::FlightPath;
using cloudlayer::FlightPose;
using cloudlayer::GeodeticPosition;
using cloudlayer::Waypoint;
using cloudlayer::WaypointAttitude;

constexpr double DEG = std::numbers::pi / 180.0;
constexpr double FRAME_S = 1.0 / 30.0;

Waypoint wp(double t, double lat, double lon, double alt)
{
  Waypoint w;
  w.timeS = t;
  w.latitudeDeg = lat;
  w.longitudeDeg = lon;
  w.altitudeMslM = alt;
  return w;
}

Waypoint explicitWp(double t, double lat, double lon, double alt, double h, double p, double r)
{
  Waypoint w = wp(t, lat, lon, alt);
  w.attitude.mode = AttitudeMode::Explicit;
  w.attitude.headingDeg = h;
  w.attitude.pitchDeg = p;
  w.attitude.rollDeg = r;
  return w;
}

Waypoint lookAtWp(double t, double lat, double lon, double alt, const GeodeticPosition& target)
{
  Waypoint w = wp(t, lat, lon, alt);
  w.attitude.mode = AttitudeMode::LookAt;
  w.attitude.target = target;
  return w;
}

// Rotation angle (degrees) between two orientations; q and -q are the same rotation.
double rotationAngleDeg(const glm::dquat& a, const glm::dquat& b)
{
  return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))) / DEG;
}

double angleBetweenDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) / DEG;
}

double headingDifferenceDeg(double a, double b)
{
  return std::abs(std::remainder(a - b, 360.0));
}

// ---- positions along the geodesic --------------------------------------------------------------

TEST(FlightPath, GreatCircleLegMatchesGeodesicLine)
{
  // New York -> London, 5,570 km in 7 hours at 11 km: positions at 400 times against
  // GeographicLib's own line at distance L * t / T (constant speed on a two-waypoint leg).
  // Tolerance 1 mm: the issue's; GeographicLib's Direct and GeodesicLine agree to nanometres.
  const double T = 7.0 * 3600.0;
  const FlightPath path({ wp(0.0, 40.64, -73.78, 11000.0), wp(T, 51.47, -0.45, 11000.0) });
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  const GeographicLib::GeodesicLine line = g.InverseLine(40.64, -73.78, 51.47, -0.45);
  const double L = line.Distance();
  EXPECT_NEAR(path.totalLengthM(), L, 1e-6);
  EXPECT_GT(L, 5.5e6);
  for (int i = 0; i <= 400; ++i)
  {
    const double t = T * i / 400.0;
    double lat = 0.0;
    double lon = 0.0;
    line.Position(L * t / T, lat, lon);
    const glm::dvec3 expected = cloudlayer::geodeticToEcef({ lat, lon, 11000.0 });
    const FlightPose pose = path.sample(t);
    EXPECT_LT(glm::distance(pose.positionEcefM, expected), 1e-3) << "t = " << t;
    EXPECT_NEAR(pose.position.heightM, 11000.0, 1e-9);
  }
}

TEST(FlightPath, ConstantSpeedOnALegOfTwoWaypoints)
{
  // 100 km north-east in 1250 s: 80 m/s at every time; the distance flown is linear in time.
  const FlightPath path({ wp(10.0, 47.0, 8.0, 1200.0), wp(1260.0, 47.6, 9.0, 1200.0) });
  const double speed = path.totalLengthM() / 1250.0;
  for (int i = 0; i <= 1000; ++i)
  {
    const double t = 10.0 + 1.25 * i;
    const FlightPose pose = path.sample(t);
    EXPECT_NEAR(pose.groundSpeedMps, speed, 1e-9 * speed) << "t = " << t;
    EXPECT_NEAR(path.distanceAtM(t), speed * (t - 10.0), 1e-7) << "t = " << t;
    EXPECT_NEAR(pose.climbRateMps, 0.0, 1e-12);
  }
}

// ---- a path with turns, speed and altitude changes --------------------------------------------

// A circuit over Switzerland: 90-degree turns, legs of different mean speeds, climbs and descents
// with a local altitude maximum at waypoint 3.
std::vector<Waypoint> circuit()
{
  return {
    wp(0.0, 46.50, 7.00, 1000.0),
    wp(60.0, 46.50, 7.07, 1500.0),  // ~5.4 km east, 90 m/s
    wp(140.0, 46.56, 7.07, 1400.0), // ~6.7 km north, 83 m/s
    wp(200.0, 46.56, 7.00, 3000.0), // ~5.4 km west, 90 m/s, climbing
    wp(300.0, 46.50, 7.00, 3000.0), // ~6.7 km south, 67 m/s, level
    wp(330.0, 46.49, 7.03, 200.0),  // a dive
  };
}

TEST(FlightPath, PassesThroughEveryWaypoint)
{
  const std::vector<Waypoint> w = circuit();
  const FlightPath path(w);
  for (std::size_t i = 0; i < w.size(); ++i)
  {
    const FlightPose pose = path.sample(w[i].timeS);
    const glm::dvec3 expected =
      cloudlayer::geodeticToEcef({ w[i].latitudeDeg, w[i].longitudeDeg, w[i].altitudeMslM });
    EXPECT_LT(glm::distance(pose.positionEcefM, expected), 1e-6) << "waypoint " << i;
  }
}

TEST(FlightPath, AltitudeStaysWithinEachLegsWaypoints)
{
  // Monotone Hermite: no overshoot. Tolerance 1e-9 m (rounding of metres-sized values).
  const std::vector<Waypoint> w = circuit();
  const FlightPath path(w);
  for (double t = 0.0; t <= 330.0; t += FRAME_S)
  {
    const FlightPose pose = path.sample(t);
    const Waypoint& a = w[pose.leg];
    const Waypoint& b = w[pose.leg + 1];
    ASSERT_GE(t, a.timeS - 1e-12);
    ASSERT_LE(t, b.timeS + 1e-12);
    EXPECT_GE(pose.position.heightM, std::min(a.altitudeMslM, b.altitudeMslM) - 1e-9) << t;
    EXPECT_LE(pose.position.heightM, std::max(a.altitudeMslM, b.altitudeMslM) + 1e-9) << t;
  }
}

TEST(FlightPath, DistanceNeverGoesBackAndSpeedIsContinuousAtWaypoints)
{
  const std::vector<Waypoint> w = circuit();
  const FlightPath path(w);
  double previous = -1.0;
  for (double t = 0.0; t <= 330.0; t += FRAME_S)
  {
    const double d = path.distanceAtM(t);
    EXPECT_GE(d, previous) << t;
    previous = d;
  }
  // Either side of each interior waypoint, 1 microsecond apart: the speed agrees to what its
  // rate of change allows (a few m/s^2 * 1e-6 s), and so does the climb rate.
  for (std::size_t i = 1; i + 1 < w.size(); ++i)
  {
    const FlightPose before = path.sample(w[i].timeS - 1e-6);
    const FlightPose after = path.sample(w[i].timeS + 1e-6);
    EXPECT_NEAR(before.groundSpeedMps, after.groundSpeedMps, 1e-3) << "waypoint " << i;
    EXPECT_NEAR(before.climbRateMps, after.climbRateMps, 1e-3) << "waypoint " << i;
  }
}

TEST(FlightPath, NoAttitudeFlipsAlongThePath)
{
  // Samples 1/30 s apart. The bound: a 90-degree turn rounded over 30 s (3 deg/s mean) peaks at
  // 1.875 * 3 = 5.6 deg/s of heading (smootherstep); the bank of about 40 degrees at 90 m/s
  // builds at under 5 deg/s; the climb angle changes more slowly. Their sum, under 12 deg/s, is
  // the stated rate: at most 0.4 degrees per frame, where a flip would be tens of degrees.
  const double maxRateDegPerS = 12.0;
  const FlightPath path(circuit());
  FlightPose previous = path.sample(0.0);
  double largestStep = 0.0;
  for (double t = FRAME_S; t <= 330.0; t += FRAME_S)
  {
    const FlightPose pose = path.sample(t);
    const double step = rotationAngleDeg(previous.cameraToEcef, pose.cameraToEcef);
    largestStep = std::max(largestStep, step);
    EXPECT_LE(step, maxRateDegPerS * FRAME_S) << "t = " << t;
    EXPECT_GT(
      glm::dot(previous.forwardEcef, pose.forwardEcef), std::cos(maxRateDegPerS * FRAME_S * DEG))
      << t;
    EXPECT_GT(glm::dot(previous.upEcef, pose.upEcef), std::cos(maxRateDegPerS * FRAME_S * DEG))
      << t;
    EXPECT_LE(headingDifferenceDeg(previous.headingDeg, pose.headingDeg), maxRateDegPerS * FRAME_S)
      << t;
    previous = pose;
  }
  // The path does turn: the test would catch a jump, it is not trivially flat.
  EXPECT_GT(largestStep, 0.05);
}

TEST(FlightPath, TurnsAreRoundedWithACoordinatedBank)
{
  // East along the equator at 80 m/s, then a 90-degree left turn to north at t = 100 s. The
  // geodesics (the equator, a meridian) keep a constant azimuth, so every heading change is the
  // rounding: 30 s long (90 / 3 deg/s), centred on the waypoint.
  const double v = 80.0;
  const double east = v * 100.0 / 6378137.0 / DEG;  // degrees of longitude in 100 s at the equator
  const double north = v * 100.0 / 6335439.0 / DEG; // meridian radius of curvature at the equator
  const FlightPath path(
    { wp(0.0, 0.0, 0.0, 1000.0), wp(100.0, 0.0, east, 1000.0), wp(200.0, north, east, 1000.0) });
  EXPECT_NEAR(path.sample(50.0).headingDeg, 90.0, 1e-6);
  EXPECT_NEAR(path.sample(84.0).headingDeg, 90.0, 1e-6);  // before the window [85, 115]
  EXPECT_NEAR(path.sample(100.0).headingDeg, 45.0, 1e-6); // half way at the waypoint
  EXPECT_NEAR(path.sample(116.0).headingDeg, 0.0, 1e-6);
  EXPECT_NEAR(path.sample(84.0).rollDeg, 0.0, 1e-9);
  // Left turn: left wing down, negative roll; at the window's middle the heading rate is
  // 1.875 * 90 / 30 deg/s, so the bank is atan(V * rate / g). Tolerance 0.05 degree: the speed
  // differs slightly from 80 m/s (the legs' true lengths) and the turn lasts 30 s only to rounding.
  const FlightPose mid = path.sample(100.0);
  const double rate = 1.875 * 90.0 / 30.0 * DEG;
  const double expectedBank = -std::atan(mid.groundSpeedMps * rate / 9.80665) / DEG;
  EXPECT_NEAR(mid.rollDeg, expectedBank, 0.05);
  EXPECT_LT(mid.rollDeg, -30.0);
  // The bank is continuous: it fades in from 0 at the window's start.
  EXPECT_NEAR(path.sample(85.2).rollDeg, 0.0, 0.2);
}

// ---- explicit attitudes ------------------------------------------------------------------------

TEST(FlightPath, ExplicitAttitudesAreKeptAtWaypointsAndSlerpedOnTheShortestArc)
{
  const FlightPath path({ explicitWp(0.0, 46.0, 7.0, 1000.0, 350.0, 10.0, -20.0),
    explicitWp(10.0, 46.0, 7.01, 1000.0, 10.0, 10.0, -20.0),
    explicitWp(20.0, 46.0, 7.02, 1000.0, 10.0, -5.0, 30.0) });
  const FlightPose start = path.sample(0.0);
  EXPECT_NEAR(start.headingDeg, 350.0, 1e-9);
  EXPECT_NEAR(start.pitchDeg, 10.0, 1e-9);
  EXPECT_NEAR(start.rollDeg, -20.0, 1e-9);
  const FlightPose end = path.sample(20.0);
  EXPECT_NEAR(end.headingDeg, 10.0, 1e-9);
  EXPECT_NEAR(end.pitchDeg, -5.0, 1e-9);
  EXPECT_NEAR(end.rollDeg, 30.0, 1e-9);
  // 350 -> 10 goes through north (20 degrees), not through south (340 degrees). Headings are in
  // the local ENU frame, which turns by about 0.007 degrees over 0.01 degree of longitude.
  for (int i = 0; i <= 100; ++i)
  {
    const double h = path.sample(0.1 * i).headingDeg;
    EXPECT_TRUE(h >= 349.9 || h <= 10.1) << "t = " << 0.1 * i << " heading " << h;
  }
  EXPECT_NEAR(headingDifferenceDeg(path.sample(5.0).headingDeg, 0.0), 0.0, 0.05);
  // Slerp: the rotation from the start grows linearly with time (constant angular rate).
  const double total = rotationAngleDeg(start.cameraToEcef, path.sample(10.0).cameraToEcef);
  EXPECT_NEAR(
    rotationAngleDeg(start.cameraToEcef, path.sample(2.5).cameraToEcef), total / 4.0, 1e-3 * total);
}

TEST(FlightPath, MixedAttitudeModesAreContinuousAtWaypoints)
{
  const GeodeticPosition target{ 46.02, 7.02, 500.0 };
  const FlightPath path({ wp(0.0, 46.0, 7.0, 1000.0),
    explicitWp(20.0, 46.0, 7.02, 1000.0, 120.0, -10.0, 15.0),
    lookAtWp(40.0, 46.01, 7.03, 1100.0, target),
    wp(60.0, 46.01, 7.05, 1100.0) });
  for (double waypointTime : { 20.0, 40.0 })
  {
    const FlightPose before = path.sample(waypointTime - 1e-7);
    const FlightPose after = path.sample(waypointTime + 1e-7);
    EXPECT_LT(rotationAngleDeg(before.cameraToEcef, after.cameraToEcef), 1e-4) << waypointTime;
  }
  // A mode change blends over the leg: per frame it stays a small step (the blend of a leg of
  // 20 s turns at most 180 degrees in 20 s, 0.3 degree per frame, plus the modes' own motion).
  FlightPose previous = path.sample(0.0);
  for (double t = FRAME_S; t <= 60.0; t += FRAME_S)
  {
    const FlightPose pose = path.sample(t);
    EXPECT_LE(rotationAngleDeg(previous.cameraToEcef, pose.cameraToEcef), 1.0) << t;
    previous = pose;
  }
}

// ---- look-at ------------------------------------------------------------------------------------

TEST(FlightPath, LookAtTargetIsCentred)
{
  // Orbiting past a mountain top: the target is on the view axis at every time (tolerance
  // 1e-9 rad, rounding of unit vectors), with no roll (up in the vertical plane of the view).
  const GeodeticPosition peak{ 45.8326, 6.8652, 4806.0 };
  const FlightPath path({ lookAtWp(0.0, 45.80, 6.80, 3500.0, peak),
    lookAtWp(60.0, 45.86, 6.84, 4200.0, peak),
    lookAtWp(120.0, 45.85, 6.93, 5500.0, peak) });
  const glm::dvec3 peakEcef = cloudlayer::geodeticToEcef(peak);
  for (int i = 0; i <= 120; ++i)
  {
    const FlightPose pose = path.sample(i);
    const glm::dvec3 toPeak = glm::normalize(peakEcef - pose.positionEcefM);
    EXPECT_LT(angleBetweenDeg(toPeak, pose.forwardEcef) * DEG, 1e-9) << "t = " << i;
    EXPECT_NEAR(pose.rollDeg, 0.0, 1e-7) << "t = " << i;
    EXPECT_NEAR(glm::dot(pose.forwardEnu, pose.upEnu), 0.0, 1e-12);
    EXPECT_GT(pose.upEnu.z, 0.0); // the top of the image is up
  }
}

TEST(FlightPath, LookStraightDownKeepsTheTopTowardsTravel)
{
  // Over the target (1 km below), flying north: the view is vertical and the image top points
  // along the travel (north).
  const GeodeticPosition below{ 10.0, 20.0, 0.0 };
  const FlightPath path(
    { lookAtWp(0.0, 10.0, 20.0, 1000.0, below), wp(10.0, 10.01, 20.0, 1000.0) });
  const FlightPose pose = path.sample(0.0);
  EXPECT_NEAR(pose.forwardEnu.z, -1.0, 1e-9);
  EXPECT_NEAR(pose.upEnu.y, 1.0, 1e-9);
  EXPECT_NEAR(pose.pitchDeg, -90.0, 1e-6);
  EXPECT_NEAR(headingDifferenceDeg(pose.headingDeg, 0.0), 0.0, 1e-6);
}

// ---- the antimeridian and the poles
// --------------------------------------------------------------

TEST(FlightPath, AntimeridianLegIsShort)
{
  // 179.9 E -> 179.9 W on the equator: 0.2 degree, 22,264 m (a * 0.2 * pi / 180), not 40,000 km.
  const FlightPath path({ wp(0.0, 0.0, 179.9, 1000.0), wp(278.3, 0.0, -179.9, 1000.0) });
  EXPECT_NEAR(path.totalLengthM(), 6378137.0 * 0.2 * DEG, 1e-3);
  glm::dvec3 previous = path.sample(0.0).positionEcefM;
  for (double t = 0.0; t <= 278.3; t += 0.5)
  {
    const FlightPose pose = path.sample(t);
    EXPECT_GE(std::abs(pose.position.longitudeDeg), 179.9 - 1e-9) << t; // never via Greenwich
    EXPECT_GE(pose.position.longitudeDeg, -180.0);
    EXPECT_LT(pose.position.longitudeDeg, 180.0);
    EXPECT_NEAR(pose.headingDeg, 90.0, 1e-6) << t;
    EXPECT_LT(glm::distance(pose.positionEcefM, previous), 0.5 * 80.1) << t; // 80 m/s
    previous = pose.positionEcefM;
  }
}

TEST(FlightPath, PolarLegCrossesThePole)
{
  // 89.5 N 0 E -> 89.5 N 180 E over the North Pole: 1 degree of meridian, about 111.7 km. Heading
  // is the geodesic azimuth: north before the pole, south after it; in ECEF the view is smooth.
  const FlightPath path({ wp(0.0, 89.5, 0.0, 9000.0), wp(1400.0, 89.5, 180.0, 9000.0) });
  EXPECT_NEAR(path.totalLengthM(), 111694.0, 10.0); // WGS84 meridian arc 89.5 -> 90 is 55,847 m
  double maxLatitude = -90.0;
  FlightPose previous = path.sample(0.0);
  for (double t = FRAME_S; t <= 1400.0; t += 10.0 * FRAME_S)
  {
    const FlightPose pose = path.sample(t);
    maxLatitude = std::max(maxLatitude, pose.position.latitudeDeg);
    // 80 m/s straight: a third of a second turns the view only with the ECEF motion (1e-4 deg).
    EXPECT_LT(angleBetweenDeg(previous.forwardEcef, pose.forwardEcef), 1e-3) << t;
    EXPECT_LT(angleBetweenDeg(previous.upEcef, pose.upEcef), 1e-3) << t;
    previous = pose;
  }
  EXPECT_GT(maxLatitude, 90.0 - 1e-3);
  EXPECT_NEAR(headingDifferenceDeg(path.sample(100.0).headingDeg, 0.0), 0.0, 1e-6);
  EXPECT_NEAR(headingDifferenceDeg(path.sample(1300.0).headingDeg, 180.0), 0.0, 1e-6);
  EXPECT_NEAR(path.sample(100.0).position.longitudeDeg, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(path.sample(1300.0).position.longitudeDeg), 180.0, 1e-9);
}

TEST(FlightPath, WaypointAtThePoleTurnsSmoothly)
{
  // Up the Greenwich meridian to the pole, down the 90 E meridian: a 90-degree turn at the pole
  // (going straight on would be down 180 E). The view turns continuously in ECEF.
  const FlightPath path(
    { wp(0.0, 89.0, 0.0, 3000.0), wp(100.0, 90.0, 0.0, 3000.0), wp(200.0, 89.0, 90.0, 3000.0) });
  FlightPose previous = path.sample(0.0);
  for (double t = FRAME_S; t <= 200.0; t += FRAME_S)
  {
    const FlightPose pose = path.sample(t);
    EXPECT_LT(rotationAngleDeg(previous.cameraToEcef, pose.cameraToEcef), 1.0) << t;
    previous = pose;
  }
  const double turn =
    angleBetweenDeg(path.sample(10.0).forwardEcef, path.sample(190.0).forwardEcef);
  EXPECT_NEAR(turn, 90.0, 2.0); // plus the 2 degrees of meridian flown, seen from ECEF
}

// ---- clamping
// --------------------------------------------------------------------------------------

TEST(FlightPath, TimesOutsideTheWaypointsClamp)
{
  const FlightPath path(circuit());
  const FlightPose first = path.sample(0.0);
  const FlightPose before = path.sample(-100.0);
  EXPECT_EQ(before.timeS, 0.0);
  EXPECT_EQ(before.positionEcefM, first.positionEcefM);
  EXPECT_EQ(before.forwardEcef, first.forwardEcef);
  const FlightPose last = path.sample(330.0);
  const FlightPose after = path.sample(1e9);
  EXPECT_EQ(after.timeS, 330.0);
  EXPECT_EQ(after.positionEcefM, last.positionEcefM);
  EXPECT_EQ(after.upEcef, last.upEcef);
}

TEST(FlightPath, NonFiniteSampleTimeThrows)
{
  const FlightPath path(circuit());
  EXPECT_THROW(path.sample(std::numeric_limits<double>::quiet_NaN()), cloudlayer::InputError);
  EXPECT_THROW(path.sample(std::numeric_limits<double>::infinity()), cloudlayer::InputError);
}

// ---- validation
// -------------------------------------------------------------------------------------

struct BadCase
{
  const char* name;
  std::vector<Waypoint> waypoints;
  const char* expectedMessage;
};

void PrintTo(const BadCase& c, std::ostream* os)
{
  *os << c.name;
}

class BadWaypoints : public testing::TestWithParam<BadCase>
{
};

TEST_P(BadWaypoints, ThrowInputErrorNamingTheWaypoint)
{
  const BadCase& c = GetParam();
  try
  {
    const FlightPath path(c.waypoints);
    FAIL() << "no error";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_EQ(std::string(e.what()), c.expectedMessage);
  }
}

std::vector<Waypoint> withChange(std::size_t index, void (*change)(Waypoint&))
{
  std::vector<Waypoint> w = circuit();
  change(w[index]);
  return w;
}

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

const BadCase BAD_CASES[] = {
  { "NoWaypoints", {}, "error: flight path: waypoints: expected at least 2 waypoints, found 0" },
  { "OneWaypoint",
    { wp(0.0, 0.0, 0.0, 0.0) },
    "error: flight path: waypoints: expected at least 2 waypoints, found 1" },
  { "TimeNotIncreasing",
    withChange(2, [](Waypoint& w) { w.timeS = 60.0; }),
    "error: flight path: waypoint 2: time_s: expected a time after waypoint 1's (60 s), found 60" },
  { "TimeGoingBack",
    withChange(4, [](Waypoint& w) { w.timeS = 150.5; }),
    "error: flight path: waypoint 4: time_s: expected a time after waypoint 3's (200 s), found "
    "150.5" },
  { "TimeNaN",
    withChange(0, [](Waypoint& w) { w.timeS = NaN; }),
    "error: flight path: waypoint 0: time_s: expected a finite number of seconds, found nan" },
  { "LatitudeAbove90",
    withChange(1, [](Waypoint& w) { w.latitudeDeg = 90.5; }),
    "error: flight path: waypoint 1: lat_deg: expected degrees in [-90, 90], found 90.5" },
  { "LatitudeNaN",
    withChange(3, [](Waypoint& w) { w.latitudeDeg = NaN; }),
    "error: flight path: waypoint 3: lat_deg: expected degrees in [-90, 90], found nan" },
  { "LongitudeInfinite",
    withChange(5, [](Waypoint& w) { w.longitudeDeg = std::numeric_limits<double>::infinity(); }),
    "error: flight path: waypoint 5: lon_deg: expected a finite number of degrees, found inf" },
  { "AltitudeTooHigh",
    withChange(2, [](Waypoint& w) { w.altitudeMslM = 2e6; }),
    "error: flight path: waypoint 2: alt_msl_m: expected metres in [-12000, 1000000], found "
    "2000000" },
  { "PitchOutOfRange",
    withChange(1,
      [](Waypoint& w)
      {
        w.attitude.mode = AttitudeMode::Explicit;
        w.attitude.pitchDeg = 95.0;
      }),
    "error: flight path: waypoint 1: pitch_deg: expected degrees in [-90, 90], found 95" },
  { "RollOutOfRange",
    withChange(4,
      [](Waypoint& w)
      {
        w.attitude.mode = AttitudeMode::Explicit;
        w.attitude.rollDeg = -200.0;
      }),
    "error: flight path: waypoint 4: roll_deg: expected degrees in [-180, 180], found -200" },
  { "HeadingNaN",
    withChange(0,
      [](Waypoint& w)
      {
        w.attitude.mode = AttitudeMode::Explicit;
        w.attitude.headingDeg = NaN;
      }),
    "error: flight path: waypoint 0: heading_deg: expected a finite number of degrees, found nan" },
  { "LookAtTargetLatitude",
    withChange(3,
      [](Waypoint& w)
      {
        w.attitude.mode = AttitudeMode::LookAt;
        w.attitude.target = { -91.0, 0.0, 0.0 };
      }),
    "error: flight path: waypoint 3: look_at.lat_deg: expected degrees in [-90, 90], found -91" },
  { "LookAtItself",
    withChange(2,
      [](Waypoint& w)
      {
        w.attitude.mode = AttitudeMode::LookAt;
        w.attitude.target = { w.latitudeDeg, w.longitudeDeg, w.altitudeMslM };
      }),
    "error: flight path: waypoint 2: look_at: expected a target at least 1 m from the waypoint, "
    "found 0 m" },
};

std::string badCaseName(const testing::TestParamInfo<BadCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, BadWaypoints, testing::ValuesIn(BAD_CASES), badCaseName);

TEST(FindWaypointProblem, NamesTheKeyForTheFileReader)
{
  const auto problem =
    cloudlayer::findWaypointProblem(withChange(2, [](Waypoint& w) { w.altitudeMslM = -20000.0; }));
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->index, 2u);
  EXPECT_EQ(problem->key, "alt_msl_m");
  EXPECT_FALSE(cloudlayer::findWaypointProblem(circuit()).has_value());
}

} // namespace
