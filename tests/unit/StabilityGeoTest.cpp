// Issue #8 part 2, "hard cases stay numerically stable": the sun and moon, the geographic frame
// and the floating origin at the poles and the antimeridian and over long flights; the light
// reaching a cloud across sunset, in twilight and at night; cloud-field queries at time steps of
// zero and of hours. Each test is named by the property it keeps.
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudField.h"
#include "cloudlayer/CloudInstance.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/UtcTime.h"

namespace
{
using namespace cloudlayer;
constexpr double DEG = M_PI / 180.0;

bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

void expectSkyDirectionSane(const SkyDirection& d)
{
  ASSERT_TRUE(finite(d.enu));
  EXPECT_NEAR(glm::length(d.enu), 1.0, 1e-12);
  EXPECT_GE(d.azimuthDeg, 0.0);
  EXPECT_LT(d.azimuthDeg, 360.0);
  EXPECT_GE(d.elevationDeg, -90.0);
  EXPECT_LE(d.elevationDeg, 90.0);
  // The elevation is the up component of the direction (1e-9 degrees: double rounding of asin).
  EXPECT_NEAR(d.elevationDeg, std::asin(std::clamp(d.enu.z, -1.0, 1.0)) / DEG, 1e-9);
  EXPECT_TRUE(std::isfinite(d.apparentElevationDeg));
  EXPECT_TRUE(std::isfinite(d.distanceM));
  EXPECT_GT(d.distanceM, 0.0);
}

GeodeticPosition travel(const GeodeticPosition& from, double azimuthDeg, double distanceM)
{
  GeodeticPosition to = from;
  GeographicLib::Geodesic::WGS84().Direct(
    from.latitudeDeg, from.longitudeDeg, azimuthDeg, distanceM, to.latitudeDeg, to.longitudeDeg);
  return to;
}
} // namespace

// Observers at both poles and on the antimeridian (lon 180, -180, and a hair either side):
// sun and moon directions are finite unit vectors consistent with their elevations. At a pole
// the elevation does not depend on the longitude that picks the ENU frame (1e-9 degrees), and
// lon 180 and -180 are the same place (identical directions to 1e-12).
TEST(StabilityGeo, EphemerisFiniteAtPolesAndAntimeridian)
{
  const UtcTime utc =
    parseUtcTime("2024-03-20T03:06:00Z"); // near the equinox: sun on the horizon at the poles
  for (double lat : { 90.0, -90.0 })
  {
    const SunMoonPosition ref = sunAndMoonPosition(utc, { lat, 0.0, 0.0 });
    for (double lon : { -180.0, -90.0, 0.0, 45.0, 180.0 })
    {
      SCOPED_TRACE(testing::Message() << "lat " << lat << " lon " << lon);
      const SunMoonPosition p = sunAndMoonPosition(utc, { lat, lon, 0.0 });
      expectSkyDirectionSane(p.sun);
      expectSkyDirectionSane(p.moon);
      EXPECT_NEAR(p.sun.elevationDeg, ref.sun.elevationDeg, 1e-9);
      EXPECT_NEAR(p.moon.elevationDeg, ref.moon.elevationDeg, 1e-9);
      EXPECT_GE(p.moonIlluminatedFraction, 0.0);
      EXPECT_LE(p.moonIlluminatedFraction, 1.0);
    }
  }
  for (double lat : { 0.0, 65.0, -89.9999 })
  {
    const SunMoonPosition east = sunAndMoonPosition(utc, { lat, 180.0, 0.0 });
    const SunMoonPosition west = sunAndMoonPosition(utc, { lat, -180.0, 0.0 });
    EXPECT_LT(glm::length(east.sun.enu - west.sun.enu), 1e-12);
    EXPECT_LT(glm::length(east.moon.enu - west.moon.enu), 1e-12);
    // 1e-6 degrees of longitude either side (0.1 m at the equator): the sun moves by about that
    // much (the Earth turns 1e-6 degrees in 0.24 ms); asserted 1e-7 rad.
    const SunMoonPosition a = sunAndMoonPosition(utc, { lat, 180.0 - 1e-6, 0.0 });
    const SunMoonPosition b = sunAndMoonPosition(utc, { lat, -180.0 + 1e-6, 0.0 });
    expectSkyDirectionSane(a.sun);
    expectSkyDirectionSane(b.sun);
    EXPECT_LT(glm::length(a.sun.enu - b.sun.enu), 1e-7) << lat;
  }
}

