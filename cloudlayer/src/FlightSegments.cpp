#include "cloudlayer/FlightSegments.h"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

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

double signedDistanceToNearest(std::span<const SphereBounds> spheres, const glm::dvec3& point)
{
  double best = std::numeric_limits<double>::infinity();
  for (const SphereBounds& s : spheres)
  {
    best = std::min(best, glm::length(point - s.centre) - s.radiusM);
  }
  return best;
}

} // namespace cloudlayer
