#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/GeoFrame.h"

using cloudlayer::ecefToGeodetic;
using cloudlayer::GeodeticPosition;
using cloudlayer::geodeticToEcef;
using cloudlayer::GeoFrame;
using cloudlayer::normalizeLongitudeDeg;
using cloudlayer::transportDirection;

namespace
{
constexpr double DEG = std::numbers::pi / 180.0;
constexpr double NAN_D = std::numeric_limits<double>::quiet_NaN();
constexpr double INF_D = std::numeric_limits<double>::infinity();

// Longitude difference (degrees) on the circle, so -180 and 180 agree.
double longitudeDifferenceDeg(double a, double b)
{
  return std::abs(std::remainder(a - b, 360.0));
}

std::string describe(const GeodeticPosition& p)
{
  char buffer[120];
  std::snprintf(
    buffer, sizeof buffer, "lat %.10g lon %.10g h %.10g", p.latitudeDeg, p.longitudeDeg, p.heightM);
  return buffer;
}
} // namespace

// Geodetic -> ECEF -> geodetic. Tolerance 1e-9 degrees and 1e-6 m (GeographicLib's Reverse is
// exact to about 1e-15 relative). At an exact pole the longitude is undefined (the point is on
// the axis): there the ECEF position of the round trip is compared instead.
TEST(GeoFrame, GeodeticEcefRoundTripTable)
{
  constexpr double ANGLE_TOL_DEG = 1e-9;
  constexpr double HEIGHT_TOL_M = 1e-6;
  struct Case
  {
    GeodeticPosition in;
    double expectLongitudeDeg; // after normalisation to [-180, 180)
  };
  const Case cases[] = {
    { { 0.0, 0.0, 0.0 }, 0.0 },
    { { 0.0, 0.0, -400.0 }, 0.0 },
    { { 0.0, 90.0, 50000.0 }, 90.0 },
    { { 45.0, 7.5, 1000.0 }, 7.5 },
    { { -33.9, 151.2, 30.0 }, 151.2 },
    { { 39.742476, -105.1786, 1830.14 }, -105.1786 },
    { { 0.0, 180.0, 10000.0 }, -180.0 },
    { { 0.0, -180.0, 10000.0 }, -180.0 },
    { { 60.0, 179.9999999, 12000.0 }, 179.9999999 },
    { { -60.0, -179.9999999, 12000.0 }, -179.9999999 },
    { { 12.0, 540.0, 5000.0 }, -180.0 },
    { { 12.0, -190.0, 5000.0 }, 170.0 },
    { { 89.9999999, -179.5, 12000.0 }, -179.5 },
    { { -89.9999999, 33.0, -400.0 }, 33.0 },
    { { 89.0, 45.0, 50000.0 }, 45.0 },
    { { -1e-12, 1e-12, 0.0 }, 1e-12 },
    { { 90.0, 0.0, 0.0 }, NAN_D },       // pole: longitude undefined
    { { 90.0, 123.0, 50000.0 }, NAN_D }, // pole
    { { -90.0, -45.0, -400.0 }, NAN_D }, // pole
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(describe(c.in));
    const glm::dvec3 ecef = geodeticToEcef(c.in);
    const GeodeticPosition back = ecefToGeodetic(ecef);
    EXPECT_LE(std::abs(back.latitudeDeg - c.in.latitudeDeg), ANGLE_TOL_DEG);
    EXPECT_LE(std::abs(back.heightM - c.in.heightM), HEIGHT_TOL_M);
    EXPECT_GE(back.longitudeDeg, -180.0);
    EXPECT_LT(back.longitudeDeg, 180.0);
    if (std::abs(c.in.latitudeDeg) < 90.0)
    {
      EXPECT_LE(std::abs(back.longitudeDeg - c.expectLongitudeDeg), ANGLE_TOL_DEG);
    }
    EXPECT_LE(glm::distance(geodeticToEcef(back), ecef), HEIGHT_TOL_M);
  }
}