// The sun over a whole day at a pole, in steps of a minute: direction finite and unit, the
// elevation continuous (under 0.01 degrees per minute: at a pole it changes only with the
// declination, about 0.0003 degrees per minute at the equinox).
TEST(StabilityGeo, EphemerisContinuousAtPoleOverADay)
{
  double previous = std::nan("");
  for (int minute = 0; minute < 24 * 60; minute += 1)
  {
    UtcTime utc = parseUtcTime("2024-03-20T00:00:00Z");
    utc.hour = minute / 60;
    utc.minute = minute % 60;
    const SunMoonPosition p = sunAndMoonPosition(utc, { 90.0, 0.0, 0.0 });
    ASSERT_NO_FATAL_FAILURE(expectSkyDirectionSane(p.sun));
    if (!std::isnan(previous))
    {
      ASSERT_LT(std::abs(p.sun.elevationDeg - previous), 0.01) << minute;
    }
    previous = p.sun.elevationDeg;
  }
}

// The ENU frame at both poles and on the antimeridian is an orthonormal rotation (1e-15), and an
// ENU point 10 km away survives the round trip through ECEF to 1e-8 m (double rounding at ECEF
// magnitudes: 6.4e6 m * 1e-16 per operation, a few dozen operations).
TEST(StabilityGeo, GeoFrameOrthonormalAtPolesAndAntimeridian)
{
  for (const GeodeticPosition& at : { GeodeticPosition{ 90.0, 0.0, 0.0 },
         GeodeticPosition{ -90.0, 123.0, 1000.0 },
         GeodeticPosition{ 0.0, 180.0, 0.0 },
         GeodeticPosition{ 52.0, -180.0, 11000.0 },
         GeodeticPosition{ 89.999999, 179.999999, 0.0 } })
  {
    const GeoFrame frame(at);
    const glm::dmat3 r = frame.enuToEcefRotation();
    const glm::dmat3 rtr = glm::transpose(r) * r;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        EXPECT_NEAR(rtr[i][j], i == j ? 1.0 : 0.0, 1e-15);
      }
    }
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-15);
    const glm::dvec3 p(7000.0, -7000.0, 500.0);
    EXPECT_LT(glm::length(frame.ecefToEnu(frame.enuToEcef(p)) - p), 1e-8);
    EXPECT_GE(frame.origin().longitudeDeg, -180.0);
    EXPECT_LT(frame.origin().longitudeDeg, 180.0);
  }
}

