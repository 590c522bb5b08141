#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/StandardAtmosphere.h"

using cloudlayer::EphemerisOptions;
using cloudlayer::GeodeticObserver;
using cloudlayer::parseUtcTime;
using cloudlayer::SkyDirection;
using cloudlayer::sunAndMoonPosition;
using cloudlayer::SunMoonPosition;

namespace
{
constexpr double DEG = std::numbers::pi / 180.0;

struct SpaCase
{
  const char* utc;
  double latitudeDeg;
  double longitudeDeg;
  double heightM;
  double pressureHpa;
  double temperatureC;
  double deltaTS;
  double azimuthDeg;           // SPA topocentric azimuth (from north, clockwise)
  double elevationDeg;         // SPA e0: topocentric elevation without refraction
  double apparentElevationDeg; // SPA e: with refraction
  const char* where;
};

SunMoonPosition compute(const char* utc, double lat, double lon, double h,
  const EphemerisOptions& options = {})
{
  return sunAndMoonPosition(parseUtcTime(utc), GeodeticObserver{ lat, lon, h }, options);
}

EphemerisOptions weather(double pressureHpa, double temperatureC, double deltaTS)
{
  EphemerisOptions o;
  o.pressureHpa = pressureHpa;
  o.temperatureC = temperatureC;
  o.deltaTS = deltaTS;
  return o;
}

// Angle between two directions (degrees); NaN compares false, so checks written `< tol` fail.
double separationDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) / DEG;
}

double azimuthDifferenceDeg(double a, double b)
{
  return std::remainder(a - b, 360.0);
}

// The direction's parts agree with one another, and none is NaN.
void expectConsistent(const SkyDirection& d, const char* what)
{
  EXPECT_TRUE(d.azimuthDeg >= 0.0 && d.azimuthDeg < 360.0) << what << " " << d.azimuthDeg;
  EXPECT_TRUE(d.elevationDeg >= -90.0 && d.elevationDeg <= 90.0) << what << " " << d.elevationDeg;
  EXPECT_TRUE(d.apparentElevationDeg >= d.elevationDeg && d.apparentElevationDeg <= 90.0)
    << what << " " << d.apparentElevationDeg;
  EXPECT_NEAR(glm::length(d.enu), 1.0, 1e-12) << what;
  const double az = d.azimuthDeg * DEG;
  const double el = d.elevationDeg * DEG;
  const glm::dvec3 fromAngles{ std::cos(el) * std::sin(az), std::cos(el) * std::cos(az),
    std::sin(el) };
  EXPECT_LT(glm::length(d.enu - fromAngles), 1e-12) << what;
}
} // namespace

