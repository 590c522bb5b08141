#pragma once
// Weather files (`config/weather/*.toml`, format in config/README.md): cloud layers with their
// type, coverage, base and top (MSL or AGL, metres or feet), region, seed, density and particle
// size scales and wind; visibility; or a METAR report as the source. Every value is type- and
// range-checked by ConfigReader; bad input throws InputError
// `FILE:LINE:COL: error: KEY.PATH: expected ..., found ...`.
#include <filesystem>
#include <optional>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Weather.h"

namespace cloudlayer
{

/// Limits of the file's values (also printed in the error messages).
inline constexpr double WEATHER_MIN_ELEVATION_M = -500.0; ///< the Dead Sea shore is at -430 m
inline constexpr double WEATHER_MAX_ELEVATION_M = 9000.0;
inline constexpr double WEATHER_MAX_HEIGHT_M = 25000.0; ///< the highest cumulonimbus tops ~20 km
inline constexpr double WEATHER_MAX_VISIBILITY_M = 500000.0;
inline constexpr double WEATHER_MAX_WIND_MPS = 150.0;
inline constexpr double WEATHER_MAX_SCALE = 100.0; ///< density and particle size (CloudBuilder.h)
inline constexpr double WEATHER_MAX_REGION_RADIUS_M = 5.0e6;

/// Reads a parsed weather file. `elevationM` (metres MSL, e.g. from `--elevation-m`) replaces the
/// file's `elevation_m` when given. Layers come out lowest first (by MSL base when an elevation is
/// known). A METAR in the file (`metar = "..."`) is parsed by parseMetar and turned into layers by
/// weatherFromMetar; a garbled one is reported at the `metar` value.
Weather readWeatherFile(const ConfigDocument& document,
  std::optional<double> elevationM = std::nullopt);

/// Reads the weather of one table with the keys of a weather file: the root of a weather file,
/// or a scene's inline `[weather]` table (SceneFile.h).
Weather readWeatherTable(const ConfigTable& table, std::optional<double> elevationM);

/// Loads and reads a weather file.
Weather loadWeatherFile(const std::filesystem::path& path,
  std::optional<double> elevationM = std::nullopt);

} // namespace cloudlayer
