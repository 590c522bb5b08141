// Scene files: every shipped file in config/scenes/ reads, with what it says; references to
// weather and path files resolve; bad input gives the exact message at the offending value.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/SceneFile.h"

namespace
{

using cloudlayer::ConfigDocument;
using cloudlayer::InputError;
using cloudlayer::Scene;
using cloudlayer::SceneObject;

const std::filesystem::path CONFIG_DIR =
  std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "config";

Scene readText(std::string_view text)
{
  return cloudlayer::readSceneFile(
    ConfigDocument::parse(text, "s.toml"), CONFIG_DIR / "scenes", CONFIG_DIR);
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

const std::string HEAD = "elevation_m = 100.0\n"
                         "origin = { lat_deg = 47.0, lon_deg = 11.0 }\n"
                         "time = { utc_start = \"2024-07-14T13:30:00Z\" }\n"
                         "camera = { position_enu_m = [0, 0, 10], target_enu_m = [100, 0, 10] }\n";

TEST(SceneFile, EveryShippedFileReads)
{
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CONFIG_DIR / "scenes"))
  {
    ASSERT_EQ(entry.path().extension(), ".toml") << entry.path();
    EXPECT_NO_THROW(cloudlayer::loadSceneFile(entry.path())) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 2u);
}

TEST(SceneFile, FairWeatherFlyby)
{
  const Scene s = cloudlayer::loadSceneFile(CONFIG_DIR / "scenes" / "fair_weather_flyby.toml");
  EXPECT_EQ(s.origin.latitudeDeg, 47.2602);
  EXPECT_EQ(s.origin.heightM, 581.0);
  EXPECT_EQ(s.utcStart.year, 2024);
  EXPECT_EQ(s.utcStart.hour, 13);
  EXPECT_EQ(s.utcStart.minute, 30);
  EXPECT_EQ(s.durationS, 30.0);
  ASSERT_TRUE(s.weatherFile.has_value());
  EXPECT_EQ(s.weatherFile->filename(), "fair_weather_cumulus.toml");
  // The scene's airport elevation replaces the weather file's.
  EXPECT_EQ(s.weather.elevationM, 581.0);
  EXPECT_EQ(s.weather.layers.size(), 2u);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].shape, SceneObject::Shape::Box);
  EXPECT_EQ(s.objects[0].sizeM[2], 40.0);
  // The default scene flies (the main job is a scripted flight): its path, no fixed camera.
  EXPECT_FALSE(s.camera.has_value());
  ASSERT_TRUE(s.pathFile.has_value());
  EXPECT_EQ(s.pathFile->filename(), "fair_weather_flyby.toml");
  EXPECT_EQ(s.render.backend, "auto");
  EXPECT_TRUE(s.effects.impostors);
}

TEST(SceneFile, InlineMetarWeatherAndDefaults)
{
  const Scene s = cloudlayer::loadSceneFile(CONFIG_DIR / "scenes" / "thunderstorm_metar.toml");
  EXPECT_FALSE(s.weatherFile.has_value());
  EXPECT_EQ(s.weather.station, "KMIA");
  EXPECT_EQ(s.weather.elevationM, 3.0);
  ASSERT_EQ(s.weather.layers.size(), 3u);
  EXPECT_EQ(s.weather.layers[0].seed, 3u);
  EXPECT_EQ(s.stepS, 1.0 / 30.0); // default
  EXPECT_EQ(s.timeRate, 10.0);
  EXPECT_EQ(s.objects[0].shape, SceneObject::Shape::Sphere);
  EXPECT_EQ(s.objects[0].radiusM, 8.0);
  EXPECT_EQ(s.render.backend, "auto");
  EXPECT_EQ(s.render.width, 1280); // default
  EXPECT_FALSE(s.effects.splitClouds);
  EXPECT_TRUE(s.effects.haze); // default
}

TEST(SceneFile, InlineLayers)
{
  const Scene s = readText(HEAD + "[[weather.layers]]\ntype = \"stratus\"\ncover = \"OVC\"\n"
                                  "base_agl_m = 300.0\ntop_agl_m = 600.0\n");
  ASSERT_EQ(s.weather.layers.size(), 1u);
  EXPECT_EQ(s.weather.elevationM, 100.0);
}

