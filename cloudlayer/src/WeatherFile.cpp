#include "cloudlayer/WeatherFile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Metar.h"

namespace cloudlayer
{

namespace
{
const std::vector<std::string>
  TOP_KEYS{ "description", "station", "elevation_m", "seed", "visibility_m", "metar", "layers" };
const std::vector<std::string> LAYER_KEYS{ "type",
  "cover",
  "oktas",
  "coverage",
  "base_msl_m",
  "base_agl_m",
  "base_msl_ft",
  "base_agl_ft",
  "top_msl_m",
  "top_agl_m",
  "top_msl_ft",
  "top_agl_ft",
  "thickness_m",
  "region",
  "seed",
  "density_scale",
  "particle_size_scale",
  "wind" };
const std::vector<std::string> COVER_CODES{ "FEW", "SCT", "BKN", "OVC" };
constexpr std::int64_t MAX_SEED = std::numeric_limits<std::int64_t>::max();

std::vector<std::string> cloudTypeNames()
{
  std::vector<std::string> names;
  for (CloudType type : ALL_CLOUD_TYPES)
  {
    names.emplace_back(cloudTypeName(type));
  }
  names.emplace_back("cumulus");
  return names;
}

// (0, max]
NumberRange positiveUpTo(double max, std::string unit = {})
{
  NumberRange range = NumberRange::closed(0.0, max, std::move(unit));
  range.minExclusive = true;
  return range;
}

struct ReadHeight
{
  LayerHeight height;
  ConfigValue value;
};

// One of PREFIX_msl_m, PREFIX_agl_m, PREFIX_msl_ft, PREFIX_agl_ft.
std::optional<ReadHeight> readHeight(const ConfigTable& layer,
  const std::string& prefix,
  bool required,
  bool allowThickness)
{
  const std::string mslM = prefix + "_msl_m";
  const std::string aglM = prefix + "_agl_m";
  const std::string mslFt = prefix + "_msl_ft";
  const std::string aglFt = prefix + "_agl_ft";
  const std::optional<std::string> which =
    allowThickness ? layer.whichOf({ mslM, aglM, mslFt, aglFt, "thickness_m" }, required)
                   : layer.whichOf({ mslM, aglM, mslFt, aglFt }, required);
  if (!which || *which == "thickness_m")
  {
    return std::nullopt;
  }
  const ConfigValue value = *layer.find(*which);
  const bool aboveGround = which->find("_agl_") != std::string::npos;
  const bool feet = which->size() > 3 && which->substr(which->size() - 3) == "_ft";
  const double minM = aboveGround ? 0.0 : WEATHER_MIN_ELEVATION_M;
  double metres = 0.0;
  if (feet)
  {
    // The feet limits in round numbers: -1,600 ft and 82,000 ft are -488 m and 24,994 m.
    metres = value.number(NumberRange::closed(aboveGround ? 0.0 : -1600.0, 82000.0, "feet")) *
             METRES_PER_FOOT;
  }
  else
  {
    metres = value.number(NumberRange::closed(minM, WEATHER_MAX_HEIGHT_M, "metres"));
  }
  return ReadHeight{ LayerHeight{ metres, aboveGround }, value };
}

const char* referenceName(const LayerHeight& h)
{
  return h.aboveGround ? "AGL" : "MSL";
}

LayerRegion readRegion(const ConfigValue& value)
{
  const std::string expected =
    "\"everywhere\" or a table: a box (lat_min, lat_max, lon_west, lon_east) or a circle "
    "(centre_lat, centre_lon, radius_m)";
  LayerRegion region;
  if (value.isString())
  {
    if (value.string() != "everywhere")
    {
      value.fail(expected);
    }
    return region;
  }
  if (!value.isTable())
  {
    value.fail(expected);
  }
  const ConfigTable table = value.table();
  table.checkKeys(
    { "lat_min", "lat_max", "lon_west", "lon_east", "centre_lat", "centre_lon", "radius_m" });
  const bool box =
    table.has("lat_min") || table.has("lat_max") || table.has("lon_west") || table.has("lon_east");
  const bool circle = table.has("centre_lat") || table.has("centre_lon") || table.has("radius_m");
  if (box == circle)
  {
    value.fail(expected, box ? "keys of both" : "an empty table");
  }
  const NumberRange latitude = NumberRange::closed(-90.0, 90.0, "degrees");
  const NumberRange longitude = NumberRange::closed(-180.0, 180.0, "degrees");
  if (box)
  {
    region.shape = LayerRegion::Shape::Box;
    region.latSouthDeg = table.number("lat_min", latitude);
    region.latNorthDeg = table.number("lat_max", latitude);
    if (!(region.latNorthDeg > region.latSouthDeg))
    {
      table.find("lat_max")->fail(
        "a latitude above lat_min (" + formatNumber(region.latSouthDeg) + ")");
    }
    region.lonWestDeg = table.number("lon_west", longitude);
    region.lonEastDeg = table.number("lon_east", longitude);
    if (region.lonEastDeg == region.lonWestDeg)
    {
      table.find("lon_east")
        ->fail("a longitude other than lon_west (a box across the antimeridian has lon_west > "
               "lon_east)");
    }
    return region;
  }
  region.shape = LayerRegion::Shape::Circle;
  region.centreLatDeg = table.number("centre_lat", latitude);
  region.centreLonDeg = table.number("centre_lon", longitude);
  region.radiusM = table.number("radius_m", positiveUpTo(WEATHER_MAX_REGION_RADIUS_M, "metres"));
  return region;
}

LayerWind readWind(const ConfigTable& layer)
{
  const ConfigTable wind = layer.table("wind");
  wind.checkKeys({ "from_deg", "speed_mps", "speed_kt" });
  LayerWind w;
  w.fromDeg = wind.number("from_deg", NumberRange::closed(0.0, 360.0, "degrees, from true north"));
  if (wind.whichOf({ "speed_mps", "speed_kt" }, true) == "speed_mps")
  {
    w.speedMps = wind.number("speed_mps", NumberRange::closed(0.0, WEATHER_MAX_WIND_MPS, "m/s"));
  }
  else
  {
    w.speedMps = wind.number("speed_kt", NumberRange::closed(0.0, 290.0, "knots")) *
                 METRES_PER_SECOND_PER_KNOT;
  }
  return w;
}

struct FileLayer
{
  CloudLayer layer;
  ConfigValue baseValue;
};

FileLayer readLayer(const ConfigTable& t, std::uint64_t defaultSeed)
{
  t.checkKeys(LAYER_KEYS);
  CloudLayer layer;
  static const std::vector<std::string> TYPES = cloudTypeNames();
  layer.type = *parseCloudType(t.choice("type", TYPES));
  layer.convective = layer.type == CloudType::Cumulonimbus       ? Convective::Cumulonimbus
                     : layer.type == CloudType::CumulusCongestus ? Convective::ToweringCumulus
                                                                 : Convective::None;

  const std::string amount = *t.whichOf({ "cover", "oktas", "coverage" }, true);
  if (amount == "cover")
  {
    layer.cover = *parseCloudCoverCode(t.choice("cover", COVER_CODES));
    layer.oktas = oktaRange(layer.cover);
    layer.coverage = coverageOf(layer.cover);
  }
  else if (amount == "oktas")
  {
    const int oktas = static_cast<int>(t.integer("oktas", 1, 8, "eighths of the sky"));
    layer.oktas = { oktas, oktas };
    layer.cover = coverForOktas(oktas);
    layer.coverage = oktas / 8.0;
  }
  else
  {
    layer.coverage = t.number("coverage", positiveUpTo(1.0, "fraction of the sky"));
    const int oktas = std::clamp(static_cast<int>(std::lround(layer.coverage * 8.0)), 1, 8);
    layer.oktas = { oktas, oktas };
    layer.cover = coverForOktas(oktas);
  }

  const ReadHeight base = *readHeight(t, "base", true, false);
  layer.base = base.height;
  if (const std::optional<ReadHeight> top = readHeight(t, "top", true, true))
  {
    layer.top = top->height;
    // A top and base of different references compare once the elevation is known
    // (readWeatherFile).
    if (top->height.aboveGround == base.height.aboveGround &&
        !(top->height.metres > base.height.metres))
    {
      top->value.fail("a top above the base (" + formatNumber(base.height.metres) + " m " +
                      referenceName(base.height) + ")");
    }
  }
  else
  {
    const double thickness = t.number("thickness_m", positiveUpTo(WEATHER_MAX_HEIGHT_M, "metres"));
    layer.top = LayerHeight{ base.height.metres + thickness, base.height.aboveGround };
  }

  if (const std::optional<ConfigValue> region = t.find("region"))
  {
    layer.region = readRegion(*region);
  }
  layer.seed = static_cast<std::uint64_t>(
    t.optionalInteger("seed", 0, MAX_SEED).value_or(static_cast<std::int64_t>(defaultSeed)));
  layer.densityScale =
    t.optionalNumber("density_scale", positiveUpTo(WEATHER_MAX_SCALE)).value_or(1.0);
  layer.particleSizeScale =
    t.optionalNumber("particle_size_scale", positiveUpTo(WEATHER_MAX_SCALE)).value_or(1.0);
  if (t.has("wind"))
  {
    layer.wind = readWind(t);
  }
  return FileLayer{ layer, base.value };
}

// The elevation a mixed MSL/AGL file needs.
[[noreturn]] void needsElevation(const ConfigValue& value, const char* what)
{
  value.fail(
    std::string("an elevation_m (or --elevation-m) to compare ") + what + " given MSL and AGL",
    "no elevation");
}
} // namespace

Weather readWeatherFile(const ConfigDocument& document, std::optional<double> elevationM)
{
  return readWeatherTable(document.root(), elevationM);
}

Weather readWeatherTable(const ConfigTable& root, std::optional<double> elevationM)
{
  root.checkKeys(TOP_KEYS);
  Weather weather;
  const NumberRange elevationRange =
    NumberRange::closed(WEATHER_MIN_ELEVATION_M, WEATHER_MAX_ELEVATION_M, "metres MSL");
  const std::optional<double> fileElevation = root.optionalNumber("elevation_m", elevationRange);
  weather.elevationM = elevationM ? elevationM : fileElevation;
  const auto seed =
    static_cast<std::uint64_t>(root.optionalInteger("seed", 0, MAX_SEED).value_or(1));
  root.optionalString("description");

  if (root.whichOf({ "metar", "layers" }, true) == "metar")
  {
    for (const char* key : { "station", "visibility_m" })
    {
      if (const std::optional<ConfigValue> value = root.find(key))
      {
        value->fail(std::string("no ") + key + " with metar (the report gives it)");
      }
    }
    const ConfigValue metar = *root.find("metar");
    const std::string text = metar.string();
    MetarReport report;
    try
    {
      report = parseMetar(text);
    }
    catch (const MetarSyntaxError& e)
    {
      metar.fail("a METAR report: " + e.expected(), e.foundText() + " of the report");
    }
    return weatherFromMetar(report, weather.elevationM, seed);
  }

  weather.station = root.optionalString("station");
  weather.visibilityM =
    root.optionalNumber("visibility_m", positiveUpTo(WEATHER_MAX_VISIBILITY_M, "metres"));

  const std::vector<ConfigTable> tables = root.tables("layers");
  std::vector<FileLayer> layers;
  for (std::size_t i = 0; i < tables.size(); ++i)
  {
    layers.push_back(readLayer(tables[i], seed + i));
  }
  // MSL and AGL heights compare only through an elevation.
  for (std::size_t i = 0; i < layers.size(); ++i)
  {
    const CloudLayer& layer = layers[i].layer;
    const bool mixedInLayer = layer.top && layer.top->aboveGround != layer.base->aboveGround;
    const bool mixedAcross = layer.base->aboveGround != layers.front().layer.base->aboveGround;
    if (!weather.elevationM && (mixedInLayer || mixedAcross))
    {
      needsElevation(layers[i].baseValue, mixedInLayer ? "the base and top" : "layer bases");
    }
    if (mixedInLayer)
    {
      const double baseMsl = *heightMslM(*layer.base, weather.elevationM);
      const double topMsl = *heightMslM(*layer.top, weather.elevationM);
      if (!(topMsl > baseMsl))
      {
        const ConfigTable& t = tables[i];
        for (const char* key : { "top_msl_m", "top_agl_m", "top_msl_ft", "top_agl_ft" })
        {
          if (const std::optional<ConfigValue> value = t.find(key))
          {
            value->fail("a top above the base (" + formatNumber(baseMsl) + " m MSL)");
          }
        }
      }
    }
  }
  for (const FileLayer& l : layers)
  {
    weather.layers.push_back(l.layer);
  }
  const std::optional<double> elevation = weather.elevationM;
  std::stable_sort(weather.layers.begin(),
    weather.layers.end(),
    [&](const CloudLayer& a, const CloudLayer& b)
    {
      const double ha = elevation ? *heightMslM(*a.base, elevation) : a.base->metres;
      const double hb = elevation ? *heightMslM(*b.base, elevation) : b.base->metres;
      return ha < hb;
    });
  weather.sky = weather.layers.empty() ? Sky::Clear : Sky::Clouds;
  return weather;
}

Weather loadWeatherFile(const std::filesystem::path& path, std::optional<double> elevationM)
{
  return readWeatherFile(ConfigDocument::load(path), elevationM);
}

} // namespace cloudlayer
