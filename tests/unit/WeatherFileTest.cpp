// Weather files: every shipped file in config/weather/ is read and checked against what it says;
// the format's rules (cover forms, MSL/AGL, feet, thickness, regions, METAR source) and its bad
// input with exact messages. The bad-file corpus tests/data/bad_config/ is checked through
// `sim_demo weather` (tests/cli/weather.cmake).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/WeatherFile.h"

namespace
{

using cloudlayer::CloudCover;
using cloudlayer::CloudType;
using cloudlayer::ConfigDocument;
using cloudlayer::Convective;
using cloudlayer::InputError;
using cloudlayer::LayerRegion;
using cloudlayer::Sky;
using cloudlayer::Weather;

const std::filesystem::path WEATHER_DIR =
  std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "config" / "weather";
constexpr double FT = cloudlayer::METRES_PER_FOOT;
constexpr double EPS = 1e-9; // products and sums of exact decimal constants

Weather readText(std::string_view text, std::optional<double> elevationM = std::nullopt)
{
  return cloudlayer::readWeatherFile(ConfigDocument::parse(text, "w.toml"), elevationM);
}

std::string messageOf(std::string_view text)
{
  try
  {
    readText(text);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

TEST(WeatherFile, EveryShippedFileReads)
{
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(WEATHER_DIR))
  {
    ASSERT_EQ(entry.path().extension(), ".toml") << entry.path();
    EXPECT_NO_THROW(cloudlayer::loadWeatherFile(entry.path())) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 5u);
}

TEST(WeatherFile, FairWeatherCumulus)
{
  const Weather w = cloudlayer::loadWeatherFile(WEATHER_DIR / "fair_weather_cumulus.toml");
  EXPECT_EQ(w.sky, Sky::Clouds);
  EXPECT_EQ(w.elevationM, 150.0);
  EXPECT_EQ(w.visibilityM, 40000.0);
  ASSERT_EQ(w.layers.size(), 2u);
  EXPECT_EQ(w.layers[0].type, CloudType::CumulusMediocris);
  EXPECT_EQ(w.layers[0].coverage, 0.3);
  EXPECT_EQ(w.layers[0].cover, CloudCover::Few); // 0.3 of 8 oktas is 2.4: 2 oktas
  EXPECT_EQ(w.layers[0].base->metres, 1200.0);
  EXPECT_FALSE(w.layers[0].base->aboveGround);
  EXPECT_EQ(w.layers[0].seed, 11u); // the file's seed, + the layer's index
  EXPECT_EQ(w.layers[0].wind->fromDeg, 250.0);
  EXPECT_EQ(w.layers[1].type, CloudType::CumulusHumilis);
  EXPECT_EQ(w.layers[1].coverage, 0.125);
  EXPECT_EQ(w.layers[1].top->metres, 1600.0); // base + thickness_m
  EXPECT_EQ(w.layers[1].seed, 12u);
}

TEST(WeatherFile, MetarSource)
{
  const Weather w = cloudlayer::loadWeatherFile(WEATHER_DIR / "broken_cumulus_metar.toml");
  EXPECT_EQ(w.station, "EDDM");
  EXPECT_EQ(w.elevationM, 453.0);
  ASSERT_EQ(w.layers.size(), 2u);
  EXPECT_EQ(w.layers[0].type, CloudType::CumulusHumilis);
  EXPECT_EQ(w.layers[1].type, CloudType::Stratocumulus);
  EXPECT_EQ(w.layers[1].coverage, 0.75);
  EXPECT_NEAR(*cloudlayer::heightMslM(*w.layers[1].base, w.elevationM), 453.0 + 4500 * FT, EPS);
  EXPECT_EQ(w.layers[0].seed, 5u);
  // --elevation-m replaces the file's elevation.
  const Weather moved = cloudlayer::loadWeatherFile(WEATHER_DIR / "broken_cumulus_metar.toml", 0.0);
  EXPECT_EQ(moved.elevationM, 0.0);
}

TEST(WeatherFile, FeetKnotsAndCover)
{
  const Weather w = cloudlayer::loadWeatherFile(WEATHER_DIR / "overcast_stratus.toml");
  ASSERT_EQ(w.layers.size(), 1u);
  const cloudlayer::CloudLayer& l = w.layers[0];
  EXPECT_EQ(w.station, "EHAM");
  EXPECT_EQ(l.cover, CloudCover::Overcast);
  EXPECT_EQ(l.coverage, 1.0);
  EXPECT_NEAR(l.base->metres, 800 * FT, EPS);
  EXPECT_TRUE(l.base->aboveGround);
  EXPECT_NEAR(*cloudlayer::heightMslM(*l.top, w.elevationM), 2500 * FT - 3.0, EPS);
  EXPECT_NEAR(l.wind->speedMps, 18 * cloudlayer::METRES_PER_SECOND_PER_KNOT, EPS);
  EXPECT_EQ(l.densityScale, 1.5);
}

TEST(WeatherFile, ConvectiveLayersAndRegions)
{
  const Weather w = cloudlayer::loadWeatherFile(WEATHER_DIR / "towering_cumulus_cumulonimbus.toml");
  ASSERT_EQ(w.layers.size(), 3u);
  // Lowest first: two bases at 2,500 ft keep file order, the 3,000 ft congestus comes last.
  EXPECT_EQ(w.layers[0].type, CloudType::CumulusMediocris);
  EXPECT_EQ(w.layers[1].type, CloudType::Cumulonimbus);
  EXPECT_EQ(w.layers[1].convective, Convective::Cumulonimbus);
  EXPECT_EQ(w.layers[1].region.shape, LayerRegion::Shape::Circle);
  EXPECT_EQ(w.layers[2].type, CloudType::CumulusCongestus);
  EXPECT_EQ(w.layers[2].convective, Convective::ToweringCumulus);
  EXPECT_EQ(w.layers[2].oktas.min, 2);
  EXPECT_EQ(w.layers[2].region.shape, LayerRegion::Shape::Box);
  // The circle is 8 km around 25.85 N 80.38 W: 0.05 degrees of latitude (5.5 km) inside, 0.1
  // (11 km) outside.
  EXPECT_TRUE(w.layers[1].region.contains(25.90, -80.38));
  EXPECT_FALSE(w.layers[1].region.contains(25.95, -80.38));
}

TEST(WeatherFile, AntimeridianBox)
{
  const Weather w = cloudlayer::loadWeatherFile(WEATHER_DIR / "trade_cumulus_antimeridian.toml");
  const LayerRegion& r = w.layers[0].region;
  EXPECT_EQ(r.lonWestDeg, 177.0);
  EXPECT_EQ(r.lonEastDeg, -179.0);
  EXPECT_TRUE(r.contains(-17.5, 178.0));
  EXPECT_TRUE(r.contains(-17.5, 180.0));
  EXPECT_TRUE(r.contains(-17.5, -180.0));
  EXPECT_TRUE(r.contains(-17.5, -179.5));
  EXPECT_FALSE(r.contains(-17.5, -178.5));
  EXPECT_FALSE(r.contains(-17.5, 176.0));
  EXPECT_FALSE(r.contains(-20.0, 178.0));
  EXPECT_EQ(w.layers[1].type, CloudType::Cirrus);
}

TEST(WeatherFile, ClearSky)
{
  const Weather w = cloudlayer::loadWeatherFile(WEATHER_DIR / "clear_sky.toml");
  EXPECT_EQ(w.sky, Sky::Clear);
  EXPECT_TRUE(w.layers.empty());
}

TEST(LayerRegion, WholeWorldBoxAndEverywhere)
{
  LayerRegion box;
  box.shape = LayerRegion::Shape::Box;
  box.latSouthDeg = -90;
  box.latNorthDeg = 90;
  box.lonWestDeg = -180;
  box.lonEastDeg = 180;
  EXPECT_TRUE(box.contains(0.0, 0.0));
  EXPECT_TRUE(box.contains(89.0, 179.9));
  EXPECT_TRUE(box.contains(-89.0, -180.0));
  EXPECT_TRUE(LayerRegion{}.contains(12.0, 34.0));
}

TEST(WeatherFile, MixedReferencesWithElevation)
{
  const std::string text = "elevation_m = 100.0\n[[layers]]\ntype = \"stratus\"\ncover = \"OVC\"\n"
                           "base_agl_m = 300.0\ntop_msl_m = 900.0\n[[layers]]\ntype = \"cirrus\"\n"
                           "cover = \"FEW\"\nbase_msl_m = 350.0\nthickness_m = 100.0\n";
  const Weather w = readText(text);
  // 300 m AGL is 400 m MSL, above the 350 m MSL layer.
  EXPECT_EQ(w.layers[0].type, CloudType::Cirrus);
  EXPECT_EQ(w.layers[1].type, CloudType::Stratus);
  EXPECT_EQ(messageOf("elevation_m = 100.0\n[[layers]]\ntype = \"stratus\"\ncover = \"OVC\"\n"
                      "base_agl_m = 300.0\ntop_msl_m = 350.0\n"),
    "w.toml:6:13: error: layers[0].top_msl_m: expected a top above the base (400 m MSL), found "
    "350.0");
}

TEST(WeatherFile, BadValues)
{
  const std::string layer = "[[layers]]\ntype = \"stratus\"\ncover = \"OVC\"\n";
  EXPECT_EQ(messageOf(layer + "base_agl_m = 300.0\ntop_agl_m = 600.0\nregion = { lat_min = 10.0, "
                              "lat_max = 5.0, lon_west = 0.0, lon_east = 1.0 }\n"),
    "w.toml:6:38: error: layers[0].region.lat_max: expected a latitude above lat_min (10), found "
    "5.0");
  EXPECT_EQ(messageOf(layer + "base_agl_m = 300.0\ntop_agl_m = 600.0\nregion = { lat_min = 1.0, "
                              "lat_max = 5.0, lon_west = 20.0, lon_east = 20.0 }\n"),
    "w.toml:6:70: error: layers[0].region.lon_east: expected a longitude other than lon_west (a "
    "box across the antimeridian has lon_west > lon_east), found 20.0");
  EXPECT_EQ(messageOf(layer + "base_agl_m = 300.0\ntop_agl_m = 600.0\nregion = { lat_min = 1.0, "
                              "radius_m = 5.0 }\n"),
    "w.toml:6:10: error: layers[0].region: expected \"everywhere\" or a table: a box (lat_min, "
    "lat_max, lon_west, lon_east) or a circle (centre_lat, centre_lon, radius_m), found keys of "
    "both");
  EXPECT_EQ(messageOf(layer + "base_agl_m = 300.0\ntop_agl_m = 600.0\nregion = { centre_lat = "
                              "1.0, centre_lon = 2.0, radius_m = 0.0 }\n"),
    "w.toml:6:59: error: layers[0].region.radius_m: expected a number in (0, 5e+06] (metres), "
    "found 0.0");
  EXPECT_EQ(messageOf(layer + "base_agl_m = -10.0\ntop_agl_m = 600.0\n"),
    "w.toml:4:14: error: layers[0].base_agl_m: expected a number in [0, 25000] (metres), found "
    "-10.0");
  EXPECT_EQ(messageOf(layer + "base_agl_ft = 300.0\nthickness_m = 0\n"),
    "w.toml:5:15: error: layers[0].thickness_m: expected a number in (0, 25000] (metres), found 0");
  EXPECT_EQ(messageOf(layer + "base_agl_ft = 300.0\nthickness_m = 10\ntop_agl_ft = 900\n"),
    "w.toml:6:1: error: layers[0].top_agl_ft: expected only one of top_msl_m, top_agl_m, "
    "top_msl_ft, top_agl_ft or thickness_m, found both thickness_m and top_agl_ft");
  EXPECT_EQ(messageOf(layer + "base_agl_ft = 300.0\n"),
    "w.toml:1:1: error: layers[0]: expected one of top_msl_m, top_agl_m, top_msl_ft, top_agl_ft "
    "or thickness_m, found none of them");
  EXPECT_EQ(messageOf("[[layers]]\ntype = \"stratus\"\ncoverage = 0.0\nbase_agl_m = 1.0\n"
                      "thickness_m = 1.0\n"),
    "w.toml:3:12: error: layers[0].coverage: expected a number in (0, 1] (fraction of the sky), "
    "found 0.0");
  EXPECT_EQ(messageOf("[[layers]]\ntype = \"stratus\"\ncover = \"VV\"\nbase_agl_m = 1.0\n"
                      "thickness_m = 1.0\n"),
    "w.toml:3:9: error: layers[0].cover: expected one of FEW, SCT, BKN or OVC, found the string "
    "\"VV\"");
  EXPECT_EQ(messageOf("seed = -1\nlayers = []\n"),
    "w.toml:1:8: error: seed: expected an integer in [0, 9223372036854775807], found -1");
  EXPECT_EQ(messageOf("metar = \"KJFK 141751Z 27010KT\"\nvisibility_m = 3.0\n"),
    "w.toml:2:16: error: visibility_m: expected no visibility_m with metar (the report gives it), "
    "found 3.0");
  EXPECT_EQ(messageOf("metar = 5\n"), "w.toml:1:9: error: metar: expected a string, found 5");
  EXPECT_EQ(
    messageOf(layer + "base_agl_m = 300.0\ntop_agl_m = 600.0\nwind = { from_deg = 10.0 }\n"),
    "w.toml:6:8: error: layers[0].wind: expected one of speed_mps or speed_kt, found none of them");
}

} // namespace