// Known ECEF points of WGS84 (a = 6378137 m, b = 6356752.314245 m).
TEST(GeoFrame, EcefOfKnownPoints)
{
  constexpr double TOL_M = 1e-6;
  constexpr double A = 6378137.0;
  constexpr double B = 6356752.314245179;
  const glm::dvec3 equator = geodeticToEcef({ 0.0, 0.0, 0.0 });
  EXPECT_NEAR(glm::distance(equator, glm::dvec3(A, 0.0, 0.0)), 0.0, TOL_M);
  const glm::dvec3 east = geodeticToEcef({ 0.0, 90.0, 100.0 });
  EXPECT_NEAR(glm::distance(east, glm::dvec3(0.0, A + 100.0, 0.0)), 0.0, TOL_M);
  const glm::dvec3 anti = geodeticToEcef({ 0.0, 180.0, 0.0 });
  EXPECT_NEAR(glm::distance(anti, glm::dvec3(-A, 0.0, 0.0)), 0.0, TOL_M);
  const glm::dvec3 south = geodeticToEcef({ -90.0, 77.0, -400.0 });
  EXPECT_NEAR(glm::distance(south, glm::dvec3(0.0, 0.0, -(B - 400.0))), 0.0, TOL_M);
}

TEST(GeoFrame, LongitudeNormalisationTable)
{
  struct Case
  {
    double in;
    double out;
  };
  const Case cases[] = {
    { 0.0, 0.0 },
    { 179.5, 179.5 },
    { 180.0, -180.0 },
    { -180.0, -180.0 },
    { 190.0, -170.0 },
    { -190.0, 170.0 },
    { 360.0, 0.0 },
    { 540.0, -180.0 },
    { -540.0, -180.0 },
    { 725.25, 5.25 },
    { 1.0e6, -80.0 },
    { -1.0e6, 80.0 },
  };
  for (const Case& c : cases)
  {
    EXPECT_EQ(normalizeLongitudeDeg(c.in), c.out) << c.in;
  }
  // -0 stays -0 (and is in range).
  EXPECT_TRUE(std::signbit(normalizeLongitudeDeg(-0.0)));
  EXPECT_EQ(GeoFrame({ 10.0, 180.0, 0.0 }).origin().longitudeDeg, -180.0);
}

// The ENU frame agrees with GeographicLib::LocalCartesian, tolerance 1e-6 m for points up to
// 500 km from the origin (both are exact rotations; rounding of ECEF is about 1e-9 m).
TEST(GeoFrame, MatchesGeographicLibLocalCartesian)
{
  constexpr double TOL_M = 1e-6;
  const GeodeticPosition origins[] = { { 45.0, 7.5, 1000.0 },
    { -33.9, 151.2, 30.0 },
    { 0.0, 180.0, 10000.0 },
    { 90.0, 30.0, 0.0 },
    { -90.0, -120.0, 500.0 } };
  const GeodeticPosition points[] = { { 46.0, 8.0, 3000.0 },
    { -34.0, 151.0, 0.0 },
    { 1.0, -179.0, 12000.0 },
    { 88.0, 100.0, 9000.0 },
    { -87.0, 10.0, 2000.0 } };
  for (const GeodeticPosition& o : origins)
  {
    const GeoFrame frame(o);
    const GeographicLib::LocalCartesian reference(o.latitudeDeg, o.longitudeDeg, o.heightM);
    for (const GeodeticPosition& p : points)
    {
      SCOPED_TRACE(describe(o) + " -> " + describe(p));
      glm::dvec3 expected(0.0);
      reference.Forward(
        p.latitudeDeg, p.longitudeDeg, p.heightM, expected.x, expected.y, expected.z);
      const glm::dvec3 enu = frame.geodeticToEnu(p);
      EXPECT_LE(glm::distance(enu, expected), TOL_M);
      // And back.
      const GeodeticPosition back = frame.enuToGeodetic(enu);
      EXPECT_LE(std::abs(back.latitudeDeg - p.latitudeDeg), 1e-9);
      EXPECT_LE(longitudeDifferenceDeg(back.longitudeDeg, p.longitudeDeg), 1e-9);
      EXPECT_LE(std::abs(back.heightM - p.heightM), 1e-6);
    }
  }
}

