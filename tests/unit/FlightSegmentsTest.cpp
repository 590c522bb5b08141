// Unit tests of cloudlayer/FlightSegments.h: segment names, classifyFlightSegment, and
// signedDistanceToNearest / flightSegmentAt over clouds' oriented bounds.
#include "cloudlayer/FlightSegments.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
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
using cloudlayer::OrientedBox;
using cloudlayer::signedDistanceToNearest;
using Boxes = std::vector<OrientedBox>;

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
  // No cloud at all: +infinity (signedDistanceToNearest of no boxes) and NaN are outside.
  { "PlusInfinity", INF, 500.0, FlightSegment::Outside },
  { "NaNDistance", NaN, 500.0, FlightSegment::Outside },
  { "NaNDistanceZeroSwitch", NaN, 0.0, FlightSegment::Outside },
  { "NaNDistanceInfiniteSwitch", NaN, INF, FlightSegment::Outside },
};

std::string classifyCaseName(const testing::TestParamInfo<ClassifyCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference,
  ClassifyFlightSegmentTable,
  testing::ValuesIn(CLASSIFY_CASES),
  classifyCaseName);

TEST(ClassifyFlightSegment, SweepAlongAPath)
{
  // Flying straight at a cloud 2000 m away with a 300 m switch distance, in 50 m steps:
  // outside until 300 m, approach from 300 m to just above 0, inside from 0.
  const double switchM = 300.0;
  for (int step = 0; step <= 60; ++step)
  {
    const double d = 2000.0 - 50.0 * step; // 2000 .. -1000, all exact
    const FlightSegment expected = d <= 0.0       ? FlightSegment::Inside
                                   : d <= switchM ? FlightSegment::Approach
                                                  : FlightSegment::Outside;
    EXPECT_EQ(classifyFlightSegment(d, switchM), expected) << "d = " << d;
  }
}

// ---- signedDistanceToNearest over oriented boxes ---------------------------------------------

OrientedBox box(const glm::dvec3& centre, const glm::dvec3& half, double yawDeg = 0.0)
{
  const double a = yawDeg * std::numbers::pi / 180.0;
  OrientedBox b;
  b.centre = centre;
  b.axes = glm::dmat3(glm::dvec3(std::cos(a), std::sin(a), 0.0),
    glm::dvec3(-std::sin(a), std::cos(a), 0.0),
    glm::dvec3(0.0, 0.0, 1.0));
  b.halfExtentsM = half;
  return b;
}

struct DistanceCase
{
  const char* name;
  Boxes boxes;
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
  const double d = signedDistanceToNearest(c.boxes, c.point);
  if (std::isinf(c.expectedM))
  {
    EXPECT_EQ(d, c.expectedM);
  }
  else
  {
    // Relative 1e-9: rounding of the box transform (exact for axis-aligned boxes; cos 45 and
    // Earth-centred coordinates of 6.4e6 m lose a few ulps).
    EXPECT_NEAR(d, c.expectedM, 1e-9 * std::max(1.0, std::abs(c.expectedM)) + 1e-9);
  }
}

TEST_P(SignedDistanceTable, IndependentOfBoxOrder)
{
  const DistanceCase& c = GetParam();
  const Boxes reversed(c.boxes.rbegin(), c.boxes.rend());
  EXPECT_EQ(signedDistanceToNearest(reversed, c.point), signedDistanceToNearest(c.boxes, c.point));
}

// A box at the origin, half extents 10 (x), 20 (y), 5 (z).
const OrientedBox FLAT = box(glm::dvec3(0.0), glm::dvec3(10.0, 20.0, 5.0));