// A 500 km flight, frame by frame (250 m/s at 10 Hz, 2 km re-centre distance), once across the
// antimeridian at 60N and once over the north pole: after each update the camera's render
// position stays within the re-centre distance (plus one frame's travel), content 1 km from the
// camera has render coordinates under 3.1 km and round-trips through float within
// |c| * 2^-24 per axis (0.2 mm); the frame re-centres about every 2 km (250 +- 10 times).
// Measured on both flights: camera at most 1,978 m from the origin, near content 2,842 m,
// round trip 0.12 mm, 250 re-centres.
TEST(StabilityGeo, FloatingOriginStaysSmallOver500KmFlights)
{
  struct Flight
  {
    GeodeticPosition start;
    double azimuthDeg;
  };
  for (const Flight& flight :
    { Flight{ { 60.0, 178.5, 10000.0 }, 90.0 }, Flight{ { 88.0, 10.0, 10000.0 }, 0.0 } })
  {
    SCOPED_TRACE(testing::Message()
                 << "start " << flight.start.latitudeDeg << " " << flight.start.longitudeDeg);
    FloatingOrigin origin(flight.start);
    const double stepM = 25.0;
    double maxCamera = 0.0;
    double maxNear = 0.0;
    double maxRoundTrip = 0.0;
    for (int i = 1; i * stepM <= 500000.0; ++i)
    {
      const GeodeticPosition camera = travel(flight.start, flight.azimuthDeg, i * stepM);
      const glm::dvec3 cameraEcef = geodeticToEcef(camera);
      origin.update(cameraEcef);
      const glm::vec3 c = origin.toRender(cameraEcef);
      ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) << i;
      maxCamera = std::max(maxCamera, double(glm::length(c)));
      if (i % 97 == 0)
      {
        const GeoFrame local(camera);
        const glm::dvec3 nearEcef = local.enuToEcef({ 600.0, -800.0, 0.0 }); // 1 km away
        const glm::vec3 r = origin.toRender(nearEcef);
        maxNear = std::max(maxNear, double(glm::length(r)));
        const glm::dvec3 back = origin.fromRender(r);
        maxRoundTrip = std::max(maxRoundTrip, glm::length(back - nearEcef));
      }
    }
    EXPECT_LE(maxCamera, DEFAULT_RECENTRE_DISTANCE_M + stepM);
    EXPECT_LT(maxNear, DEFAULT_RECENTRE_DISTANCE_M + stepM + 1000.0 + 100.0);
    EXPECT_LT(maxRoundTrip, std::sqrt(3.0) * 3100.0 * std::ldexp(1.0, -24));
    EXPECT_NEAR(double(origin.rebaseCount()), 250.0, 10.0);
    EXPECT_GE(origin.frame().origin().longitudeDeg, -180.0);
    EXPECT_LT(origin.frame().origin().longitudeDeg, 180.0);
  }
}

// The light at a cloud as the sun sinks from 10 degrees to 20 below the horizon, in steps of
// 0.01 degrees, at altitudes from sea level to 30 km: finite, within [0, 1] (relative to the
// sun above the atmosphere: no light created), never increasing as the sun sinks (luminance,
// 1e-9 slack for table interpolation rounding), and continuous: no 0.01-degree step larger than
// 0.5% of the noon luminance at that altitude (measured largest: 0.05% at sea level to 0.19% at
// 30 km).
// Exactly at the horizon (elevation 0, zenith angle 90 degrees) it is finite too.
TEST(StabilityGeo, CloudLightAcrossSunsetFiniteMonotoneContinuous)
{
  const glm::dvec3 moonDown = direction(-60.0, 0.0);
  for (double altitude : { 0.0, 1000.0, 5000.0, 10000.0, 20000.0, 30000.0 })
  {
    SCOPED_TRACE(testing::Message() << "altitude " << altitude);
    const double noon =
      relativeLuminance(lightForCloud({ 0, 0, 1 }, moonDown, 0.0, altitude).direct);
    ASSERT_GT(noon, 0.5);
    double previous = 2.0;
    double maxStep = 0.0;
    for (int i = 1000; i >= -2000; --i)
    {
      const double elevation = i * 0.01;
      const CloudLight l = lightForCloud(direction(elevation, 250.0), moonDown, 0.0, altitude);
      ASSERT_TRUE(finite(l.direct)) << elevation;
      ASSERT_TRUE(finite(l.sky.fromAbove) && finite(l.sky.fromBelow) && finite(l.sky.meanRadiance));
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_GE(l.direct[c], 0.0) << elevation;
        ASSERT_LE(l.direct[c], 1.0) << elevation;
        ASSERT_GE(l.sky.fromAbove[c], 0.0) << elevation;
        ASSERT_GE(l.sky.fromBelow[c], 0.0) << elevation;
      }
      const double y = relativeLuminance(l.direct);
      ASSERT_LE(y, previous + 1e-9) << "elevation " << elevation;
      if (previous <= 1.0)
      {
        maxStep = std::max(maxStep, previous - y);
      }
      previous = y;
    }
    EXPECT_LT(maxStep, 0.005 * noon);
    EXPECT_EQ(previous, 0.0); // 20 degrees below: in the Earth's shadow even at 30 km
  }
}

