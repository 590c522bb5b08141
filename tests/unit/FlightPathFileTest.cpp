// Unit tests of cloudlayer/FlightPathFile.h: the flight-path file format, its exact error lines,
// the writer's round trip, and every shipped path in config/paths.
#include "cloudlayer/FlightPathFile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/UtcTime.h"

namespace
{

// The shipped configuration (this file is tests/unit/*.cpp).
const std::filesystem::path CONFIG_DIR =
  std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "config";

using cloudlayer::AttitudeMode;
using cloudlayer::ConfigDocument;
using cloudlayer::FlightPathFile;

FlightPathFile read(std::string_view text)
{
  return cloudlayer::readFlightPath(ConfigDocument::parse(text, "p.toml").root());
}

std::string errorOf(std::string_view text)
{
  try
  {
    read(text);
  }
  catch (const cloudlayer::InputError& e)
  {
    return e.what();
  }
  return "no error";
}

constexpr std::string_view TWO = R"(description = "two"
[[waypoints]]
time_s = 0
lat_deg = 47.0
lon_deg = 8
alt_msl_m = 1200

[[waypoints]]
time_s = 60.5
lat_deg = 47.1
lon_deg = 8.2
alt_msl_m = 1500.25
)";

TEST(FlightPathFile, ReadsWaypointsAndTheDefaultAttitude)
{
  const FlightPathFile f = read(TWO);
  EXPECT_EQ(f.description, "two");
  ASSERT_EQ(f.waypoints.size(), 2u);
  EXPECT_EQ(f.waypoints[1].timeS, 60.5);
  EXPECT_EQ(f.waypoints[1].latitudeDeg, 47.1);
  EXPECT_EQ(f.waypoints[0].longitudeDeg, 8.0); // an integer is a number
  EXPECT_EQ(f.waypoints[1].altitudeMslM, 1500.25);
  EXPECT_EQ(f.waypoints[0].attitude.mode, AttitudeMode::AlongPath);
}

TEST(FlightPathFile, ReadsExplicitAndLookAtAttitudes)
{
  const FlightPathFile f = read(R"([[waypoints]]
time_s = 0
lat_deg = 47.0
lon_deg = 8
alt_msl_m = 1200
heading_deg = 270
roll_deg = -10
[[waypoints]]
time_s = 10
lat_deg = 47.01
lon_deg = 8
alt_msl_m = 1200
look_at = { lat_deg = 46.5, lon_deg = 7.9, alt_msl_m = 4158 }
)");
  EXPECT_EQ(f.description, "");
  EXPECT_EQ(f.waypoints[0].attitude.mode, AttitudeMode::Explicit);
  EXPECT_EQ(f.waypoints[0].attitude.headingDeg, 270.0);
  EXPECT_EQ(f.waypoints[0].attitude.pitchDeg, 0.0); // documented default
  EXPECT_EQ(f.waypoints[0].attitude.rollDeg, -10.0);
  EXPECT_EQ(f.waypoints[1].attitude.mode, AttitudeMode::LookAt);
  EXPECT_EQ(f.waypoints[1].attitude.target.latitudeDeg, 46.5);
  EXPECT_EQ(f.waypoints[1].attitude.target.heightM, 4158.0);
}

// Exact error lines: FILE:LINE:COL: error: KEY.PATH: expected ..., found ... at the value.
struct BadFile
{
  const char* name;
  const char* text;
  const char* expected;
};

void PrintTo(const BadFile& c, std::ostream* os)
{
  *os << c.name;
}

class BadFlightPathFiles : public testing::TestWithParam<BadFile>
{
};

TEST_P(BadFlightPathFiles, GiveOneLineAtTheValue)
{
  EXPECT_EQ(errorOf(GetParam().text), GetParam().expected);
}

