// `sim_demo weather FILE [--elevation-m M]` / `sim_demo weather --metar "REPORT" [--elevation-m
// M]`: validates a weather file or a METAR report and prints its cloud layers as the JSON of
// CONTRACTS.md §4 (cloudlayer/WeatherFile.h and cloudlayer/Metar.h do the reading).
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Metar.h"
#include "cloudlayer/WeatherFile.h"

#include "Commands.h"

namespace sim_demo
{

namespace
{
using nlohmann::ordered_json;

// Rounded for printing: 0.1 m is far below what a cloud base means; +0.0 turns -0 into 0.
double rounded(double value, double scale)
{
  return std::round(value * scale) / scale + 0.0;
}

ordered_json optionalJson(std::optional<double> value, double scale)
{
  return value ? ordered_json(rounded(*value, scale)) : ordered_json(nullptr);
}

ordered_json regionJson(const cloudlayer::LayerRegion& r)
{
  ordered_json j;
  switch (r.shape)
  {
    case cloudlayer::LayerRegion::Shape::Everywhere:
      j["shape"] = "everywhere";
      break;
    case cloudlayer::LayerRegion::Shape::Box:
      j["shape"] = "box";
      j["lat_min"] = r.latSouthDeg;
      j["lat_max"] = r.latNorthDeg;
      j["lon_west"] = r.lonWestDeg;
      j["lon_east"] = r.lonEastDeg;
      break;
    case cloudlayer::LayerRegion::Shape::Circle:
      j["shape"] = "circle";
      j["centre_lat"] = r.centreLatDeg;
      j["centre_lon"] = r.centreLonDeg;
      j["radius_m"] = r.radiusM;
      break;
  }
  return j;
}

ordered_json layerJson(const cloudlayer::CloudLayer& layer, std::optional<double> elevationM)
{
  using cloudlayer::heightAglM;
  using cloudlayer::heightMslM;
  ordered_json j;
  j["cover"] = std::string(cloudlayer::cloudCoverCode(layer.cover));
  j["oktas_min"] = layer.oktas.min;
  j["oktas_max"] = layer.oktas.max;
  j["coverage"] = layer.coverage;
  const std::optional<double> baseAgl =
    layer.base ? heightAglM(*layer.base, elevationM) : std::nullopt;
  j["base_agl_ft"] = baseAgl ? ordered_json(std::lround(*baseAgl / cloudlayer::METRES_PER_FOOT))
                             : ordered_json(nullptr);
  j["base_agl_m"] = optionalJson(baseAgl, 10.0);
  j["base_msl_m"] =
    optionalJson(layer.base ? heightMslM(*layer.base, elevationM) : std::nullopt, 10.0);
  j["top_msl_m"] =
    optionalJson(layer.top ? heightMslM(*layer.top, elevationM) : std::nullopt, 10.0);
  j["type"] = std::string(cloudlayer::cloudTypeName(layer.type));
  switch (layer.convective)
  {
    case cloudlayer::Convective::Cumulonimbus:
      j["convective"] = "CB";
      break;
    case cloudlayer::Convective::ToweringCumulus:
      j["convective"] = "TCU";
      break;
    case cloudlayer::Convective::None:
      j["convective"] = nullptr;
      break;
  }
  // Beyond §4: what a scene builds the layer's clouds from.
  j["top_agl_m"] =
    optionalJson(layer.top ? heightAglM(*layer.top, elevationM) : std::nullopt, 10.0);
  if (layer.estimatedBaseAglM)
  {
    j["estimated_base_agl_m"] = rounded(*layer.estimatedBaseAglM, 10.0);
  }
  j["seed"] = layer.seed;
  j["density_scale"] = layer.densityScale;
  j["particle_size_scale"] = layer.particleSizeScale;
  j["region"] = regionJson(layer.region);
  if (layer.wind)
  {
    j["wind"] = { { "from_deg", layer.wind->fromDeg },
      { "speed_mps", rounded(layer.wind->speedMps, 100.0) } };
  }
  else
  {
    j["wind"] = nullptr;
  }
  return j;
}

ordered_json weatherJson(const cloudlayer::Weather& weather)
{
  ordered_json j;
  j["station"] = weather.station ? ordered_json(*weather.station) : ordered_json(nullptr);
  j["sky"] = std::string(cloudlayer::skyName(weather.sky));
  j["layers"] = ordered_json::array();
  for (const cloudlayer::CloudLayer& layer : weather.layers)
  {
    j["layers"].push_back(layerJson(layer, weather.elevationM));
  }
  j["elevation_m"] = optionalJson(weather.elevationM, 10.0);
  j["visibility_m"] = optionalJson(weather.visibilityM, 1.0);
  if (weather.surfaceWind)
  {
    const cloudlayer::SurfaceWind& w = *weather.surfaceWind;
    ordered_json wind;
    wind["from_deg"] = optionalJson(w.fromDeg, 1.0);
    wind["speed_mps"] = rounded(w.speedMps, 100.0);
    wind["gust_mps"] = optionalJson(w.gustMps, 100.0);
    wind["variable_from_deg"] = optionalJson(w.variableFromDeg, 1.0);
    wind["variable_to_deg"] = optionalJson(w.variableToDeg, 1.0);
    j["surface_wind"] = wind;
  }
  else
  {
    j["surface_wind"] = nullptr;
  }
  j["temperature_c"] = optionalJson(weather.temperatureC, 10.0);
  j["dew_point_c"] = optionalJson(weather.dewPointC, 10.0);
  j["unreported_cloud_groups"] = weather.unreportedCloudGroups;
  return j;
}
} // namespace

int weatherCommand(const Args& args)
{
  const CommandSpec spec{ "weather",
    "sim_demo weather FILE [--elevation-m M] | sim_demo weather --metar \"REPORT\" [--elevation-m "
    "M]",
    "Validate a weather file (config/weather/*.toml, format in config/README.md) or a METAR\n"
    "report and print its cloud layers as JSON (CONTRACTS.md §4), lowest first. METAR heights\n"
    "are above the aerodrome; --elevation-m gives the MSL heights. Bad input: one line,\n"
    "FILE:LINE:COL: error: ... for files, exit code 2.",
    { { "--metar", "REPORT", "a METAR or SPECI report, in quotes, instead of FILE" },
      { "--elevation-m",
        "M",
        "ground (aerodrome) elevation, metres MSL, in " +
          rangeText(cloudlayer::WEATHER_MIN_ELEVATION_M, cloudlayer::WEATHER_MAX_ELEVATION_M) +
          "; replaces a file's elevation_m" } },
    1,
    "FILE" };
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  const std::optional<double> elevationM = parsed.numberValue("--elevation-m",
    cloudlayer::WEATHER_MIN_ELEVATION_M,
    cloudlayer::WEATHER_MAX_ELEVATION_M,
    false);
  const std::optional<std::string> metar = parsed.value("--metar");
  if (metar && !parsed.positionals.empty())
  {
    throw cloudlayer::InputError("sim_demo weather: expected either FILE or --metar \"REPORT\", "
                                 "found both");
  }
  if (!metar && parsed.positionals.empty())
  {
    throw cloudlayer::InputError("sim_demo weather: expected a weather FILE or --metar \"REPORT\", "
                                 "found nothing (see sim_demo weather --help)");
  }
  const cloudlayer::Weather weather =
    metar ? cloudlayer::weatherFromMetar(cloudlayer::parseMetar(*metar), elevationM)
          : cloudlayer::loadWeatherFile(parsed.positionals.front(), elevationM);
  std::cout << weatherJson(weather).dump(2) << "\n";
  return 0;
}

} // namespace sim_demo
