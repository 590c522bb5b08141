#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/GeoFrame.h"

using cloudlayer::decideRecentre;
using cloudlayer::DEFAULT_RECENTRE_DISTANCE_M;
using cloudlayer::FloatingOrigin;
using cloudlayer::GeodeticPosition;
using cloudlayer::geodeticToEcef;
using cloudlayer::GeoFrame;
using cloudlayer::RecentreDecision;
using cloudlayer::RenderRebase;

namespace
{
constexpr double NAN_D = std::numeric_limits<double>::quiet_NaN();
constexpr double INF_D = std::numeric_limits<double>::infinity();

// The world error of handing ECEF point `p` to the GPU: float render position back to ECEF.
double renderErrorM(const FloatingOrigin& origin, const glm::dvec3& p)
{
  return glm::distance(origin.fromRender(origin.toRender(p)), p);
}

// Points within 1 km of the camera (offsets in the camera's own ENU frame, metres).
constexpr glm::dvec3 NEAR_OFFSETS_M[] = { { 0.0, 0.0, 0.0 },
  { 1000.0, 0.0, 0.0 },
  { -1000.0, 0.0, 0.0 },
  { 0.0, 1000.0, 0.0 },
  { 0.0, -1000.0, 0.0 },
  { 0.0, 0.0, 1000.0 },
  { 0.0, 0.0, -1000.0 },
  { 577.0, -577.0, 577.0 },
  { -123.4, 456.7, -89.1 },
  { 3.3, -7.7, 1.1 } };
} // namespace

TEST(FloatingOrigin, DecisionTable)
{
  const GeodeticPosition origin{ 47.0, 8.0, 1000.0 };
  const GeoFrame frame(origin);
  struct Case
  {
    glm::dvec3 cameraEnuM;
    double distanceM;
    bool recentre;
  };
  const Case cases[] = {
    { { 0.0, 0.0, 0.0 }, DEFAULT_RECENTRE_DISTANCE_M, false },
    { { 1999.0, 0.0, 0.0 }, DEFAULT_RECENTRE_DISTANCE_M, false },
    { { 2001.0, 0.0, 0.0 }, DEFAULT_RECENTRE_DISTANCE_M, true },
    { { 0.0, -1500.0, 1500.0 }, DEFAULT_RECENTRE_DISTANCE_M, true }, // 2121 m, diagonally
    { { 0.0, 0.0, 2500.0 }, DEFAULT_RECENTRE_DISTANCE_M, true },     // a climb counts too
    { { 400.0, 0.0, 0.0 }, 500.0, false },
    { { 600.0, 0.0, 0.0 }, 500.0, true },
    { { 90000.0, 0.0, 0.0 }, cloudlayer::MAX_RECENTRE_DISTANCE_M, false },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.cameraEnuM.x + c.cameraEnuM.y + c.cameraEnuM.z);
    const glm::dvec3 camera = frame.enuToEcef(c.cameraEnuM);
    const RecentreDecision d = decideRecentre(origin, camera, c.distanceM);
    EXPECT_EQ(d.recentre, c.recentre);
    // The new origin is the camera (height included) when re-centring, else the old origin.
    const glm::dvec3 expected = c.recentre ? camera : frame.originEcefM();
    EXPECT_LE(glm::distance(geodeticToEcef(d.newOrigin), expected), 1e-6);
    // Deciding again from the new origin never re-centres at once.
    EXPECT_FALSE(decideRecentre(d.newOrigin, camera, c.distanceM).recentre);
  }
  // Across the antimeridian the new origin's longitude is normalised.
  const GeodeticPosition east{ 0.0, 179.99, 0.0 };
  const RecentreDecision d = decideRecentre(east, geodeticToEcef({ 0.0, -179.98, 0.0 }));
  EXPECT_TRUE(d.recentre);
  EXPECT_NEAR(d.newOrigin.longitudeDeg, -179.98, 1e-9);
}