// At a pole the frame is GeographicLib's limit along the origin's meridian (GeoFrame.h):
// up = +-z, east along lon + 90, north along lon + 180 (north pole) or lon (south pole).
TEST(GeoFrame, PoleFrameFollowsTheLongitude)
{
  constexpr double TOL = 1e-15;
  for (const double lonDeg : { 0.0, 30.0, -120.0, 180.0 })
  {
    SCOPED_TRACE(lonDeg);
    const double c = std::cos(lonDeg * DEG);
    const double s = std::sin(lonDeg * DEG);
    const GeoFrame north({ 90.0, lonDeg, 0.0 });
    const glm::dmat3& n = north.enuToEcefRotation();
    EXPECT_LE(glm::distance(n[0], glm::dvec3(-s, c, 0.0)), TOL);
    EXPECT_LE(glm::distance(n[1], glm::dvec3(-c, -s, 0.0)), TOL);
    EXPECT_LE(glm::distance(n[2], glm::dvec3(0.0, 0.0, 1.0)), TOL);
    const GeoFrame south({ -90.0, lonDeg, 0.0 });
    const glm::dmat3& m = south.enuToEcefRotation();
    EXPECT_LE(glm::distance(m[0], glm::dvec3(-s, c, 0.0)), TOL);
    EXPECT_LE(glm::distance(m[1], glm::dvec3(c, s, 0.0)), TOL);
    EXPECT_LE(glm::distance(m[2], glm::dvec3(0.0, 0.0, -1.0)), TOL);
    // A point 10 km down the meridian lon + 180 from the north pole is 10 km "north".
    const glm::dvec3 enu = north.geodeticToEnu({ 90.0 - 10000.0 / 111694.0, lonDeg + 180.0, 0.0 });
    EXPECT_NEAR(enu.x, 0.0, 1e-6);
    EXPECT_NEAR(enu.y, 10000.0, 5.0);
  }
}

// Curvature: a point 100 km north of the origin at the same ellipsoidal height sits below the
// origin's horizontal plane. On the meridian's osculating circle (radius M + h, M the
// meridional radius of curvature) the drop is (M + h)(1 - cos(s / M)) ~ s^2 / (2 M), about
// 785 m at 45 degrees; the horizontal offset is (M + h) sin(s / M), M taken at the
// mid-latitude. Tolerance 0.1 m: the ellipsoid departs from that circle over 100 km
// (measured: 0.021 m at worst in this table). The ENU itself is compared with
// GeographicLib::LocalCartesian to 1e-6 m.
TEST(GeoFrame, HundredKilometresNorthDropsBelowTheFlatEarthPlane)
{
  constexpr double DISTANCE_M = 100000.0;
  constexpr double CURVATURE_TOL_M = 0.1;
  const GeographicLib::Geodesic& geodesic = GeographicLib::Geodesic::WGS84();
  const double a = geodesic.EquatorialRadius();
  const double f = geodesic.Flattening();
  const double e2 = f * (2.0 - f);
  struct Case
  {
    double latitudeDeg;
    double heightM;
  };
  const Case cases[] = { { 0.0, 0.0 },
    { 45.0, 0.0 },
    { 45.0, 10000.0 },
    { -30.0, 3000.0 },
    { 60.0, 0.0 },
    { -75.0, 12000.0 } };
  double worstDifferenceM = 0.0;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.latitudeDeg);
    // The point 100 km along the meridian (a geodesic) on the ellipsoid, at the same height.
    double lat2 = 0.0;
    double lon2 = 0.0;
    geodesic.Direct(c.latitudeDeg, 10.0, 0.0, DISTANCE_M, lat2, lon2);
    const GeoFrame frame({ c.latitudeDeg, 10.0, c.heightM });
    const glm::dvec3 enu = frame.geodeticToEnu({ lat2, lon2, c.heightM });

    // The radius of curvature at the mid-latitude, where the osculating circle fits best.
    const double sinMid = std::sin(0.5 * (c.latitudeDeg + lat2) * DEG);
    const double meridianRadiusM = a * (1.0 - e2) / std::pow(1.0 - e2 * sinMid * sinMid, 1.5);
    const double angle = DISTANCE_M / meridianRadiusM;
    const double expectedDropM = (meridianRadiusM + c.heightM) * (1.0 - std::cos(angle));
    const double expectedNorthM = (meridianRadiusM + c.heightM) * std::sin(angle);

    // Flat Earth would put it at (0, 100 km, 0).
    const double dropM = -enu.z;
    EXPECT_LE(std::abs(dropM - expectedDropM), CURVATURE_TOL_M)
      << "drop " << dropM << " expected " << expectedDropM;
    EXPECT_LE(std::abs(enu.y - expectedNorthM), CURVATURE_TOL_M);
    EXPECT_LE(std::abs(enu.x), 1e-6);
    worstDifferenceM = std::max(worstDifferenceM, std::abs(dropM - expectedDropM));

    const GeographicLib::LocalCartesian reference(c.latitudeDeg, 10.0, c.heightM);
    glm::dvec3 expected(0.0);
    reference.Forward(lat2, lon2, c.heightM, expected.x, expected.y, expected.z);
    EXPECT_LE(glm::distance(enu, expected), 1e-6);

    if (c.latitudeDeg == 45.0 && c.heightM == 0.0)
    {
      EXPECT_NEAR(dropM, 785.0, 1.0); // the figure
      std::printf("[ figures  ] 100 km north at 45 deg: drop %.3f m, expected %.3f m\n",
        dropM,
        expectedDropM);
    }
  }
  std::printf(
    "[ figures  ] curvature drop: worst |GeoFrame - (M+h)(1-cos(s/M))| %.3f m\n", worstDifferenceM);
}