// Twilight and night: the sun exactly on the horizon and far below it, with the moon full, half
// or new; and the sun exactly at the zenith and nadir. The source is the brighter body, every
// quantity finite and >= 0, and a moonless night keeps the night-sky floor (sky light > 0).
TEST(StabilityGeo, CloudLightTwilightAndNightFinite)
{
  for (double altitude : { 0.0, 2000.0, 12000.0 })
  {
    for (const glm::dvec3& sun : { glm::dvec3(1.0, 0.0, 0.0),
           glm::dvec3(0.0, 0.0, 1.0),
           glm::dvec3(0.0, 0.0, -1.0),
           direction(-6.0, 90.0),
           direction(-18.0, 90.0) })
    {
      for (double fraction : { 0.0, 0.5, 1.0 })
      {
        const CloudLight l = lightForCloud(sun, direction(40.0, 180.0), fraction, altitude);
        ASSERT_TRUE(finite(l.direct));
        ASSERT_TRUE(finite(l.directionToLight));
        EXPECT_NEAR(glm::length(l.directionToLight), 1.0, 1e-12);
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_GE(l.direct[c], 0.0);
          EXPECT_LE(l.direct[c], 1.0);
          EXPECT_GT(l.sky.fromAbove[c], 0.0); // at least the night-sky floor
        }
        if (sun.z <= -0.3)
        {
          // Deep night: the full moon lights the cloud, a new moon leaves sky light only.
          EXPECT_EQ(l.source, fraction > 0.0 ? LightSource::Moon : LightSource::None);
        }
      }
    }
  }
}

// Cloud-field queries with a time step of zero give the identical result (same ids, bitwise the
// same positions); after steps of one hour, a day and a year every cloud is finite, on its layer
// (height kept exactly) and keeps its id and builder seed, and after an hour a cell's cloud has
// moved by speed * dt within 0.1% (WindDrift.h: the speed is exact at the anchor's height, the
// layer's base, 1 - 3e-5 within 50 km; the geodesic measured on the ellipsoid's surface is
// shorter by h / R, 1.9e-4 at 1.2 km: measured -1.84e-4 to -1.97e-4).
TEST(StabilityGeo, CloudFieldTimeStepsOfZeroAndHours)
{
  CloudFieldLayer layer;
  layer.type = CloudType::CumulusMediocris;
  layer.coverage = 0.4;
  layer.baseMslM = 1200.0;
  layer.topMslM = 2400.0;
  layer.region = GeoCircle{ 60.0, 179.9, 15000.0 }; // on the antimeridian
  layer.wind = { 270.0, 15.0 };                     // from the west: blows across it
  layer.seed = 9;
  const CloudField field(layer);
  for (double t : { 0.0, 1234.5 })
  {
    const auto a = field.cloudsInRegion(t);
    const auto b = field.cloudsInRegion(t + 0.0);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 10u);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      ASSERT_EQ(a[i].cellId, b[i].cellId);
      ASSERT_EQ(a[i].ecefM, b[i].ecefM);
      ASSERT_EQ(a[i].yawDeg, b[i].yawDeg);
    }
  }
  const auto start = field.cloudsInRegion(0.0);
  for (double dt : { 3600.0, 86400.0, 3.15e7 })
  {
    SCOPED_TRACE(testing::Message() << "dt " << dt);
    const auto later = field.cloudsInRegion(dt);
    for (const FieldCloud& c : later)
    {
      ASSERT_TRUE(finite(c.ecefM));
      ASSERT_TRUE(std::isfinite(c.position.latitudeDeg) && std::isfinite(c.position.longitudeDeg));
      ASSERT_GE(c.position.heightM, layer.baseMslM);
      ASSERT_LE(c.position.heightM, layer.topMslM);
    }
    for (const FieldCloud& c : start)
    {
      const auto moved = field.cloudInCell(c.cellId, dt);
      ASSERT_TRUE(moved.has_value());
      EXPECT_EQ(moved->cellId, c.cellId);
      EXPECT_EQ(moved->build.seed, c.build.seed);
      EXPECT_EQ(moved->position.heightM, c.position.heightM);
      ASSERT_TRUE(finite(moved->ecefM));
      if (dt == 3600.0)
      {
        double s = 0.0;
        GeographicLib::Geodesic::WGS84().Inverse(c.position.latitudeDeg,
          c.position.longitudeDeg,
          moved->position.latitudeDeg,
          moved->position.longitudeDeg,
          s);
        EXPECT_NEAR(s, 15.0 * dt, 1e-3 * 15.0 * dt);
      }
    }
  }
}