// The sun against NREL's SPA (Reda & Andreas 2004, NREL/TP-560-34302). Row 1 is SPA's own
// example (the paper's Table A5.1: zenith 50.11162 with refraction, azimuth 194.34024). The other
// rows are SPA as published, run for this table through pvlib 0.x's faithful port
// (pvlib/spa.py, which reproduces row 1 to 1e-8 degrees), with the ΔT, pressure and temperature
// given here. Tolerance 0.001 degrees on azimuth, elevation and apparent elevation; measured
// differences are under 0.00021 degrees (part of it diurnal aberration, which SPA omits).
TEST(Ephemeris, SunMatchesSpaReferenceTable)
{
  const SpaCase cases[] = {
    { "2003-10-17T19:30:30Z", 39.742476, -105.1786, 1830.14, 820, 11, 67, 194.34024, 39.87205,
      39.88838, "SPA paper example (Golden, Colorado)" },
    { "1950-06-21T12:00:00Z", 51.4769, -0.0005, 46, 1013.25, 15, 29.2, 179.25093, 61.96786,
      61.97672, "Greenwich, 1950 June solstice noon" },
    { "1950-01-01T00:00:00Z", -33.9249, 18.4241, 10, 1013, 20, 29.0, 161.13019, -30.59344,
      -30.59344, "Cape Town, 1950 New Year, night" },
    { "2100-12-21T00:00:00Z", -33.8688, 151.2093, 58, 1006, 22, 202.7, 74.47518, 63.24052,
      63.24866, "Sydney, 2100 December solstice" },
    { "2100-03-20T15:00:00Z", 19.4326, -99.1332, 2240, 775, 18, 202.3, 102.62645, 31.86260,
      31.88279, "Mexico City, 2100" },
    { "2024-07-01T00:00:00Z", -17.7134, 180.0, 10, 1012, 26, 69.2, 1.36839, 49.18733, 49.20116,
      "Fiji, antimeridian, lon 180" },
    { "2024-07-01T00:00:00Z", -17.7134, -180.0, 10, 1012, 26, 69.2, 1.36839, 49.18733, 49.20116,
      "Fiji, antimeridian, lon -180" },
    { "2024-06-20T20:51:00Z", 90.0, 0.0, 0, 1013.25, -1, 69.2, 312.30364, 23.43603, 23.47627,
      "North pole, June solstice" },
    { "2024-12-21T09:21:00Z", -90.0, 45.0, 2835, 681, -28, 69.2, 354.30909, 23.43611, 23.46613,
      "South pole station, December solstice" },
    { "2024-03-20T09:00:00Z", 31.5, 35.5, -430, 1065, 20, 69.2, 158.95407, 56.81177, 56.82302,
      "Dead Sea shore, -430 m" },
    { "2024-09-22T17:00:00Z", 40.0, -100.0, 20000, 55.29, -56.5, 69.2, 146.45739, 44.72927,
      44.73049, "20 km over Kansas" },
    { "2024-03-20T06:12:00Z", 0.0, 0.0, 0, 1010, 28, 69.2, 89.94895, 1.15241, 1.47955,
      "Gulf of Guinea, just after sunrise" },
    { "2024-03-20T06:05:00Z", 0.0, 0.0, 0, 1010, 28, 69.2, 89.95088, -0.59795, -0.05456,
      "Gulf of Guinea, sunrise: refracted above the horizon" },
    { "2024-03-20T06:04:00Z", 0.0, 0.0, 0, 1010, 28, 69.2, 89.95115, -0.84800, -0.84800,
      "Gulf of Guinea, below SPA's refraction cut-off" },
    { "2024-12-21T12:00:00Z", 78.2232, 15.6267, 10, 1000, -15, 69.2, 195.03910, -12.09153,
      -12.09153, "Longyearbyen, polar night" },
    { "1987-02-28T03:15:00Z", -41.2865, 174.7762, 20, 1015, 17, 55.3, 301.36359, 41.36925,
      41.38804, "Wellington" },
    { "2061-07-28T18:00:00Z", 64.1466, -21.9426, 30, 1005, 12, 95.0, 256.95612, 27.00287,
      27.03538, "Reykjavik, midsummer evening" },
  };
  for (const SpaCase& c : cases)
  {
    const SunMoonPosition r = compute(c.utc, c.latitudeDeg, c.longitudeDeg, c.heightM,
      weather(c.pressureHpa, c.temperatureC, c.deltaTS));
    EXPECT_LT(std::abs(azimuthDifferenceDeg(r.sun.azimuthDeg, c.azimuthDeg)), 0.001) << c.where;
    EXPECT_LT(std::abs(r.sun.elevationDeg - c.elevationDeg), 0.001) << c.where;
    EXPECT_LT(std::abs(r.sun.apparentElevationDeg - c.apparentElevationDeg), 0.001) << c.where;
    expectConsistent(r.sun, c.where);
    expectConsistent(r.moon, c.where);
  }
}

// The paper's example in its own terms: topocentric zenith with refraction 50.11162 degrees.
TEST(Ephemeris, SpaPaperExample)
{
  const SunMoonPosition r =
    compute("2003-10-17T19:30:30Z", 39.742476, -105.1786, 1830.14, weather(820, 11, 67));
  EXPECT_LT(std::abs(90.0 - r.sun.apparentElevationDeg - 50.11162), 0.001);
  EXPECT_LT(std::abs(r.sun.azimuthDeg - 194.34024), 0.001);
  EXPECT_EQ(r.deltaTS, 67.0);
  EXPECT_EQ(r.pressureHpa, 820.0);
  EXPECT_EQ(r.temperatureC, 11.0);
  EXPECT_NEAR(r.sun.distanceM / 149597870700.0, 0.9965, 0.0001); // SPA's R = 0.996542 au
}