const BadFile BAD_FILES[] = {
  { "TimeNotIncreasing",
    "[[waypoints]]\ntime_s = 10\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n",
    "p.toml:7:10: error: waypoints[1].time_s: expected a time after waypoint 0's (10 s), found 5" },
  { "LatitudeOutOfRange",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 91\nlon_deg = 0\nalt_msl_m = 0\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n",
    "p.toml:3:11: error: waypoints[0].lat_deg: expected a number in [-90, 90] (degrees), found "
    "91" },
  { "AltitudeAString",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = \"high\"\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n",
    "p.toml:5:13: error: waypoints[0].alt_msl_m: expected a number in [-12000, 1e+06] (metres), "
    "found the string \"high\"" },
  { "MissingLongitude",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nalt_msl_m = 0\n",
    "p.toml:6:1: error: waypoints[1].lon_deg: expected a finite number (degrees), found nothing "
    "(lon_deg is required)" },
  { "PitchWithoutHeading",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\npitch_deg = 5\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n",
    "p.toml:6:13: error: waypoints[0].pitch_deg: expected heading_deg with it (pitch_deg and "
    "roll_deg belong to an explicit attitude), found pitch_deg without heading_deg" },
  { "RollOutOfRange",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\nheading_deg = 0\n"
    "roll_deg = 181\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n",
    "p.toml:7:12: error: waypoints[0].roll_deg: expected a number in [-180, 180] (degrees), found "
    "181" },
  { "LookAtTargetLatitude",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\n"
    "look_at = { lat_deg = -95, lon_deg = 0, alt_msl_m = 0 }\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n",
    "p.toml:6:23: error: waypoints[0].look_at.lat_deg: expected a number in [-90, 90] (degrees), "
    "found -95" },
  { "LookAtItself",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\n"
    "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n"
    "look_at = { lat_deg = 0, lon_deg = 1, alt_msl_m = 0.5 }\n",
    "p.toml:11:11: error: waypoints[1].look_at: expected a target at least 1 m from the "
    "waypoint, found 0.5 m" },
  { "OneWaypoint",
    "[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\n",
    "p.toml:1:1: error: waypoints: expected an array of at least 2 tables ([[waypoints]] "
    "sections), found an array of 1 value" },
};

std::string badFileName(const testing::TestParamInfo<BadFile>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, BadFlightPathFiles, testing::ValuesIn(BAD_FILES), badFileName);

TEST(FlightPathFile, RefusesUnknownKeysAndTwoAttitudes)
{
  const std::string typo =
    errorOf("[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl = 0\n"
            "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n");
  EXPECT_EQ(typo.rfind("p.toml:5:1: error: waypoints[0].alt_msl: expected a known key", 0), 0u)
    << typo;
  EXPECT_NE(typo.find("alt_msl_m"), std::string::npos) << typo;
  const std::string both =
    errorOf("[[waypoints]]\ntime_s = 0\nlat_deg = 0\nlon_deg = 0\nalt_msl_m = 0\nheading_deg = 0\n"
            "look_at = { lat_deg = 1, lon_deg = 0, alt_msl_m = 0 }\n"
            "[[waypoints]]\ntime_s = 5\nlat_deg = 0\nlon_deg = 1\nalt_msl_m = 0\n");
  EXPECT_EQ(both.rfind("p.toml:7:", 0), 0u) << both;
  EXPECT_NE(both.find("heading_deg"), std::string::npos) << both;
  EXPECT_NE(both.find("look_at"), std::string::npos) << both;
  const std::string topLevel = errorOf(std::string("speed = 3\n") + std::string(TWO));
  EXPECT_EQ(topLevel.rfind("p.toml:1:1: error: speed: expected a known key", 0), 0u) << topLevel;
}