// Directions carried between frames are rotated, not scaled: unit length to 1e-15, and a round
// trip gives the original back to 1e-15. The local vertical tilts by the angle between the
// normals: "up" at the origin seen 100 km north leans south by about 0.9 degrees.
TEST(GeoFrame, TransportedDirectionsKeepUnitLength)
{
  const GeoFrame frames[] = { GeoFrame({ 45.0, 7.5, 0.0 }),
    GeoFrame({ 45.9, 7.5, 0.0 }),
    GeoFrame({ 0.0, 180.0, 10000.0 }),
    GeoFrame({ 0.0, -179.0, 10000.0 }),
    GeoFrame({ 90.0, 0.0, 0.0 }),
    GeoFrame({ -90.0, 45.0, 0.0 }),
    GeoFrame({ -33.9, 151.2, 30.0 }) };
  const glm::dvec3 directions[] = { { 1.0, 0.0, 0.0 },
    { 0.0, 1.0, 0.0 },
    { 0.0, 0.0, 1.0 },
    glm::normalize(glm::dvec3(1.0, 2.0, 3.0)),
    glm::normalize(glm::dvec3(-0.3, 0.7, -0.2)) };
  double worstLengthError = 0.0;
  for (const GeoFrame& from : frames)
  {
    for (const GeoFrame& to : frames)
    {
      for (const glm::dvec3& d : directions)
      {
        const glm::dvec3 there = transportDirection(from, to, d);
        worstLengthError = std::max(worstLengthError, std::abs(glm::length(there) - 1.0));
        EXPECT_LE(glm::distance(transportDirection(to, from, there), d), 1e-15);
      }
    }
  }
  EXPECT_LE(worstLengthError, 1e-15);

  const glm::dvec3 up = transportDirection(frames[0], frames[1], { 0.0, 0.0, 1.0 });
  EXPECT_NEAR(std::asin(-up.y) / DEG, 0.9, 1e-9);
  EXPECT_NEAR(up.x, 0.0, 1e-15);
  // Across the antimeridian on the equator: east at 180, seen 1 degree further east (at -179),
  // rises above the horizon by 1 degree, with no turn to north or south.
  const glm::dvec3 east = transportDirection(frames[2], frames[3], { 1.0, 0.0, 0.0 });
  EXPECT_NEAR(east.x, std::cos(1.0 * DEG), 1e-15);
  EXPECT_NEAR(east.y, 0.0, 1e-15);
  EXPECT_NEAR(east.z, std::sin(1.0 * DEG), 1e-15);
}