TEST(SceneFile, BadInput)
{
  const std::string weather = "weather = { layers = [] }\n";
  EXPECT_EQ(messageOf("elevation_m = 1.0\n"),
    "s.toml:1:1: error: origin: expected a table, found nothing (origin is required)");
  EXPECT_EQ(messageOf("elevation_m = 100.0\norigin = { lat_deg = 47.0, lon_deg = 11.0 }\n"
                      "time = { utc_start = \"2024-13-01T00:00:00Z\" }\n"),
    "s.toml:3:22: error: time.utc_start: expected an ISO 8601 UTC time in quotes, "
    "\"YYYY-MM-DDTHH:MM:SS[.fff]Z\", found '2024-13-01T00:00:00Z' (month 13 is not in [1, 12])");
  EXPECT_EQ(messageOf("elevation_m = 100.0\norigin = { lat_deg = 47.0, lon_deg = 11.0 }\n"
                      "time = { utc_start = 2024-01-01T00:00:00Z }\n"),
    "s.toml:3:22: error: time.utc_start: expected an ISO 8601 UTC time in quotes, "
    "\"YYYY-MM-DDTHH:MM:SS[.fff]Z\", found the date-time 2024-01-01T00:00:00Z");
  EXPECT_EQ(messageOf(HEAD + weather + "render = { backend = \"vulkan\" }\n"),
    "s.toml:6:22: error: render.backend: expected one of egl, osmesa, x or auto, found the "
    "string \"vulkan\"");
  EXPECT_EQ(messageOf(HEAD + weather + "render = { backend = \"osmes\" }\n"),
    "s.toml:6:22: error: render.backend: expected one of egl, osmesa, x or auto (did you mean "
    "'osmesa'?), found the string \"osmes\"");
  EXPECT_EQ(messageOf(HEAD + weather + "path = \"no_such_path\"\n"),
    "s.toml:6:1: error: path: expected only one of camera or path, found both camera and path");
  EXPECT_EQ(messageOf("elevation_m = 100.0\norigin = { lat_deg = 47.0, lon_deg = 11.0 }\n"
                      "time = { utc_start = \"2024-07-14T13:30:00Z\" }\n" +
                      weather + "path = \"no_such_path\"\n"),
    "s.toml:5:8: error: path: expected the name of a flight path (config/paths/NAME.toml or a "
    "path), found the string \"no_such_path\": no such file " +
      (CONFIG_DIR / "paths" / "no_such_path.toml").string());
  EXPECT_EQ(messageOf(HEAD + "weather = { file = \"fair_weather_cumulus\", seed = 3 }\n"),
    "s.toml:5:44: error: weather.seed: expected a known key (one of file), found unknown key "
    "'seed'");
  EXPECT_EQ(messageOf(HEAD + "weather = { elevation_m = 3.0, layers = [] }\n"),
    "s.toml:5:27: error: weather.elevation_m: expected no weather.elevation_m (the scene's "
    "elevation_m applies), found 3.0");
  EXPECT_EQ(
    messageOf(
      HEAD + weather +
      "[[objects]]\nname = \"mast\"\nshape = \"box\"\ncentre_enu_m = [0, 0, 0]\nradius_m = 3.0\n"),
    "s.toml:10:12: error: objects[0].radius_m: expected no radius_m for a box (its size_m gives "
    "the extents), found 3.0");
  EXPECT_EQ(
    messageOf(
      HEAD + weather +
      "[[objects]]\nname = \"mast\"\nshape = \"box\"\ncentre_enu_m = [0, 0]\nsize_m = [1, 1, 1]\n"),
    "s.toml:9:16: error: objects[0].centre_enu_m: expected an array of 3 values, found an array "
    "of 2 values");
  EXPECT_EQ(messageOf(HEAD + weather + "effects = { impostor = false }\n"),
    "s.toml:6:13: error: effects.impostor: expected a known key (did you mean 'impostors'?), "
    "found unknown key 'impostor'");
  EXPECT_EQ(messageOf(HEAD + weather + "render = { width = 8 }\n"),
    "s.toml:6:20: error: render.width: expected an integer in [16, 8192] (pixels), found 8");
  EXPECT_EQ(
    messageOf("elevation_m = 100.0\norigin = { lat_deg = 47.0, lon_deg = 11.0 }\n"
              "time = { utc_start = \"2024-07-14T13:30:00Z\" }\n" +
              weather + "camera = { position_enu_m = [1, 2, 3], target_enu_m = [1, 2, 3] }\n"),
    "s.toml:5:55: error: camera.target_enu_m: expected a target other than the camera's "
    "position, found an array of 3 values");
}

} // namespace
