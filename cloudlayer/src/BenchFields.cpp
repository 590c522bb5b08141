#include "cloudlayer/BenchFields.h"

#include <cmath>
#include <sstream>

#include "cloudlayer/Errors.h"
#include "cloudlayer/StandardFlyby.h"

namespace cloudlayer
{

namespace
{
// A layer 1,000 m deep: CloudField spreads the bases over its lowest tenth (1,200-1,300 m);
// the clouds' own heights come from CloudBuilder.
constexpr double LAYER_DEPTH_M = 1000.0;

CloudFieldLayer cumulusLayer(CloudType type, double coverage, std::uint64_t seed)
{
  CloudFieldLayer layer;
  layer.type = type;
  layer.coverage = coverage;
  layer.baseMslM = STANDARD_FLYBY_BASE_MSL_M;
  layer.topMslM = STANDARD_FLYBY_BASE_MSL_M + LAYER_DEPTH_M;
  layer.seed = seed;
  return layer;
}
} // namespace

CloudFieldLayer standardFlybyLayer(const GeodeticPosition& origin, double halfSideM)
{
  const GeoFrame frame(origin); // validates the origin
  if (!(halfSideM >= 1000.0 && halfSideM <= 100000.0))
  {
    std::ostringstream message;
    message << "standard flyby field: half side: expected metres in [1000, 100000], found "
            << halfSideM;
    throw InputError(message.str());
  }
  const double h = halfSideM;
  const GeodeticPosition southWest = frame.enuToGeodetic({ -h, -h, STANDARD_FLYBY_BASE_MSL_M });
  const GeodeticPosition northEast = frame.enuToGeodetic({ h, h, STANDARD_FLYBY_BASE_MSL_M });
  // ENU points 10 km from the origin move the latitude monotonically only away from a pole.
  if (!(northEast.latitudeDeg > southWest.latitudeDeg) || std::abs(northEast.latitudeDeg) >= 89.9 ||
      std::abs(southWest.latitudeDeg) >= 89.9)
  {
    std::ostringstream message;
    message << "standard flyby field: origin latitude " << origin.latitudeDeg
            << ": expected a latitude whose square does not reach a pole";
    throw InputError(message.str());
  }
  CloudFieldLayer layer = cumulusLayer(STANDARD_FLYBY_CLOUD_TYPE, STANDARD_FLYBY_COVERAGE, STANDARD_FLYBY_SEED);
  layer.region = LatLonBox{ southWest.latitudeDeg, northEast.latitudeDeg, southWest.longitudeDeg,
    northEast.longitudeDeg };
  return layer;
}

CloudFieldLayer farFieldLayer(const GeodeticPosition& origin)
{
  const GeoFrame frame(origin); // validates the origin
  CloudFieldLayer layer = cumulusLayer(FAR_FIELD_CLOUD_TYPE, FAR_FIELD_COVERAGE, FAR_FIELD_SEED);
  layer.region = GeoCircle{ frame.origin().latitudeDeg, frame.origin().longitudeDeg,
    FAR_FIELD_RADIUS_M };
  return layer;
}

std::vector<Waypoint> farFieldFlight(double durationS, const GeodeticPosition& origin)
{
  if (!(std::isfinite(durationS) && durationS > 0.0))
  {
    std::ostringstream message;
    message << "far-field flight: duration: expected seconds > 0, found " << durationS;
    throw InputError(message.str());
  }
  const GeoFrame frame(origin);
  WaypointAttitude attitude;
  attitude.mode = AttitudeMode::Explicit;
  attitude.headingDeg = 90.0;
  attitude.pitchDeg = FAR_FIELD_FLIGHT_PITCH_DEG;
  std::vector<Waypoint> out;
  for (double t : { 0.0, durationS })
  {
    const GeodeticPosition p = frame.enuToGeodetic({ FLYBY_SPEED_MPS * t, 0.0, 0.0 });
    Waypoint w;
    w.timeS = t;
    w.latitudeDeg = p.latitudeDeg;
    w.longitudeDeg = p.longitudeDeg;
    w.altitudeMslM = FAR_FIELD_FLIGHT_ALTITUDE_M;
    w.attitude = attitude;
    out.push_back(w);
  }
  return out;
}

} // namespace cloudlayer