// A 500 km flight sampled every 100 m at 10 km height, with the default 2 km re-centring, on
// three great circles: up the antimeridian, across it at 60 N, and over the north pole.
// Tolerances: near the camera (within 1 km) the float render position, converted back to ECEF
// in double, is within 1 cm of the true position (float spacing predicts 0.2 mm); with the
// origin left where the flight began (500 km away at the end) the same measure exceeds 1 cm
// (spacing 3.1 cm there). Each rebase changes no point's world position by more than 1 mm,
// both recomputed from ECEF and carried from old render coordinates by RenderRebase.
TEST(FloatingOrigin, FiveHundredKilometreFlightKeepsSubCentimetrePrecision)
{
  constexpr double FLIGHT_M = 500000.0;
  constexpr double STEP_M = 100.0;
  constexpr double HEIGHT_M = 10000.0;
  constexpr double NEAR_TOL_M = 0.01;
  constexpr double REBASE_TOL_M = 0.001;
  enum Kind
  {
    Along,
    Across,
    OverPole
  };
  struct Path
  {
    Kind kind;
    const char* name;
    double latitudeDeg;
    double longitudeDeg;
    double azimuthDeg;
  };
  const Path paths[] = {
    { Along, "along the antimeridian", -2.25, 180.0, 0.0 },
    { Across, "across the antimeridian", 60.0, 176.0, 90.0 },
    { OverPole, "over the north pole", 88.2, 30.0, 0.0 },
  };
  const GeographicLib::Geodesic& geodesic = GeographicLib::Geodesic::WGS84();
  double worstRecentred = 0.0;
  double worstFixed = 0.0;
  double worstRebase = 0.0;
  double worstCarried = 0.0;
  for (const Path& path : paths)
  {
    SCOPED_TRACE(path.name);
    const GeographicLib::GeodesicLine line =
      geodesic.Line(path.latitudeDeg, path.longitudeDeg, path.azimuthDeg);
    const GeodeticPosition start{ path.latitudeDeg, path.longitudeDeg, HEIGHT_M };
    FloatingOrigin moving(start);
    const FloatingOrigin fixed(start); // never updated
    double pathRecentred = 0.0;
    double pathFixed = 0.0;
    bool crossedAntimeridian = false;
    double maxLatitudeDeg = -90.0;
    double maxAntimeridianDistanceDeg = 0.0;
    double previousLongitudeDeg = path.longitudeDeg;
    const int steps = static_cast<int>(FLIGHT_M / STEP_M);
    for (int i = 0; i <= steps; ++i)
    {
      double lat = 0.0;
      double lon = 0.0;
      line.Position(STEP_M * i, lat, lon);
      crossedAntimeridian |= lon * previousLongitudeDeg < 0.0 && std::abs(lon) > 90.0;
      previousLongitudeDeg = lon;
      maxLatitudeDeg = std::max(maxLatitudeDeg, lat);
      maxAntimeridianDistanceDeg = std::max(maxAntimeridianDistanceDeg, 180.0 - std::abs(lon));
      const GeoFrame cameraFrame({ lat, lon, HEIGHT_M });
      const glm::dvec3 camera = cameraFrame.originEcefM();

      const FloatingOrigin before = moving;
      const std::optional<RenderRebase> rebase = moving.update(camera);
      EXPECT_LE(glm::length(glm::dvec3(moving.toRender(camera))), DEFAULT_RECENTRE_DISTANCE_M);
      for (const glm::dvec3& offset : NEAR_OFFSETS_M)
      {
        const glm::dvec3 p = cameraFrame.enuToEcef(offset);
        const double e = renderErrorM(moving, p);
        pathRecentred = std::max(pathRecentred, e);
        pathFixed = std::max(pathFixed, renderErrorM(fixed, p));
        if (rebase)
        {
          // World position before and after the rebase, each through its own float frame.
          const glm::dvec3 old = before.fromRender(before.toRender(p));
          worstRebase =
            std::max(worstRebase, glm::distance(moving.fromRender(moving.toRender(p)), old));
          // Old render coordinates carried into the new frame, then rounded to float again.
          const glm::vec3 carried(rebase->applyToPoint(glm::dvec3(before.toRender(p))));
          worstCarried = std::max(worstCarried, glm::distance(moving.fromRender(carried), old));
        }
      }
    }
    EXPECT_LT(pathRecentred, NEAR_TOL_M);
    EXPECT_GT(pathFixed, NEAR_TOL_M); // the contrast: a fixed origin is not good enough
    // One rebase about every 2 km of flight.
    EXPECT_GE(moving.rebaseCount(), 200u);
    EXPECT_LE(moving.rebaseCount(), 260u);
    // Each path does what its name says.
    switch (path.kind)
    {
      case Along:
        EXPECT_LE(maxAntimeridianDistanceDeg, 1e-9);
        break;
      case Across:
        EXPECT_TRUE(crossedAntimeridian);
        break;
      case OverPole:
        EXPECT_GT(maxLatitudeDeg, 89.9991);              // a sample within 100 m of the pole
        EXPECT_NEAR(previousLongitudeDeg, -150.0, 1e-6); // down the far meridian
        break;
    }
    worstRecentred = std::max(worstRecentred, pathRecentred);
    worstFixed = std::max(worstFixed, pathFixed);
    std::printf("[ figures  ] %s: %llu rebases, worst near-camera error %.3f mm re-centred, "
                "%.1f mm fixed origin\n",
      path.name,
      static_cast<unsigned long long>(moving.rebaseCount()),
      pathRecentred * 1e3,
      pathFixed * 1e3);
  }
  EXPECT_LT(worstRebase, REBASE_TOL_M);
  EXPECT_LT(worstCarried, REBASE_TOL_M);
  std::printf("[ figures  ] worst re-centred %.3f mm, fixed %.1f mm, rebase %.4f mm, carried "
              "%.4f mm\n",
    worstRecentred * 1e3,
    worstFixed * 1e3,
    worstRebase * 1e3,
    worstCarried * 1e3);
}

