#include "cloudlayer/FlightPathFile.h"

#include <cstdio>
#include <optional>
#include <sstream>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
const NumberRange& latitudeRange()
{
  static const NumberRange range = NumberRange::closed(-90.0, 90.0, "degrees");
  return range;
}

const NumberRange& longitudeRange()
{
  static const NumberRange range = NumberRange::finite("degrees");
  return range;
}

const NumberRange& altitudeRange()
{
  static const NumberRange range =
    NumberRange::closed(GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M, "metres");
  return range;
}

GeodeticPosition readTarget(const ConfigTable& t)
{
  t.checkKeys({ "lat_deg", "lon_deg", "alt_msl_m" });
  return { t.number("lat_deg", latitudeRange()),
    t.number("lon_deg", longitudeRange()),
    t.number("alt_msl_m", altitudeRange()) };
}

Waypoint readWaypoint(const ConfigTable& t)
{
  t.checkKeys({ "time_s",
    "lat_deg",
    "lon_deg",
    "alt_msl_m",
    "heading_deg",
    "pitch_deg",
    "roll_deg",
    "look_at" });
  Waypoint w;
  w.timeS = t.number("time_s", NumberRange::finite("seconds"));
  w.latitudeDeg = t.number("lat_deg", latitudeRange());
  w.longitudeDeg = t.number("lon_deg", longitudeRange());
  w.altitudeMslM = t.number("alt_msl_m", altitudeRange());
  const std::optional<std::string> attitude = t.whichOf({ "heading_deg", "look_at" }, false);
  if (attitude != "heading_deg")
  {
    for (const char* key : { "pitch_deg", "roll_deg" })
    {
      if (const auto value = t.find(key))
      {
        value->fail("heading_deg with it (pitch_deg and roll_deg belong to an explicit attitude)",
          std::string(key) + " without heading_deg");
      }
    }
  }
  if (attitude == "heading_deg")
  {
    w.attitude.mode = AttitudeMode::Explicit;
    w.attitude.headingDeg = t.number("heading_deg", NumberRange::finite("degrees"));
    w.attitude.pitchDeg =
      t.optionalNumber("pitch_deg", NumberRange::closed(-90.0, 90.0, "degrees")).value_or(0.0);
    w.attitude.rollDeg =
      t.optionalNumber("roll_deg", NumberRange::closed(-180.0, 180.0, "degrees")).value_or(0.0);
  }
  else if (attitude == "look_at")
  {
    w.attitude.mode = AttitudeMode::LookAt;
    w.attitude.target = readTarget(t.table("look_at"));
  }
  return w;
}

std::string quoted(const std::string& text)
{
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}
} // namespace

FlightPathFile readFlightPath(const ConfigTable& table)
{
  table.checkKeys({ "description", "waypoints" });
  FlightPathFile out;
  out.description = table.optionalString("description").value_or("");
  const std::vector<ConfigTable> tables = table.tables("waypoints", 2);
  for (const ConfigTable& t : tables)
  {
    out.waypoints.push_back(readWaypoint(t));
  }
  if (const auto problem = findWaypointProblem(out.waypoints))
  {
    // Locate the problem at its value: `look_at.lat_deg` is lat_deg of the look_at table.
    ConfigTable holder = tables.at(problem->index);
    std::string key = problem->key;
    if (const auto dot = key.find('.'); dot != std::string::npos)
    {
      holder = holder.table(key.substr(0, dot));
      key = key.substr(dot + 1);
    }
    if (const auto value = holder.find(key))
    {
      value->fail(problem->expected, problem->found);
    }
    holder.fail(holder.pathOf(key), problem->expected, problem->found);
  }
  return out;
}

FlightPathFile loadFlightPathFile(const std::filesystem::path& file)
{
  return readFlightPath(ConfigDocument::load(file).root());
}

std::string formatFlightPath(const FlightPathFile& path)
{
  if (const auto problem = findWaypointProblem(path.waypoints))
  {
    throw InputError(problem->message());
  }
  std::ostringstream out;
  if (!path.description.empty())
  {
    out << "description = " << quoted(path.description) << "\n";
  }
  for (const Waypoint& w : path.waypoints)
  {
    out << "\n[[waypoints]]\n";
    out << "time_s = " << formatNumber(w.timeS) << "\n";
    out << "lat_deg = " << formatNumber(w.latitudeDeg) << "\n";
    out << "lon_deg = " << formatNumber(w.longitudeDeg) << "\n";
    out << "alt_msl_m = " << formatNumber(w.altitudeMslM) << "\n";
    switch (w.attitude.mode)
    {
      case AttitudeMode::AlongPath:
        break;
      case AttitudeMode::Explicit:
        out << "heading_deg = " << formatNumber(w.attitude.headingDeg) << "\n";
        out << "pitch_deg = " << formatNumber(w.attitude.pitchDeg) << "\n";
        out << "roll_deg = " << formatNumber(w.attitude.rollDeg) << "\n";
        break;
      case AttitudeMode::LookAt:
        out << "look_at = { lat_deg = " << formatNumber(w.attitude.target.latitudeDeg)
            << ", lon_deg = " << formatNumber(w.attitude.target.longitudeDeg)
            << ", alt_msl_m = " << formatNumber(w.attitude.target.heightM) << " }\n";
        break;
    }
  }
  return out.str();
}

} // namespace cloudlayer