// Rows known without any ephemeris. At an equinox the sun's declination is 0, so at either pole
// its elevation is 0 less the solar parallax (8.8", 0.0024 degrees). At a solstice it is the
// obliquity of the ecliptic, 23.4361 degrees for 2024 (IAU 2006: 84381.406" - 46.836769" per
// century) within the nutation in obliquity (9.2"), less the parallax. Instants: USNO, to the
// minute (the declination moves 0.0003 degrees a minute at an equinox). Tolerance 0.005 degrees.
TEST(Ephemeris, SunAtThePolesAtEquinoxAndSolstice)
{
  for (const double lon : { 0.0, 123.0 })
  {
    EXPECT_NEAR(compute("2024-03-20T03:06:00Z", 90.0, lon, 0.0).sun.elevationDeg, -0.0024, 0.005);
    EXPECT_NEAR(compute("2024-03-20T03:06:00Z", -90.0, lon, 0.0).sun.elevationDeg, -0.0024, 0.005);
  }
  EXPECT_NEAR(compute("2024-06-20T20:51:00Z", 90.0, 0.0, 0.0).sun.elevationDeg, 23.4337, 0.005);
  EXPECT_NEAR(compute("2024-12-21T09:20:00Z", -90.0, 0.0, 0.0).sun.elevationDeg, 23.4337, 0.005);
}

// At a pole the position does not depend on the longitude, only the frame does: GeographicLib's
// north at (90, lon) points along the meridian lon + 180, at (-90, lon) along lon, so the
// azimuth turns by +lon at the north pole and by -lon at the south pole.
TEST(Ephemeris, PolesUseGeographicLibsFrameAtTheLongitude)
{
  const char* utc = "2024-06-01T05:00:00Z";
  for (const double lat : { 90.0, -90.0 })
  {
    const SunMoonPosition base = compute(utc, lat, 0.0, 0.0);
    for (const double lon : { -180.0, -135.0, -90.0, 30.0, 90.0, 180.0 })
    {
      const SunMoonPosition r = compute(utc, lat, lon, 0.0);
      expectConsistent(r.sun, "pole sun");
      expectConsistent(r.moon, "pole moon");
      EXPECT_NEAR(r.sun.elevationDeg, base.sun.elevationDeg, 1e-9);
      EXPECT_NEAR(r.moon.elevationDeg, base.moon.elevationDeg, 1e-9);
      const double turn = lat > 0 ? lon : -lon;
      EXPECT_NEAR(azimuthDifferenceDeg(r.sun.azimuthDeg, base.sun.azimuthDeg + turn), 0.0, 1e-7)
        << lat << " " << lon;
      EXPECT_NEAR(azimuthDifferenceDeg(r.moon.azimuthDeg, base.moon.azimuthDeg + turn), 0.0, 1e-7)
        << lat << " " << lon;
    }
  }
}

TEST(Ephemeris, AntimeridianIsOneMeridian)
{
  for (const double lat : { -60.0, 0.0, 65.0 })
  {
    const SunMoonPosition east = compute("2024-01-01T00:00:00Z", lat, 180.0, 100.0);
    const SunMoonPosition west = compute("2024-01-01T00:00:00Z", lat, -180.0, 100.0);
    EXPECT_LT(separationDeg(east.sun.enu, west.sun.enu), 1e-9);
    EXPECT_LT(separationDeg(east.moon.enu, west.moon.enu), 1e-9);
    EXPECT_NEAR(azimuthDifferenceDeg(east.sun.azimuthDeg, west.sun.azimuthDeg), 0.0, 1e-9);
  }
}