const DistanceCase DISTANCE_CASES[] = {
  { "NoBoxes", {}, glm::dvec3(0.0), INF },
  { "OutsideTheXFace", { FLAT }, glm::dvec3(15.0, 0.0, 0.0), 5.0 },
  { "OnTheXFace", { FLAT }, glm::dvec3(10.0, 3.0, -2.0), 0.0 },
  // Inside: minus the distance to the nearest face (z, 5 m away from the centre).
  { "AtTheCentre", { FLAT }, glm::dvec3(0.0), -5.0 },
  { "InsideNearTheXFace", { FLAT }, glm::dvec3(8.0, 0.0, 0.0), -2.0 },
  // Beyond an edge: 3-4-5 in x and y past the faces.
  { "BeyondAnEdge", { FLAT }, glm::dvec3(13.0, -24.0, 0.0), 5.0 },
  // Beyond a corner: (1, 2, 2) past the faces, length 3.
  { "BeyondACorner", { FLAT }, glm::dvec3(-11.0, 22.0, 7.0), 3.0 },
  // A box turned 45 degrees about z (a cloud's bounds along its principal axis), half extents
  // 10 x 1 x 1 at (100, 0, 0): along its long axis 13 m out is 3 m off its end; 5 m along world
  // x is 5 / sqrt 2 across it, 5 / sqrt 2 - 1 off its side.
  { "TurnedBoxAlongItsAxis",
    { box(glm::dvec3(100.0, 0.0, 0.0), glm::dvec3(10.0, 1.0, 1.0), 45.0) },
    glm::dvec3(100.0 + 13.0 / std::sqrt(2.0), 13.0 / std::sqrt(2.0), 0.0),
    3.0 },
  { "TurnedBoxOffItsSide",
    { box(glm::dvec3(100.0, 0.0, 0.0), glm::dvec3(10.0, 1.0, 1.0), 45.0) },
    glm::dvec3(105.0, 0.0, 0.0),
    5.0 / std::sqrt(2.0) - 1.0 },
  // Two boxes: A at the origin, half 1; B at (10, 0, 0), half 5. From (7, 0, 0): A 6, B -2.
  { "InsideTheSecond",
    { box(glm::dvec3(0.0), glm::dvec3(1.0)), box(glm::dvec3(10.0, 0.0, 0.0), glm::dvec3(5.0)) },
    glm::dvec3(7.0, 0.0, 0.0),
    -2.0 },
  // Nearest by surface, not by centre: from (5, 0, 0) A's centre is 5 away (surface 4), B's
  // centre (20, 0, 0) is 15 away but its half extent 14 puts its face 1 away.
  { "NearestSurfaceNotNearestCentre",
    { box(glm::dvec3(0.0), glm::dvec3(1.0)), box(glm::dvec3(20.0, 0.0, 0.0), glm::dvec3(14.0)) },
    glm::dvec3(5.0, 0.0, 0.0),
    1.0 },
  // Overlapping boxes: the deepest penetration wins. From the origin: A -1, B (1, 0, 0) half 3: -2.
  { "OverlappingDeepestWins",
    { box(glm::dvec3(0.0), glm::dvec3(1.0)), box(glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(3.0)) },
    glm::dvec3(0.0),
    -2.0 },
  // A zero box is a point: the distance to its centre.
  { "ZeroBoxIsAPoint", { box(glm::dvec3(0.0), glm::dvec3(0.0)) }, glm::dvec3(1.0, 2.0, 2.0), 3.0 },
  // Earth-centred coordinates (metres, ~6.4e6 from the origin): a 2 km cube at (6378137, 0, 0),
  // the camera 1,500 m past its centre in x (500 m past the face) and 500 m along y (inside the
  // y slab): 500 m.
  { "EarthCentredCoordinates",
    { box(glm::dvec3(6378137.0, 0.0, 0.0), glm::dvec3(1000.0)) },
    glm::dvec3(6379637.0, 500.0, 0.0),
    500.0 },
};

std::string distanceCaseName(const testing::TestParamInfo<DistanceCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference,
  SignedDistanceTable,
  testing::ValuesIn(DISTANCE_CASES),
  distanceCaseName);

TEST(SignedDistanceToNearest, NoBoxesClassifiesAsOutside)
{
  const double d = signedDistanceToNearest(Boxes{}, glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_EQ(d, INF);
  EXPECT_EQ(classifyFlightSegment(d, 1000.0), FlightSegment::Outside);
  EXPECT_EQ(cloudlayer::flightSegmentAt(Boxes{}, glm::dvec3(0.0)), FlightSegment::Outside);
}

TEST(FlightSegmentAt, SegmentsAroundACloudsOwnBounds)
{
  // A cloud of three particles along x (radius 50 m): fitBounds holds every particle's sphere,
  // so the box spans x in [-250, 250], y and z in [-50, 50] (z from the builders' base centre).
  cloudlayer::Particles particles;
  for (float x : { -200.0f, 0.0f, 200.0f })
  {
    cloudlayer::Particle p;
    p.centre = glm::vec3(x, 0.0f, 0.0f);
    p.radiusM = 50.0f;
    particles.push_back(p);
  }
  const Boxes bounds = { cloudlayer::fitBounds(particles) };
  ASSERT_NEAR(signedDistanceToNearest(bounds, glm::dvec3(0.0)), -50.0, 1e-3);
  // With the default switch distance (200 m): along the cloud's length from 1 km out.
  struct Probe
  {
    double x;
    FlightSegment expected;
  };
  const Probe probes[] = {
    { 1000.0, FlightSegment::Outside },
    { 451.0, FlightSegment::Outside },  // 201 m from the end face
    { 449.0, FlightSegment::Approach }, // 199 m
    { 251.0, FlightSegment::Approach },
    { 249.0, FlightSegment::Inside },
    { 0.0, FlightSegment::Inside },
  };
  for (const Probe& p : probes)
  {
    EXPECT_EQ(cloudlayer::flightSegmentAt(bounds, glm::dvec3(p.x, 0.0, 0.0)), p.expected)
      << "x = " << p.x;
  }
  // A sphere bounds of the same cloud (radius 250) would call (240, 0, 60) inside; the box,
  // 10 m above its top face, calls it approach.
  EXPECT_EQ(
    cloudlayer::flightSegmentAt(bounds, glm::dvec3(240.0, 0.0, 60.0)), FlightSegment::Approach);
  EXPECT_EQ(cloudlayer::DEFAULT_SWITCH_DISTANCE_M, 200.0);
}

} // namespace