TEST(FlightPathFile, WriterRoundTripsExactly)
{
  FlightPathFile f;
  f.description = "a \"quoted\" path\\";
  cloudlayer::Waypoint a;
  a.timeS = 0.1;
  a.latitudeDeg = 47.357021024948125;
  a.longitudeDeg = -179.99999999999997;
  a.altitudeMslM = 1557.3229640994218;
  cloudlayer::Waypoint b = a;
  b.timeS = 20.0 / 3.0;
  b.latitudeDeg = 1.0 / 3.0;
  b.attitude.mode = AttitudeMode::Explicit;
  b.attitude.headingDeg = 1e-7;
  b.attitude.pitchDeg = -89.5;
  b.attitude.rollDeg = 180.0;
  cloudlayer::Waypoint c = b;
  c.timeS = 1e4;
  c.attitude.mode = AttitudeMode::LookAt;
  c.attitude.target = { -16.83, -179.98, 1100.0 };
  f.waypoints = { a, b, c };
  const FlightPathFile back = read(cloudlayer::formatFlightPath(f));
  EXPECT_EQ(back.description, f.description);
  ASSERT_EQ(back.waypoints.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
  {
    const cloudlayer::Waypoint& x = f.waypoints[i];
    const cloudlayer::Waypoint& y = back.waypoints[i];
    EXPECT_EQ(x.timeS, y.timeS);
    EXPECT_EQ(x.latitudeDeg, y.latitudeDeg);
    EXPECT_EQ(x.longitudeDeg, y.longitudeDeg);
    EXPECT_EQ(x.altitudeMslM, y.altitudeMslM);
    EXPECT_EQ(x.attitude.mode, y.attitude.mode);
  }
  EXPECT_EQ(back.waypoints[1].attitude.headingDeg, 1e-7);
  EXPECT_EQ(back.waypoints[1].attitude.rollDeg, 180.0);
  EXPECT_EQ(back.waypoints[2].attitude.target.longitudeDeg, -179.98);
  // Nothing invalid is written.
  f.waypoints[1].timeS = 0.0;
  EXPECT_THROW(cloudlayer::formatFlightPath(f), cloudlayer::InputError);
}

// ---- the shipped paths ------------------------------------------------------------------------

const std::filesystem::path PATHS = CONFIG_DIR / "paths";

TEST(ShippedFlightPaths, EveryFileParsesAndFlies)
{
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(PATHS))
  {
    if (entry.path().extension() == ".toml")
    {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 4u);
  for (const auto& file : files)
  {
    SCOPED_TRACE(file.string());
    const FlightPathFile f = cloudlayer::loadFlightPathFile(file);
    EXPECT_FALSE(f.description.empty());
    const cloudlayer::FlightPath path(f.waypoints);
    // Flown once a second: finite poses, a believable aircraft (ground speed under 300 m/s).
    for (double t = path.startTimeS(); t <= path.endTimeS(); t += 1.0)
    {
      const cloudlayer::FlightPose pose = path.sample(t);
      ASSERT_TRUE(std::isfinite(pose.positionEcefM.x) && std::isfinite(pose.forwardEcef.x)) << t;
      EXPECT_LT(pose.groundSpeedMps, 300.0) << t;
    }
  }
}

TEST(ShippedFlightPaths, PolarCrossingGoesOverThePole)
{
  const cloudlayer::FlightPath path(
    cloudlayer::loadFlightPathFile(PATHS / "polar_crossing.toml").waypoints);
  double maxLatitude = -90.0;
  for (double t = path.startTimeS(); t <= path.endTimeS(); t += 0.5)
  {
    maxLatitude = std::max(maxLatitude, path.sample(t).position.latitudeDeg);
  }
  EXPECT_GT(maxLatitude, 89.999); // 250 m/s * 0.5 s from the pole is 0.0011 degree
}

TEST(ShippedFlightPaths, AntimeridianCrossingTakesTheShortWay)
{
  const cloudlayer::FlightPath path(
    cloudlayer::loadFlightPathFile(PATHS / "antimeridian_crossing.toml").waypoints);
  EXPECT_LT(path.totalLengthM(), 100e3); // 69 km, not 40,000 km
  bool east = false;
  bool west = false;
  for (double t = path.startTimeS(); t <= path.endTimeS(); t += 1.0)
  {
    const double lon = path.sample(t).position.longitudeDeg;
    EXPECT_GT(std::abs(lon), 179.0) << t;
    east = east || lon > 0.0;
    west = west || lon < 0.0;
  }
  EXPECT_TRUE(east && west);
}

TEST(ShippedFlightPaths, SunriseClimbFacesTheRisingSun)
{
  // At the time the file names, seen from its first explicit waypoint, the sun is on the horizon
  // (apparent elevation within 1 degree) and the camera's heading points at it (within 1 degree).
  const FlightPathFile f = cloudlayer::loadFlightPathFile(PATHS / "sunrise_climb.toml");
  const auto it = std::find_if(f.waypoints.begin(),
    f.waypoints.end(),
    [](const cloudlayer::Waypoint& w) { return w.attitude.mode == AttitudeMode::Explicit; });
  ASSERT_NE(it, f.waypoints.end());
  const cloudlayer::SunMoonPosition sky =
    cloudlayer::sunAndMoonPosition(cloudlayer::parseUtcTime("2026-12-21T07:15:00Z"),
      { it->latitudeDeg, it->longitudeDeg, it->altitudeMslM });
  EXPECT_NEAR(sky.sun.apparentElevationDeg, 0.0, 1.0);
  const cloudlayer::FlightPose pose = cloudlayer::FlightPath(f.waypoints).sample(it->timeS);
  EXPECT_NEAR(std::remainder(pose.headingDeg - sky.sun.azimuthDeg, 360.0), 0.0, 1.0);
}

} // namespace
