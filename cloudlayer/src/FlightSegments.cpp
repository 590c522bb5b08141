#include "cloudlayer/FlightSegments.h"

#include <algorithm>
#include <limits>

namespace cloudlayer
{

std::string_view flightSegmentName(FlightSegment segment)
{
  switch (segment)
  {
    case FlightSegment::Outside:
      return "outside";
    case FlightSegment::Approach:
      return "approach";
    case FlightSegment::Inside:
      return "inside";
  }
  return "outside";
}

FlightSegment classifyFlightSegment(double distanceToNearestBoundsM, double switchDistanceM)
{
  if (distanceToNearestBoundsM <= 0.0)
  {
    return FlightSegment::Inside;
  }
  if (distanceToNearestBoundsM <= std::max(0.0, switchDistanceM))
  {
    return FlightSegment::Approach;
  }
  return FlightSegment::Outside;
}

double signedDistanceToNearest(std::span<const OrientedBox> bounds, const glm::dvec3& point)
{
  double best = std::numeric_limits<double>::infinity();
  for (const OrientedBox& box : bounds)
  {
    best = std::min(best, box.signedDistance(point));
  }
  return best;
}

FlightSegment flightSegmentAt(std::span<const OrientedBox> bounds,
  const glm::dvec3& point,
  double switchDistanceM)
{
  return classifyFlightSegment(signedDistanceToNearest(bounds, point), switchDistanceM);
}

} // namespace cloudlayer
