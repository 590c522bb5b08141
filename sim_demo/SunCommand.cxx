// `sim_demo sun --lat DEG --lon DEG --alt M --utc TIME [...]`: the sun and moon for a place and a
// UTC instant as the JSON of CONTRACTS.md §5 (cloudlayer/Ephemeris.h does the astronomy).
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/UtcTime.h"

#include "Commands.h"

namespace sim_demo
{

namespace
{
// Rounded for printing: 1e-6 degrees is 0.004", far below the ephemeris' accuracy; +0.0 turns
// a rounded -0 into 0.
double rounded(double value, double scale)
{
  return std::round(value * scale) / scale + 0.0;
}

nlohmann::ordered_json directionJson(const cloudlayer::SkyDirection& d)
{
  nlohmann::ordered_json j;
  j["azimuth_deg"] = rounded(d.azimuthDeg, 1e6);
  j["elevation_deg"] = rounded(d.elevationDeg, 1e6);
  j["apparent_elevation_deg"] = rounded(d.apparentElevationDeg, 1e6);
  j["enu"] = { rounded(d.enu.x, 1e9), rounded(d.enu.y, 1e9), rounded(d.enu.z, 1e9) };
  return j;
}
} // namespace

int sunCommand(const Args& args)
{
  const CommandSpec spec{ "sun",
    "sim_demo sun --lat DEG --lon DEG --alt M --utc TIME [--dut1 S] [--delta-t S] "
    "[--pressure-hpa P] [--temperature-c T]",
    "Sun and moon position for a UTC time and place, as JSON (CONTRACTS.md §5): topocentric\n"
    "azimuth (from north, clockwise) and elevation, geometric and with refraction, the ENU unit\n"
    "vector, and the moon's illuminated fraction. Ephemeris: ERFA (IAU SOFA algorithms).\n"
    "Ranges: --alt " +
      rangeText(cloudlayer::OBSERVER_MIN_HEIGHT_M, cloudlayer::OBSERVER_MAX_HEIGHT_M) +
      ", --dut1 " + rangeText(-cloudlayer::DUT1_LIMIT_S, cloudlayer::DUT1_LIMIT_S) +
      ",\n--delta-t " +
      rangeText(cloudlayer::DELTA_T_MIN_S, cloudlayer::DELTA_T_MAX_S) + ", --pressure-hpa " +
      rangeText(0.0, cloudlayer::PRESSURE_MAX_HPA) + ", --temperature-c " +
      rangeText(cloudlayer::TEMPERATURE_MIN_C, cloudlayer::TEMPERATURE_MAX_C) + ".",
    { { "--lat", "DEG", "geodetic latitude (degrees), in [-90, 90]; required" },
      { "--lon", "DEG", "longitude (degrees east), in [-180, 180]; required" },
      { "--alt", "M", "metres above sea level (taken as ellipsoidal height); required" },
      { "--utc", "TIME",
        "YYYY-MM-DDTHH:MM:SS[.fff]Z, years " + std::to_string(cloudlayer::UTC_YEAR_MIN) + "-" +
          std::to_string(cloudlayer::UTC_YEAR_MAX) + "; required" },
      { "--dut1", "S", "UT1 - UTC (seconds); default 0, UT1 = UTC" },
      { "--delta-t", "S", "TT - UT1 (seconds); default: leap seconds, else Espenak-Meeus" },
      { "--pressure-hpa", "P", "pressure for refraction (hPa); default: standard atmosphere" },
      { "--temperature-c", "T", "air temperature (deg C); default: standard atmosphere" } },
    0, "" };
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }

  cloudlayer::GeodeticObserver observer;
  observer.latitudeDeg = *parsed.numberValue("--lat", -90.0, 90.0, true);
  observer.longitudeDeg = *parsed.numberValue("--lon", -180.0, 180.0, true);
  observer.heightM = *parsed.numberValue(
    "--alt", cloudlayer::OBSERVER_MIN_HEIGHT_M, cloudlayer::OBSERVER_MAX_HEIGHT_M, true);
  const std::optional<std::string> utcText = parsed.value("--utc");
  if (!utcText)
  {
    throw cloudlayer::InputError("sim_demo sun: --utc: expected an ISO 8601 UTC time "
                                 "YYYY-MM-DDTHH:MM:SS[.fff]Z, found nothing (--utc is required)");
  }
  const cloudlayer::UtcTime utc = cloudlayer::parseUtcTime(*utcText, "sim_demo sun: --utc");

  cloudlayer::EphemerisOptions options;
  options.dut1S =
    parsed.numberValue("--dut1", -cloudlayer::DUT1_LIMIT_S, cloudlayer::DUT1_LIMIT_S, false)
      .value_or(0.0);
  options.deltaTS = parsed.numberValue(
    "--delta-t", cloudlayer::DELTA_T_MIN_S, cloudlayer::DELTA_T_MAX_S, false);
  options.pressureHpa =
    parsed.numberValue("--pressure-hpa", 0.0, cloudlayer::PRESSURE_MAX_HPA, false);
  options.temperatureC = parsed.numberValue("--temperature-c", cloudlayer::TEMPERATURE_MIN_C,
    cloudlayer::TEMPERATURE_MAX_C, false);

  const cloudlayer::SunMoonPosition position =
    cloudlayer::sunAndMoonPosition(utc, observer, options);

  nlohmann::ordered_json out = directionJson(position.sun);
  nlohmann::ordered_json moon = directionJson(position.moon);
  moon["illuminated_fraction"] = rounded(position.moonIlluminatedFraction, 1e6);
  out["moon"] = moon;
  // The inputs and what the defaults resolved to, so that a run can be reproduced.
  out["utc"] = *utcText;
  out["delta_t_s"] = rounded(position.deltaTS, 1e3);
  out["dut1_s"] = options.dut1S;
  out["pressure_hpa"] = rounded(position.pressureHpa, 1e3);
  out["temperature_c"] = rounded(position.temperatureC, 1e3);
  std::cout << out.dump(2) << "\n";
  return 0;
}

} // namespace sim_demo