// Walks the observer to the sub-solar point: the sun at the zenith has a finite azimuth.
TEST(Ephemeris, SunOverheadHasNoNaN)
{
  const cloudlayer::UtcTime utc = parseUtcTime("2024-04-15T12:00:00Z");
  GeodeticObserver o{ 10.0, 0.0, 0.0 };
  SunMoonPosition r = sunAndMoonPosition(utc, o);
  for (int i = 0; i < 8 && r.sun.elevationDeg < 90.0 - 1e-10; ++i)
  {
    const double offDeg = 90.0 - r.sun.elevationDeg;
    o.latitudeDeg += offDeg * std::cos(r.sun.azimuthDeg * DEG);
    o.longitudeDeg += offDeg * std::sin(r.sun.azimuthDeg * DEG) / std::cos(o.latitudeDeg * DEG);
    r = sunAndMoonPosition(utc, o);
  }
  EXPECT_GT(r.sun.elevationDeg, 90.0 - 1e-8);
  expectConsistent(r.sun, "overhead");
  EXPECT_NEAR(r.sun.enu.z, 1.0, 1e-15);
}

TEST(Ephemeris, HeightsFromBelowSeaLevelToTheStratosphere)
{
  for (const double h : { -2000.0, -400.0, 0.0, 1000.0, 11000.0, 20000.0, 50000.0 })
  {
    const SunMoonPosition r = compute("2024-09-22T17:00:00Z", 40.0, -100.0, h);
    expectConsistent(r.sun, "height");
    expectConsistent(r.moon, "height");
    const cloudlayer::AtmosphereState isa = cloudlayer::standardAtmosphere(h);
    EXPECT_EQ(r.pressureHpa, isa.pressureHpa) << h;
    EXPECT_EQ(r.temperatureC, isa.temperatureC) << h;
  }
  // Climbing 20 km barely moves the sun (parallax 0.0024 degrees at most) but does the moon.
  const SunMoonPosition low = compute("2024-09-22T17:00:00Z", 40.0, -100.0, 0.0);
  const SunMoonPosition high = compute("2024-09-22T17:00:00Z", 40.0, -100.0, 20000.0);
  EXPECT_LT(separationDeg(low.sun.enu, high.sun.enu), 1e-5);
  EXPECT_GT(separationDeg(low.moon.enu, high.moon.enu), 1e-4);
  EXPECT_LT(separationDeg(low.moon.enu, high.moon.enu), 0.01);
}

TEST(Ephemeris, DefaultsAreTheDocumentedModels)
{
  const cloudlayer::UtcTime utc = parseUtcTime("2003-10-17T19:30:30Z");
  const SunMoonPosition r =
    sunAndMoonPosition(utc, GeodeticObserver{ 39.742476, -105.1786, 1830.14 });
  EXPECT_NEAR(r.deltaTS, 64.184, 1e-9); // 32.184 s + 32 leap seconds
  const cloudlayer::AtmosphereState isa = cloudlayer::standardAtmosphere(1830.14);
  EXPECT_EQ(r.pressureHpa, isa.pressureHpa);
  EXPECT_EQ(r.temperatureC, isa.temperatureC);
  // ΔT 64.184 s instead of SPA's 67 s moves the sun by 0.0001 degrees: still SPA's answer.
  EXPECT_LT(std::abs(r.sun.azimuthDeg - 194.34024), 0.001);
  EXPECT_LT(std::abs(r.sun.elevationDeg - 39.87205), 0.001);

  EphemerisOptions o;
  o.dut1S = 0.4;
  EXPECT_NEAR(sunAndMoonPosition(utc, GeodeticObserver{ 0.0, 0.0, 0.0 }, o).deltaTS,
    64.184 - 0.4, 1e-9);
}