TEST(GeoFrame, PointConversionsRoundTrip)
{
  const GeoFrame frame({ -60.0, 179.5, 2000.0 });
  const glm::dvec3 enu(12345.0, -6789.0, 321.0);
  EXPECT_LE(glm::distance(frame.ecefToEnu(frame.enuToEcef(enu)), enu), 1e-8);
  EXPECT_LE(glm::length(frame.ecefToEnu(frame.originEcefM())), 0.0);
  // Per-frame conversions do not throw: NaN in gives NaN out, never a plausible number.
  EXPECT_TRUE(std::isnan(frame.ecefToEnu(glm::dvec3(NAN_D, 0.0, 0.0)).x));
  EXPECT_FALSE(std::isfinite(frame.enuToEcef(glm::dvec3(0.0, INF_D, 0.0)).y));
}

TEST(GeoFrame, BadInputThrows)
{
  const GeodeticPosition bad[] = {
    { 90.0000001, 0.0, 0.0 },
    { -91.0, 0.0, 0.0 },
    { NAN_D, 0.0, 0.0 },
    { INF_D, 0.0, 0.0 },
    { 0.0, NAN_D, 0.0 },
    { 0.0, INF_D, 0.0 },
    { 0.0, -INF_D, 0.0 },
    { 0.0, 0.0, NAN_D },
    { 0.0, 0.0, INF_D },
    { 0.0, 0.0, -12000.1 },
    { 0.0, 0.0, 1.0e6 + 1.0 },
  };
  for (const GeodeticPosition& p : bad)
  {
    SCOPED_TRACE(describe(p));
    EXPECT_THROW(geodeticToEcef(p), cloudlayer::InputError);
    EXPECT_THROW(GeoFrame{ p }, cloudlayer::InputError);
    EXPECT_THROW(GeoFrame({ 0.0, 0.0, 0.0 }).geodeticToEnu(p), cloudlayer::InputError);
  }
  EXPECT_THROW(normalizeLongitudeDeg(NAN_D), cloudlayer::InputError);
  EXPECT_THROW(ecefToGeodetic(glm::dvec3(NAN_D, 0.0, 0.0)), cloudlayer::InputError);
  EXPECT_THROW(ecefToGeodetic(glm::dvec3(0.0, INF_D, 0.0)), cloudlayer::InputError);
  EXPECT_THROW(ecefToGeodetic(glm::dvec3(0.0, 0.0, 0.0)), cloudlayer::InputError); // centre
  EXPECT_THROW(ecefToGeodetic(glm::dvec3(4.0e7, 0.0, 0.0)), cloudlayer::InputError);
  EXPECT_THROW(
    GeoFrame({ 0.0, 0.0, 0.0 }).enuToGeodetic(glm::dvec3(0.0, 0.0, NAN_D)), cloudlayer::InputError);
  // Edges are in range.
  EXPECT_NO_THROW(geodeticToEcef({ 90.0, 0.0, cloudlayer::GEODETIC_MIN_HEIGHT_M }));
  EXPECT_NO_THROW(geodeticToEcef({ -90.0, 1e300, cloudlayer::GEODETIC_MAX_HEIGHT_M }));
}

TEST(GeoFrame, ErrorMessageSaysWhatWasExpected)
{
  try
  {
    geodeticToEcef({ 91.0, 0.0, 0.0 });
    FAIL() << "no throw";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_STREQ(e.what(),
      "error: geographic frame: latitude: expected degrees in [-90, 90], "
      "found 91");
  }
  try
  {
    geodeticToEcef({ 0.0, 0.0, NAN_D });
    FAIL() << "no throw";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_STREQ(e.what(),
      "error: geographic frame: height: expected metres in [-12000, 1e+06], "
      "found nan");
  }
}
