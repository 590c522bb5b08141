#pragma once
// The flight-path file format (`config/paths/*.toml`, documented key by key in config/README.md,
// "Flight paths"): a list of timed waypoints, each with an optional attitude, read and validated
// with ConfigReader so that every bad value is one line `FILE:LINE:COL: error: KEY.PATH: expected
// ..., found ...` located at the value. Reading gives the waypoints of a FlightPath (FlightPath.h);
// writing gives the text back (the standard flyby planned for a field is written this way).
//
//     description = "Across the North Pole"   # optional
//     [[waypoints]]
//     time_s = 0
//     lat_deg = 88.0
//     lon_deg = -30.0
//     alt_msl_m = 11000
//     # no attitude keys: along the path; or an explicit attitude:
//     #   heading_deg = 90    pitch_deg = 0 (default)    roll_deg = 0 (default)
//     # or a target to look at:
//     #   look_at = { lat_deg = 46.5, lon_deg = 7.9, alt_msl_m = 4158 }
#include <filesystem>
#include <string>
#include <vector>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/FlightPath.h"

namespace cloudlayer
{

/// A flight-path file's content.
struct FlightPathFile
{
  std::string description;         ///< optional free text ("" when absent)
  std::vector<Waypoint> waypoints; ///< at least two, valid for FlightPath
};

/// Reads a flight path from `table` (a file's root, or a table of a scene file): keys
/// `description` (optional string) and `waypoints` (an array of at least two tables). Every value
/// is checked (unknown keys, types, ranges) and so is the list (times strictly increasing, a
/// look-at target away from its waypoint: findWaypointProblem), each error located at the value.
FlightPathFile readFlightPath(const ConfigTable& table);

/// Loads and reads `file` (ConfigDocument::load, then readFlightPath).
FlightPathFile loadFlightPathFile(const std::filesystem::path& file);

/// The TOML text of `path`, in the format readFlightPath reads; numbers are written in their
/// shortest exact form (formatNumber), so reading the text back gives the same doubles. Throws
/// InputError when findWaypointProblem finds a problem (nothing invalid is written).
std::string formatFlightPath(const FlightPathFile& path);

} // namespace cloudlayer
