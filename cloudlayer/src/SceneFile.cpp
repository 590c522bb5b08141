#include "cloudlayer/SceneFile.h"

#include <cmath>
#include <string>

#include "cloudlayer/Errors.h"
#include "cloudlayer/WeatherFile.h"

namespace cloudlayer
{

namespace
{
constexpr double MAX_LOCAL_M = 1.0e6; ///< objects and cameras within 1,000 km of the origin

NumberRange openRange(double min, double max, std::string unit)
{
  NumberRange range = NumberRange::closed(min, max, std::move(unit));
  range.minExclusive = true;
  range.maxExclusive = true;
  return range;
}

NumberRange positiveUpTo(double max, std::string unit)
{
  NumberRange range = NumberRange::closed(0.0, max, std::move(unit));
  range.minExclusive = true;
  return range;
}

std::array<double, 3> readVector(const ConfigTable& table,
  std::string_view key,
  const NumberRange& range)
{
  const std::vector<ConfigValue> values =
    table.get(key, "an array of 3 numbers [east, north, up]").array(3, 3);
  return { values[0].number(range), values[1].number(range), values[2].number(range) };
}

// A bare name is config/FOLDER/NAME.toml; a name with a '/' or ending in .toml is a path
// relative to the scene's folder.
std::filesystem::path resolveReference(const ConfigValue& value,
  const std::filesystem::path& sceneDir,
  const std::filesystem::path& configDir,
  const char* folder,
  const char* what)
{
  const std::string name = value.string();
  const bool isPath = name.find('/') != std::string::npos ||
                      (name.size() > 5 && name.substr(name.size() - 5) == ".toml");
  if (name.empty())
  {
    value.fail(std::string("the name of a ") + what + " (config/" + folder + "/NAME.toml)");
  }
  const std::filesystem::path path =
    isPath ? sceneDir / name : configDir / folder / (name + ".toml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    value.fail(
      std::string("the name of a ") + what + " (config/" + folder + "/NAME.toml or a path)",
      value.describe() + ": no such file " + path.string());
  }
  return path;
}

UtcTime readUtc(const ConfigValue& value)
{
  const std::string expected = "an ISO 8601 UTC time in quotes, \"YYYY-MM-DDTHH:MM:SS[.fff]Z\"";
  if (!value.isString())
  {
    value.fail(expected);
  }
  try
  {
    return parseUtcTime(value.string(), "utc_start");
  }
  catch (const InputError& e)
  {
    // parseUtcTime says why after "found": relocate its message to the value.
    const std::string what = e.what();
    const std::size_t found = what.find(", found ");
    value.fail(expected, found == std::string::npos ? value.describe() : what.substr(found + 8));
  }
}

SceneObject readObject(const ConfigTable& t)
{
  t.checkKeys({ "name", "shape", "centre_enu_m", "size_m", "radius_m" });
  SceneObject object;
  object.name = t.string("name");
  static const std::vector<std::string> SHAPES{ "box", "sphere" };
  const NumberRange local = NumberRange::closed(-MAX_LOCAL_M, MAX_LOCAL_M, "metres");
  object.shape =
    t.choice("shape", SHAPES) == "box" ? SceneObject::Shape::Box : SceneObject::Shape::Sphere;
  object.centreEnuM = readVector(t, "centre_enu_m", local);
  if (object.shape == SceneObject::Shape::Box)
  {
    if (const std::optional<ConfigValue> radius = t.find("radius_m"))
    {
      radius->fail("no radius_m for a box (its size_m gives the extents)");
    }
    object.sizeM = readVector(t, "size_m", positiveUpTo(1.0e5, "metres"));
  }
  else
  {
    if (const std::optional<ConfigValue> size = t.find("size_m"))
    {
      size->fail("no size_m for a sphere (its radius_m gives the size)");
    }
    object.radiusM = t.number("radius_m", positiveUpTo(1.0e5, "metres"));
  }
  return object;
}

SceneCamera readCamera(const ConfigTable& t)
{
  t.checkKeys({ "position_enu_m", "target_enu_m", "fov_deg" });
  const NumberRange local = NumberRange::closed(-MAX_LOCAL_M, MAX_LOCAL_M, "metres");
  SceneCamera camera;
  camera.positionEnuM = readVector(t, "position_enu_m", local);
  camera.targetEnuM = readVector(t, "target_enu_m", local);
  if (camera.targetEnuM == camera.positionEnuM)
  {
    t.find("target_enu_m")->fail("a target other than the camera's position");
  }
  camera.fovDeg = t.optionalNumber("fov_deg", openRange(0.0, 180.0, "degrees")).value_or(60.0);
  return camera;
}
} // namespace

