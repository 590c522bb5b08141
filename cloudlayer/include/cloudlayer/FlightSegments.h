#pragma once
// Segments of a flight (CONTRACTS.md §6): a property of the path, the same for every benchmark
// case that flies it. A camera is `inside` a cloud when it is inside the cloud's own bounds (its
// OrientedBox, Cloud.h: fitBounds of the particles), in `approach` within the fly-through switch
// distance of the nearest bounds, `outside` otherwise.
#include <span>
#include <string_view>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"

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

/// Signed distance (metres) from `point` to the nearest cloud bounds: the minimum over the boxes
/// of OrientedBox::signedDistance (Cloud.h; negative inside, so where boxes overlap the deepest
/// wins); +infinity when there are no boxes. `point` and the boxes in one frame (a cloud's bounds
/// placed in the scene's local frame, or all in ECEF).
double signedDistanceToNearest(std::span<const OrientedBox> bounds, const glm::dvec3& point);

/// The segment of a camera at `point` among clouds with `bounds`: classifyFlightSegment of
/// signedDistanceToNearest, with the default switch distance unless another is given.
FlightSegment flightSegmentAt(std::span<const OrientedBox> bounds,
  const glm::dvec3& point,
  double switchDistanceM = DEFAULT_SWITCH_DISTANCE_M);

} // namespace cloudlayer