// Clouds at altitude stay lit: for the sun from 5 degrees above to 8 below the sea-level
// horizon, the direct light never decreases with the cloud's altitude (less air above, and the
// Earth's shadow lower), sampled every 250 m from 0 to 30 km (1e-9 slack for interpolation).
TEST(StabilityGeo, CloudLightNonDecreasingWithAltitudeAroundSunset)
{
  const glm::dvec3 moonDown = direction(-60.0, 0.0);
  for (double elevation : { 5.0, 1.0, 0.0, -0.5, -1.0, -2.0, -4.0, -6.0, -8.0 })
  {
    double previous = 0.0;
    for (int i = 0; i <= 120; ++i)
    {
      const double altitude = 250.0 * i;
      const double y = relativeLuminance(
        lightForCloud(direction(elevation, 90.0), moonDown, 0.0, altitude).direct);
      ASSERT_TRUE(std::isfinite(y));
      ASSERT_GE(y, previous - 1e-9) << "elevation " << elevation << " altitude " << altitude;
      previous = y;
    }
    // At 30 km the horizon dips 5.6 degrees: with the sun 4 degrees down the ray grazes the
    // Earth at 14 km and the cloud is lit; 8 degrees down it is in the Earth's shadow.
    if (elevation == -4.0)
    {
      EXPECT_GT(previous, 0.0);
    }
    if (elevation == -8.0)
    {
      EXPECT_EQ(previous, 0.0);
    }
  }
}

// Time steps of zero and teleports for the floating origin: the same camera position twice
// never re-centres twice (the new origin holds the camera, height included), and a jump of
// 3,000 km in one frame (a reposition) re-centres once, after which the camera is at the
// render origin to 1e-6 m.
TEST(StabilityGeo, FloatingOriginZeroStepAndTeleport)
{
  FloatingOrigin origin({ 47.0, 8.0, 500.0 });
  const glm::dvec3 here = geodeticToEcef({ 47.0, 8.0, 500.0 });
  for (int i = 0; i < 10; ++i)
  {
    EXPECT_FALSE(origin.update(here).has_value());
  }
  EXPECT_EQ(origin.rebaseCount(), 0u);
  const glm::dvec3 far = geodeticToEcef({ -33.9, 151.2, 11000.0 });
  EXPECT_TRUE(origin.update(far).has_value());
  EXPECT_FALSE(origin.update(far).has_value());
  EXPECT_EQ(origin.rebaseCount(), 1u);
  EXPECT_LT(glm::length(glm::dvec3(origin.toRender(far))), 1e-6);
}