Scene readSceneFile(const ConfigDocument& document,
  const std::filesystem::path& sceneDir,
  const std::filesystem::path& configDir)
{
  const ConfigTable root = document.root();
  root.checkKeys({ "description",
    "origin",
    "elevation_m",
    "time",
    "weather",
    "objects",
    "camera",
    "path",
    "render",
    "effects" });
  Scene scene;
  scene.description = root.optionalString("description");

  const ConfigTable origin = root.table("origin");
  origin.checkKeys({ "lat_deg", "lon_deg" });
  scene.origin.latitudeDeg = origin.number("lat_deg", NumberRange::closed(-90.0, 90.0, "degrees"));
  scene.origin.longitudeDeg =
    origin.number("lon_deg", NumberRange::closed(-180.0, 180.0, "degrees"));
  scene.origin.heightM = root.number("elevation_m",
    NumberRange::closed(WEATHER_MIN_ELEVATION_M, WEATHER_MAX_ELEVATION_M, "metres MSL"));

  const ConfigTable time = root.table("time");
  time.checkKeys({ "utc_start", "step_s", "rate", "duration_s" });
  scene.utcStart = readUtc(time.get("utc_start", "an ISO 8601 UTC time"));
  scene.stepS = time.optionalNumber("step_s", positiveUpTo(10.0, "seconds")).value_or(1.0 / 30.0);
  scene.timeRate = time.optionalNumber("rate", NumberRange::closed(0.0, 10000.0)).value_or(1.0);
  scene.durationS =
    time.optionalNumber("duration_s", positiveUpTo(86400.0, "seconds")).value_or(60.0);

  // Weather: a weather file by name, or the keys of a weather file inline. The scene's
  // elevation_m is the airport elevation for both.
  const ConfigTable weather = root.table("weather");
  if (const std::optional<ConfigValue> file = weather.find("file"))
  {
    weather.checkKeys({ "file" });
    scene.weatherFile = resolveReference(*file, sceneDir, configDir, "weather", "weather file");
    scene.weather = loadWeatherFile(*scene.weatherFile, scene.origin.heightM);
  }
  else
  {
    if (const std::optional<ConfigValue> elevation = weather.find("elevation_m"))
    {
      elevation->fail("no weather.elevation_m (the scene's elevation_m applies)");
    }
    scene.weather = readWeatherTable(weather, scene.origin.heightM);
  }

  for (const ConfigTable& object : root.tables("objects"))
  {
    scene.objects.push_back(readObject(object));
  }

  if (root.whichOf({ "camera", "path" }, true) == "camera")
  {
    scene.camera = readCamera(root.table("camera"));
  }
  else
  {
    scene.pathFile =
      resolveReference(*root.find("path"), sceneDir, configDir, "paths", "flight path");
  }

  if (const std::optional<ConfigTable> render = root.optionalTable("render"))
  {
    render->checkKeys({ "backend", "width", "height" });
    static const std::vector<std::string> BACKENDS{ "egl", "osmesa", "x", "auto" };
    scene.render.backend = render->optionalChoice("backend", BACKENDS);
    scene.render.width =
      static_cast<int>(render->optionalInteger("width", 16, 8192, "pixels").value_or(1280));
    scene.render.height =
      static_cast<int>(render->optionalInteger("height", 16, 8192, "pixels").value_or(720));
  }
  if (const std::optional<ConfigTable> effects = root.optionalTable("effects"))
  {
    effects->checkKeys({ "impostors", "split_clouds", "multiple_forward_scattering", "haze" });
    scene.effects.impostors = effects->optionalBoolean("impostors").value_or(true);
    scene.effects.splitClouds = effects->optionalBoolean("split_clouds").value_or(true);
    scene.effects.multipleForwardScattering =
      effects->optionalBoolean("multiple_forward_scattering").value_or(true);
    scene.effects.haze = effects->optionalBoolean("haze").value_or(true);
  }
  return scene;
}

Scene loadSceneFile(const std::filesystem::path& path)
{
  const std::filesystem::path sceneDir = path.parent_path().empty() ? "." : path.parent_path();
  return readSceneFile(ConfigDocument::load(path), sceneDir, (sceneDir / "..").lexically_normal());
}

} // namespace cloudlayer