// UT1 = UTC + dut1: with ΔT fixed, dut1 = 0.5 s is the same instant as half a second later.
TEST(Ephemeris, Dut1ShiftsEarthRotation)
{
  EphemerisOptions shifted;
  shifted.dut1S = 0.5;
  shifted.deltaTS = 69.0;
  EphemerisOptions later;
  later.deltaTS = 69.0;
  const SunMoonPosition a = compute("2024-05-05T05:05:05Z", 45.0, 7.0, 300.0, shifted);
  const SunMoonPosition b = compute("2024-05-05T05:05:05.5Z", 45.0, 7.0, 300.0, later);
  EXPECT_LT(separationDeg(a.sun.enu, b.sun.enu), 1e-9);
  EXPECT_LT(separationDeg(a.moon.enu, b.moon.enu), 1e-9);
  // And one second of UT1 is 0.004 degrees of the sun's daily path.
  const SunMoonPosition c = compute("2024-05-05T05:05:06.5Z", 45.0, 7.0, 300.0, later);
  EXPECT_NEAR(separationDeg(b.sun.enu, c.sun.enu), 0.0042, 0.0005);
}

// New and full moon instants: USNO "Phases of the Moon" 2024, to the minute; 1950 and 2100 from
// PyEphem 4.1.4. At syzygy the phase angle is at most the moon's ecliptic latitude (5.3 degrees)
// plus its parallax (1 degree): fraction <= 0.004 at new moon, >= 0.996 at full moon; at first
// quarter 0.5 within 0.015 (the sun's finite distance and the parallax, 1.7 degrees).
TEST(Ephemeris, MoonPhases)
{
  const char* newMoons[] = { "2024-01-11T11:57:00Z", "2024-04-08T18:21:00Z",
    "2100-01-10T12:55:00Z" };
  const char* fullMoons[] = { "2024-01-25T17:54:00Z", "2024-03-25T07:00:00Z",
    "1950-01-04T07:48:00Z" };
  for (const char* utc : newMoons)
  {
    const double f = compute(utc, 51.4769, -0.0005, 46.0).moonIlluminatedFraction;
    EXPECT_TRUE(f >= 0.0 && f < 0.004) << utc << " " << f;
  }
  for (const char* utc : fullMoons)
  {
    const double f = compute(utc, 51.4769, -0.0005, 46.0).moonIlluminatedFraction;
    EXPECT_TRUE(f > 0.996 && f <= 1.0) << utc << " " << f;
  }
  EXPECT_NEAR(compute("2024-01-18T03:53:00Z", 51.4769, -0.0005, 46.0).moonIlluminatedFraction,
    0.5, 0.015);
}

// The total solar eclipse of 2024-04-08 at its point of greatest eclipse (NASA/Espenak: 25.29 N,
// 104.14 W, sun altitude 69.8 degrees; greatest eclipse near 18:17 UT). The sun and moon centres
// must be within 0.005 degrees: totality there needs them within the difference of the two
// radii (0.016 degrees), and this checks the moon's topocentric parallax (0.9 degrees) too.
TEST(Ephemeris, TotalSolarEclipse2024)
{
  const SunMoonPosition r = compute("2024-04-08T18:17:20Z", 25.29, -104.1383, 0.0);
  EXPECT_LT(separationDeg(r.sun.enu, r.moon.enu), 0.005);
  EXPECT_NEAR(r.sun.elevationDeg, 69.8, 0.1);
  EXPECT_LT(r.moonIlluminatedFraction, 1e-4);
  // The same instant from the geocentre's side of the Earth, 3000 km away: a partial eclipse.
  const SunMoonPosition away = compute("2024-04-08T18:17:20Z", 50.0, -104.1383, 0.0);
  EXPECT_GT(separationDeg(away.sun.enu, away.moon.enu), 0.3);
}

