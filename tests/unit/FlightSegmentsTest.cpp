// Unit tests of cloudlayer/FlightSegments.h: segment names, classifyFlightSegment and
// signedDistanceToNearest over sphere bounds.
#include "cloudlayer/FlightSegments.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace cloudlayer
{
void PrintTo(FlightSegment segment, std::ostream* os)
{
  *os << flightSegmentName(segment);
}
} // namespace cloudlayer

namespace
{

using cloudlayer::classifyFlightSegment;
using cloudlayer::FlightSegment;
using cloudlayer::signedDistanceToNearest;
using cloudlayer::SphereBounds;
using Spheres = std::vector<SphereBounds>;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double INF = std::numeric_limits<double>::infinity();

TEST(FlightSegmentName, EverySegment)
{
  EXPECT_EQ(cloudlayer::flightSegmentName(FlightSegment::Outside), "outside");
  EXPECT_EQ(cloudlayer::flightSegmentName(FlightSegment::Approach), "approach");
  EXPECT_EQ(cloudlayer::flightSegmentName(FlightSegment::Inside), "inside");
}

// ---- classifyFlightSegment --------------------------------------------------------------------

struct ClassifyCase
{
  const char* name;
  double distanceM;
  double switchM;
  FlightSegment expected;
};

void PrintTo(const ClassifyCase& c, std::ostream* os)
{
  *os << c.name;
}

class ClassifyFlightSegmentTable : public testing::TestWithParam<ClassifyCase>
{
};

TEST_P(ClassifyFlightSegmentTable, MatchesReference)
{
  const ClassifyCase& c = GetParam();
  EXPECT_EQ(classifyFlightSegment(c.distanceM, c.switchM), c.expected);
}

const ClassifyCase CLASSIFY_CASES[] = {
  // Inside: distance <= 0, whatever the switch distance.
  { "DeepInside", -250.0, 500.0, FlightSegment::Inside },
  { "OnTheSurface", 0.0, 500.0, FlightSegment::Inside },
  { "OnTheSurfaceNegativeZero", -0.0, 500.0, FlightSegment::Inside },
  { "JustInside", -1e-9, 500.0, FlightSegment::Inside },
  { "InsideWithZeroSwitch", -1.0, 0.0, FlightSegment::Inside },
  { "SurfaceWithZeroSwitch", 0.0, 0.0, FlightSegment::Inside },
  { "MinusInfinity", -INF, 500.0, FlightSegment::Inside },
  // Approach: 0 < distance <= switch distance (the boundary belongs to approach).
  { "JustOutsideTheSurface", 1e-9, 500.0, FlightSegment::Approach },
  { "HalfwayIn", 250.0, 500.0, FlightSegment::Approach },
  { "AtTheSwitchDistance", 500.0, 500.0, FlightSegment::Approach },
  { "InfiniteSwitchDistance", 1e12, INF, FlightSegment::Approach },
  // Outside: distance > switch distance.
  { "JustBeyondTheSwitchDistance", 500.000001, 500.0, FlightSegment::Outside },
  { "FarAway", 1e7, 500.0, FlightSegment::Outside },
  { "ZeroSwitchMeansNoApproach", 1e-9, 0.0, FlightSegment::Outside },
  { "NegativeSwitchMeansNoApproach", 1.0, -5.0, FlightSegment::Outside },
  // No cloud at all: +infinity (signedDistanceToNearest of no spheres) and NaN are outside.
  { "PlusInfinity", INF, 500.0, FlightSegment::Outside },
  { "NaNDistance", NaN, 500.0, FlightSegment::Outside },
  { "NaNDistanceZeroSwitch", NaN, 0.0, FlightSegment::Outside },
  { "NaNDistanceInfiniteSwitch", NaN, INF, FlightSegment::Outside },
};

std::string classifyCaseName(const testing::TestParamInfo<ClassifyCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, ClassifyFlightSegmentTable, testing::ValuesIn(CLASSIFY_CASES), classifyCaseName);

TEST(ClassifyFlightSegment, SweepAlongAPath)
{
  // Flying straight at a cloud 2000 m away with a 300 m switch distance, in 50 m steps:
  // outside until 300 m, approach from 300 m to just above 0, inside from 0.
  const double switchM = 300.0;
  for (int step = 0; step <= 60; ++step)
  {
    const double d = 2000.0 - 50.0 * step; // 2000 .. -1000, all exact
    const FlightSegment expected =
      d <= 0.0 ? FlightSegment::Inside : d <= switchM ? FlightSegment::Approach : FlightSegment::Outside;
    EXPECT_EQ(classifyFlightSegment(d, switchM), expected) << "d = " << d;
  }
}

// ---- signedDistanceToNearest ----------------------------------------------------------------

struct DistanceCase
{
  const char* name;
  Spheres spheres;
  glm::dvec3 point;
  double expectedM;
};

void PrintTo(const DistanceCase& c, std::ostream* os)
{
  *os << c.name;
}

class SignedDistanceTable : public testing::TestWithParam<DistanceCase>
{
};

TEST_P(SignedDistanceTable, MatchesReference)
{
  const DistanceCase& c = GetParam();
  const double d = signedDistanceToNearest(c.spheres, c.point);
  if (std::isinf(c.expectedM))
  {
    EXPECT_EQ(d, c.expectedM);
  }
  else
  {
    EXPECT_NEAR(d, c.expectedM, 1e-9 * std::max(1.0, std::abs(c.expectedM)));
  }
}

TEST_P(SignedDistanceTable, IndependentOfSphereOrder)
{
  const DistanceCase& c = GetParam();
  const Spheres reversed(c.spheres.rbegin(), c.spheres.rend());
  EXPECT_EQ(signedDistanceToNearest(reversed, c.point), signedDistanceToNearest(c.spheres, c.point));
}

const SphereBounds UNIT_AT_ORIGIN{ glm::dvec3(0.0), 1.0 };

const DistanceCase DISTANCE_CASES[] = {
  { "NoSpheres", {}, glm::dvec3(0.0), INF },
  // One sphere of radius 10 at the origin.
  { "OutsideOnAxis", { { glm::dvec3(0.0), 10.0 } }, glm::dvec3(20.0, 0.0, 0.0), 10.0 },
  { "AtTheCentre", { { glm::dvec3(0.0), 10.0 } }, glm::dvec3(0.0), -10.0 },
  { "OnTheSurface", { { glm::dvec3(0.0), 10.0 } }, glm::dvec3(0.0, 10.0, 0.0), 0.0 },
  { "InsideOffCentre", { { glm::dvec3(0.0), 10.0 } }, glm::dvec3(0.0, 0.0, -4.0), -6.0 },
  // 3-4-5 triangle: centre (1, 2, 3), point (4, 6, 3), radius 1 -> 5 - 1.
  { "ThreeFourFive", { { glm::dvec3(1.0, 2.0, 3.0), 1.0 } }, glm::dvec3(4.0, 6.0, 3.0), 4.0 },
  // Diagonal (1, 2, 2) has length 3; a zero radius is the distance to the centre.
  { "ZeroRadiusDiagonal", { { glm::dvec3(0.0), 0.0 } }, glm::dvec3(1.0, 2.0, 2.0), 3.0 },
  { "ZeroRadiusAtTheCentre", { { glm::dvec3(5.0), 0.0 } }, glm::dvec3(5.0), 0.0 },
  // Two spheres: A at the origin r 1, B at (10, 0, 0) r 5; from (7, 0, 0): A 6, B -2.
  { "InsideTheSecond", { UNIT_AT_ORIGIN, { glm::dvec3(10.0, 0.0, 0.0), 5.0 } }, glm::dvec3(7.0, 0.0, 0.0), -2.0 },
  // Nearest by surface, not by centre: from (5, 0, 0) A's centre is 5 away (surface 4), B's centre
  // (20, 0, 0) is 15 away but its radius 14 puts its surface 1 away.
  { "NearestSurfaceNotNearestCentre", { UNIT_AT_ORIGIN, { glm::dvec3(20.0, 0.0, 0.0), 14.0 } },
    glm::dvec3(5.0, 0.0, 0.0), 1.0 },
  // Overlapping spheres: the deepest penetration wins. From the origin: A -1, B at (1, 0, 0) r 3 -> -2.
  { "OverlappingDeepestWins", { UNIT_AT_ORIGIN, { glm::dvec3(1.0, 0.0, 0.0), 3.0 } }, glm::dvec3(0.0), -2.0 },
  // Many spheres on a line at x = 100 k, r 10; from (1234, 0, 0) the nearest centre is 1200: 34 - 10.
  { "ManyOnALine",
    [] {
      Spheres s;
      for (int k = 0; k < 50; ++k)
      {
        s.push_back({ glm::dvec3(100.0 * k, 0.0, 0.0), 10.0 });
      }
      return s;
    }(),
    glm::dvec3(1234.0, 0.0, 0.0), 24.0 },
  // Earth-centred coordinates (metres, ~6.4e6 from the origin): centre (6378137, 0, 0) r 1000,
  // camera 1500 m further out along x and 2000 m along y: sqrt(1500^2 + 2000^2) - 1000 = 1500.
  { "EarthCentredCoordinates", { { glm::dvec3(6378137.0, 0.0, 0.0), 1000.0 } },
    glm::dvec3(6379637.0, 2000.0, 0.0), 1500.0 },
  { "FarAway", { { glm::dvec3(0.0), 500.0 } }, glm::dvec3(0.0, 0.0, 1e9), 1e9 - 500.0 },
};

std::string distanceCaseName(const testing::TestParamInfo<DistanceCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, SignedDistanceTable, testing::ValuesIn(DISTANCE_CASES), distanceCaseName);

TEST(SignedDistanceToNearest, NoSpheresClassifiesAsOutside)
{
  const double d = signedDistanceToNearest(Spheres{}, glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_EQ(d, INF);
  EXPECT_EQ(classifyFlightSegment(d, 1000.0), FlightSegment::Outside);
}

TEST(SignedDistanceToNearest, SegmentsAroundOneSphere)
{
  // Sphere r 100 at the origin, switch distance 50: inside within 100, approach to 150.
  const Spheres s = { { glm::dvec3(0.0), 100.0 } };
  struct Probe
  {
    glm::dvec3 point;
    FlightSegment expected;
  };
  const Probe probes[] = {
    { glm::dvec3(0.0), FlightSegment::Inside },
    { glm::dvec3(0.0, 100.0, 0.0), FlightSegment::Inside },
    { glm::dvec3(0.0, 0.0, 120.0), FlightSegment::Approach },
    { glm::dvec3(90.0, 120.0, 0.0), FlightSegment::Approach }, // |p| = 150: on the boundary
    { glm::dvec3(0.0, -151.0, 0.0), FlightSegment::Outside },
  };
  for (const Probe& p : probes)
  {
    EXPECT_EQ(classifyFlightSegment(signedDistanceToNearest(s, p.point), 50.0), p.expected)
      << "point (" << p.point.x << ", " << p.point.y << ", " << p.point.z << ")";
  }
}

} // namespace