// The render frame is the origin's ENU frame: x east, y north, z up, directions rotated.
TEST(FloatingOrigin, RenderFrameIsTheOriginsEnu)
{
  const FloatingOrigin origin({ -33.9, 151.2, 30.0 });
  const GeoFrame& frame = origin.frame();
  const glm::dvec3 p = frame.enuToEcef({ 100.0, -200.0, 300.0 });
  const glm::vec3 r = origin.toRender(p);
  EXPECT_NEAR(r.x, 100.0f, 1e-4f);
  EXPECT_NEAR(r.y, -200.0f, 1e-4f);
  EXPECT_NEAR(r.z, 300.0f, 1e-4f);
  const glm::dvec3 upEcef = frame.enuToEcefDirection({ 0.0, 0.0, 1.0 });
  const glm::vec3 up = origin.toRenderDirection(upEcef);
  EXPECT_NEAR(up.z, 1.0f, 1e-7f);
  EXPECT_LE(glm::distance(origin.fromRenderDirection(up), upEcef), 1e-7);
  EXPECT_EQ(origin.rebaseCount(), 0u);
  EXPECT_EQ(origin.recentreDistanceM(), DEFAULT_RECENTRE_DISTANCE_M);
}

// A rebase over the pole, where east and north swing by 180 degrees: directions carried by
// RenderRebase match those recomputed from ECEF.
TEST(FloatingOrigin, RebaseCarriesDirectionsOverThePole)
{
  FloatingOrigin origin({ 89.99, 0.0, 5000.0 });
  const glm::dvec3 camera = geodeticToEcef({ 89.99, 180.0, 5000.0 }); // 2.2 km away, over the pole
  const glm::dvec3 directionEcef = glm::normalize(glm::dvec3(0.3, -0.4, 0.5));
  const glm::dvec3 old(origin.toRenderDirection(directionEcef));
  const std::optional<RenderRebase> rebase = origin.update(camera);
  ASSERT_TRUE(rebase.has_value());
  EXPECT_LE(glm::distance(
              rebase->applyToDirection(old), glm::dvec3(origin.toRenderDirection(directionEcef))),
    1e-6);
  EXPECT_FALSE(origin.update(camera).has_value());
  EXPECT_EQ(origin.rebaseCount(), 1u);
}

TEST(FloatingOrigin, BadInputThrows)
{
  const GeodeticPosition origin{ 10.0, 20.0, 0.0 };
  const glm::dvec3 camera = geodeticToEcef(origin);
  for (const double d : { 0.0, -1.0, NAN_D, INF_D, cloudlayer::MAX_RECENTRE_DISTANCE_M + 1.0 })
  {
    SCOPED_TRACE(d);
    EXPECT_THROW(FloatingOrigin(origin, d), cloudlayer::InputError);
    EXPECT_THROW(decideRecentre(origin, camera, d), cloudlayer::InputError);
  }
  EXPECT_THROW(FloatingOrigin({ 91.0, 0.0, 0.0 }), cloudlayer::InputError);
  EXPECT_THROW(decideRecentre({ NAN_D, 0.0, 0.0 }, camera), cloudlayer::InputError);
  FloatingOrigin moving(origin);
  // A bad camera throws even when it would not cause a re-centre, and leaves the frame as is.
  for (const glm::dvec3& bad : { glm::dvec3(NAN_D, camera.y, camera.z),
         glm::dvec3(camera.x, INF_D, camera.z),
         glm::dvec3(0.0),
         glm::dvec3(1.0e8, 0.0, 0.0) })
  {
    EXPECT_THROW(moving.update(bad), cloudlayer::InputError);
    EXPECT_THROW(decideRecentre(origin, bad), cloudlayer::InputError);
  }
  EXPECT_EQ(moving.rebaseCount(), 0u);
  try
  {
    FloatingOrigin(origin, -5.0);
    FAIL() << "no throw";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_STREQ(e.what(),
      "error: floating origin: re-centre distance: expected metres in "
      "(0, 100000], found -5");
  }
}

