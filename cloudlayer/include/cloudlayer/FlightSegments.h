#pragma once
// Segments of a flight (CONTRACTS.md §6): a property of the path, the same for every benchmark
// case that flies it.
#include <span>
#include <string_view>

#include <glm/vec3.hpp>

namespace cloudlayer
{

enum class FlightSegment
{
  Outside,  ///< no cloud within the fly-through switch distance
  Approach, ///< within the switch distance of a cloud's bounds, not inside any
  Inside,   ///< the camera inside a cloud's bounds
};

/// "outside", "approach", "inside" (the keys of `segments` in bench.json).
std::string_view flightSegmentName(FlightSegment segment);

/// Default fly-through switch distance (metres from a cloud's bounds) used to mark the
/// `approach` segment until the cloud pass (issue #7) owns the setting.
inline constexpr double DEFAULT_SWITCH_DISTANCE_M = 200.0;

/// Classifies a camera position from its signed distance to the nearest cloud bounds
/// (metres; <= 0 means inside) and the fly-through switch distance (metres, >= 0).
/// NaN distance counts as outside (no cloud).
FlightSegment classifyFlightSegment(double distanceToNearestBoundsM, double switchDistanceM);

/// A sphere bounds (centre, radius in metres): the placeholder scene's stand-in for a cloud's
/// bounds until oriented bounds arrive with the cloud model.
struct SphereBounds
{
  glm::dvec3 centre{ 0.0 };
  double radiusM = 0.0;
};

/// Signed distance from `point` to the nearest sphere's surface (negative inside); +infinity
/// when there are no spheres.
double signedDistanceToNearest(std::span<const SphereBounds> spheres, const glm::dvec3& point);

} // namespace cloudlayer