// A moon transit and a moonrise at Greenwich (51.4769 N, 0.0005 W, 46 m), from PyEphem 4.1.4
// (libastro, an independent lunar theory) with no refraction: transit at 21:11:33 UT, altitude
// 59.5014 degrees; rise of the centre at 12:56:19 UT, azimuth 53.0622 degrees. Over 3000 random
// times and places in 1950-2100 the two theories agree within 0.0031 degrees; tolerance here
// 0.01 degrees (Moon98 is good to about 10").
TEST(Ephemeris, MoonTransitAndRiseAtGreenwich)
{
  EphemerisOptions o;
  o.deltaTS = 69.184;
  const SunMoonPosition transit = compute("2024-03-20T21:11:33Z", 51.4769, -0.0005, 46.0, o);
  EXPECT_NEAR(transit.moon.elevationDeg, 59.5014, 0.01);
  EXPECT_NEAR(azimuthDifferenceDeg(transit.moon.azimuthDeg, 180.0), 0.0, 0.01);
  const SunMoonPosition rise = compute("2024-03-20T12:56:19Z", 51.4769, -0.0005, 46.0, o);
  EXPECT_NEAR(rise.moon.elevationDeg, 0.0, 0.01);
  EXPECT_NEAR(rise.moon.azimuthDeg, 53.0622, 0.01);
  // Perigee and apogee bound the distance (356,400 to 406,700 km from the geocentre).
  EXPECT_GT(transit.moon.distanceM, 350.0e6);
  EXPECT_LT(transit.moon.distanceM, 410.0e6);
}

TEST(Ephemeris, RejectsInputOutsideItsRange)
{
  const cloudlayer::UtcTime utc = parseUtcTime("2024-01-01T00:00:00Z");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const GeodeticObserver bad[] = { { 91.0, 0.0, 0.0 }, { -90.5, 0.0, 0.0 }, { nan, 0.0, 0.0 },
    { 0.0, 200.0, 0.0 }, { 0.0, -180.1, 0.0 }, { 0.0, nan, 0.0 }, { 0.0, 0.0, -2001.0 },
    { 0.0, 0.0, 50001.0 }, { 0.0, 0.0, nan } };
  for (const GeodeticObserver& o : bad)
  {
    EXPECT_THROW(sunAndMoonPosition(utc, o), cloudlayer::InputError)
      << o.latitudeDeg << " " << o.longitudeDeg << " " << o.heightM;
  }
  try
  {
    sunAndMoonPosition(utc, GeodeticObserver{ 91.0, 0.0, 0.0 });
    FAIL() << "no throw";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_STREQ(
      e.what(), "error: sun and moon: latitude: expected degrees in [-90, 90], found 91");
  }

  const GeodeticObserver here{ 0.0, 0.0, 0.0 };
  EphemerisOptions o;
  o.dut1S = 121.0;
  EXPECT_THROW(sunAndMoonPosition(utc, here, o), cloudlayer::InputError);
  o = {};
  o.deltaTS = nan;
  EXPECT_THROW(sunAndMoonPosition(utc, here, o), cloudlayer::InputError);
  o = {};
  o.pressureHpa = -1.0;
  EXPECT_THROW(sunAndMoonPosition(utc, here, o), cloudlayer::InputError);
  o = {};
  o.temperatureC = 61.0;
  EXPECT_THROW(sunAndMoonPosition(utc, here, o), cloudlayer::InputError);
  cloudlayer::UtcTime feb30 = utc;
  feb30.month = 2;
  feb30.day = 30;
  EXPECT_THROW(sunAndMoonPosition(feb30, here), cloudlayer::InputError);
}

// No air, no refraction; the moon is refracted by the same formula as the sun.
TEST(Ephemeris, RefractionUsesTheGivenWeather)
{
  const SunMoonPosition vacuum =
    compute("2003-10-17T19:30:30Z", 39.742476, -105.1786, 1830.14, weather(0, 11, 67));
  EXPECT_EQ(vacuum.sun.apparentElevationDeg, vacuum.sun.elevationDeg);
  EXPECT_EQ(vacuum.moon.apparentElevationDeg, vacuum.moon.elevationDeg);
  const SunMoonPosition air =
    compute("2003-10-17T19:30:30Z", 39.742476, -105.1786, 1830.14, weather(820, 11, 67));
  EXPECT_GT(air.moon.apparentElevationDeg, air.moon.elevationDeg); // moon at 5 degrees
  EXPECT_EQ(air.sun.elevationDeg, vacuum.sun.elevationDeg);
}