// After a 500 km flight across the antimeridian (floating origin re-centring every 2 km), the
// clouds within 6 km of the camera get render transforms with small translations (under
// 2 km + 6 km + 100 m of curvature and height), orthonormal float rotations (1e-6: float
// rounding), and a point 1 km up a cloud's axis lands where the double-precision ECEF chain puts
// it within 2 mm: the translation's rounding |c| 2^-24 per axis (0.84 mm for |c| 8.1 km, all
// three axes), the rotation's 6e-8 over 1 km (0.06 mm) and the float sum's own rounding
// (0.24 mm).
TEST(StabilityGeo, CloudTransformsStaySmallAfterA500KmFlight)
{
  const GeodeticPosition start{ 52.0, 176.0, 3000.0 };
  FloatingOrigin origin(start);
  GeodeticPosition camera = start;
  for (int i = 1; i * 100.0 <= 500000.0; ++i)
  {
    camera = travel(start, 80.0, i * 100.0);
    camera.heightM = 3000.0;
    origin.update(geodeticToEcef(camera));
  }
  ASSERT_LT(camera.longitudeDeg, 0.0); // crossed the antimeridian
  CloudFieldLayer layer;
  layer.type = CloudType::CumulusHumilis;
  layer.coverage = 0.5;
  layer.baseMslM = 1000.0;
  layer.topMslM = 2000.0;
  layer.region = AroundObserver{ 50000.0 };
  layer.seed = 3;
  const CloudField field(layer);
  const auto clouds = field.cloudsNear(camera, 6000.0, 0.0);
  ASSERT_GT(clouds.size(), 3u);
  for (const FieldCloud& c : clouds)
  {
    const CloudRenderTransform t = renderTransform(c, origin);
    ASSERT_EQ(t.rebaseCount, origin.rebaseCount());
    EXPECT_LT(glm::length(t.translationM), 2000.0f + 6000.0f + 100.0f);
    const glm::mat3 rtr = glm::transpose(t.rotation) * t.rotation;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        EXPECT_NEAR(rtr[i][j], i == j ? 1.0f : 0.0f, 1e-6f);
      }
    }
    const glm::dvec3 upEcef = c.ecefM + c.cloudToEcef * glm::dvec3(0.0, 0.0, 1000.0);
    const glm::dvec3 exact = origin.frame().ecefToEnu(upEcef);
    const glm::vec3 got = t.apply({ 0.0f, 0.0f, 1000.0f });
    EXPECT_LT(glm::length(glm::dvec3(got) - exact), 2e-3);
  }
}

// An observer exactly at either pole and exactly on the antimeridian: the clouds around it are
// finite, within the query radius (geodesic, 1e-6 m), unique by id, and the same observer given
// as lon 180 and lon -180 gets the identical set.
TEST(StabilityGeo, CloudFieldAroundObserverAtPolesAndAntimeridian)
{
  CloudFieldLayer layer;
  layer.type = CloudType::CumulusHumilis;
  layer.coverage = 0.5;
  layer.baseMslM = 800.0;
  layer.topMslM = 1600.0;
  layer.region = AroundObserver{ 20000.0 };
  layer.seed = 5;
  const CloudField field(layer);
  for (const GeodeticPosition& observer : { GeodeticPosition{ 90.0, 0.0, 1000.0 },
         GeodeticPosition{ -90.0, 37.0, 1000.0 },
         GeodeticPosition{ 10.0, 180.0, 1000.0 } })
  {
    SCOPED_TRACE(
      testing::Message() << "observer " << observer.latitudeDeg << " " << observer.longitudeDeg);
    const auto clouds = field.cloudsNear(observer, 10000.0, 0.0);
    ASSERT_GT(clouds.size(), 3u);
    std::set<std::int64_t> ids;
    for (const FieldCloud& c : clouds)
    {
      ASSERT_TRUE(finite(c.ecefM));
      double s = 0.0;
      GeographicLib::Geodesic::WGS84().Inverse(observer.latitudeDeg,
        observer.longitudeDeg,
        c.position.latitudeDeg,
        c.position.longitudeDeg,
        s);
      EXPECT_LE(s, 10000.0 + 1e-6);
      EXPECT_TRUE(ids.insert(c.cellId).second);
    }
    if (observer.longitudeDeg == 180.0)
    {
      GeodeticPosition west = observer;
      west.longitudeDeg = -180.0;
      const auto again = field.cloudsNear(west, 10000.0, 0.0);
      ASSERT_EQ(again.size(), clouds.size());
      for (std::size_t i = 0; i < clouds.size(); ++i)
      {
        EXPECT_EQ(again[i].cellId, clouds[i].cellId);
        EXPECT_EQ(again[i].ecefM, clouds[i].ecefM);
      }
    }
  }
}