// A pinned origin height (FlownScene: z = 0 is the ground): the origin moves under the camera
// and keeps its height; the distance compared is the one at that height, so a camera 11 km up
// does not re-centre at once (the unpinned rule would, 11 km > 2 km), and after a re-centre the
// camera sits straight above the origin (x = y = 0 to rounding, z = its height above it).
TEST(FloatingOrigin, PinnedHeightKeepsTheOriginOnItsSurface)
{
  const GeodeticPosition ground{ 88.0, -30.0, 0.0 };
  FloatingOrigin origin = FloatingOrigin::pinnedHeight(ground, 20000.0);
  ASSERT_TRUE(origin.pinnedHeightM().has_value());
  const GeoFrame frame(ground);
  EXPECT_FALSE(origin.update(frame.enuToEcef({ 0.0, 0.0, 11000.0 })).has_value());
  EXPECT_FALSE(origin.update(frame.enuToEcef({ 0.0, 19990.0, 11000.0 })).has_value());
  const glm::dvec3 camera = frame.enuToEcef({ 0.0, 20050.0, 11000.0 });
  const auto rebase = origin.update(camera);
  ASSERT_TRUE(rebase.has_value());
  EXPECT_DOUBLE_EQ(origin.frame().origin().heightM, 0.0);
  const glm::vec3 c = origin.toRender(camera);
  EXPECT_NEAR(c.x, 0.0, 1e-3);
  EXPECT_NEAR(c.y, 0.0, 1e-3);
  // Height above the new origin: the camera's ellipsoidal height (11 km, less the curvature
  // drop of 20 km, 31 m, on the old frame's up).
  EXPECT_NEAR(c.z, cloudlayer::ecefToGeodetic(camera).heightM, 1e-3);
  EXPECT_FALSE(origin.update(camera).has_value()); // no second re-centre
  // The same decision as a pure function.
  const RecentreDecision d =
    cloudlayer::decideRecentreAtHeight(ground, camera, 20000.0, ground.heightM);
  EXPECT_TRUE(d.recentre);
  EXPECT_DOUBLE_EQ(d.newOrigin.heightM, 0.0);
  EXPECT_THROW(cloudlayer::decideRecentreAtHeight(ground, camera, 20000.0, NAN_D),
    cloudlayer::InputError);
  EXPECT_THROW(FloatingOrigin::pinnedHeight({ 0.0, 0.0, 2.0e6 }, 1000.0), cloudlayer::InputError);
}

// 500 km over the north pole at 11 km, pinned at sea level, re-centring every 20 km
// (FlownScene's default), 25 m a frame: the camera's render position stays within 20 km
// horizontally plus its height, so points within 1 km of it round-trip through float within
// 2^-24 * 32 km * sqrt(3) = 3.3 mm (sub-centimetre); measured below.
TEST(FloatingOrigin, PinnedFiveHundredKilometrePolarFlightKeepsSubCentimetrePrecision)
{
  const GeodeticPosition start{ 88.0, -30.0, 11000.0 };
  FloatingOrigin origin =
    FloatingOrigin::pinnedHeight({ start.latitudeDeg, start.longitudeDeg, 0.0 }, 20000.0);
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  double worstError = 0.0;
  double worstCamera = 0.0;
  for (int i = 0; i * 25.0 <= 500000.0; ++i)
  {
    GeodeticPosition at = start;
    g.Direct(start.latitudeDeg, start.longitudeDeg, 0.0, i * 25.0, at.latitudeDeg, at.longitudeDeg);
    const glm::dvec3 camera = geodeticToEcef(at);
    origin.update(camera);
    worstCamera = std::max(worstCamera, double(glm::length(origin.toRender(camera))));
    if (i % 50 == 0)
    {
      const GeoFrame local(at);
      for (const glm::dvec3& offset : NEAR_OFFSETS_M)
      {
        worstError = std::max(worstError, renderErrorM(origin, local.enuToEcef(offset)));
      }
    }
  }
  EXPECT_LT(worstCamera, std::hypot(20025.0, 11100.0));
  EXPECT_LT(worstError, 0.0033);
  EXPECT_EQ(origin.rebaseCount(), 24u); // 500 km / 20 km, less the start
  std::printf("pinned polar 500 km: camera <= %.0f m from the origin, near error <= %.2f mm\n",
    worstCamera, worstError * 1000.0);
}
