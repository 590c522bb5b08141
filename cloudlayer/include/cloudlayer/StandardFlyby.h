#pragma once
// The standard flyby of CONTRACTS.md §8 as a flight path: 80 m/s for 60 s (1,800 frames at
// 1/30 s), about 20 s approaching the cloud field from outside, 20 s passing through two clouds,
// 20 s climbing above the layer. Where it flies depends on where the field's clouds are, so the
// path is planned from their bounds: a pure function of the clouds' OrientedBoxes (in the local
// east-north-up frame of the scene origin, metres) and the origin.
//
// Plan: for every ordered pair of clouds (A, B) whose vertical extents overlap, the pass is the
// horizontal line through A's and B's centres at the middle of the overlap. The 20 s (1,600 m)
// through-window is centred on the stretch from entering A to leaving B, which must fit in it
// with the switch distance to spare at both ends, so that the first 20 s are `outside`. Four
// waypoints (0, 20, 40, 60 s), 1,600 m apart horizontally on that line, the last one
// FLYBY_TOP_CLEARANCE_M above the switch distance over the layer's highest top; the attitude is
// along the path. Among the pairs whose approach is clear (no cloud within the switch distance
// for the first 20 s) and that enter both clouds, the plan takes the one that spends least
// time inside or near other clouds while climbing, then prefers an approach that starts outside
// the field's horizontal extent, then the longest time inside the less-crossed of the two;
// ties go to the lower indices. Candidates are scored on the straight local-frame line with the
// path's own altitude profile, sampled every FLYBY_SCORE_STEP_S; the geodesic path differs from
// it by centimetres over these distances.
//
// Ground speed: the legs are 1,600 m apart on the local frame's line at the pass height, so the
// geodesic between their footpoints is shorter by the factor R / (R + h) (0.025 % at 1.6 km):
// 79.98 m/s, constant on all three legs. The climb adds its vertical speed on top. The level pass
// is at one altitude MSL (the height of the window's middle point).
#include <cstddef>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/FlightPath.h"
#include "cloudlayer/FlightSegments.h"
#include "cloudlayer/GeoFrame.h"

namespace cloudlayer
{

inline constexpr double FLYBY_SPEED_MPS = 80.0;     ///< ground speed (metres per second)
inline constexpr double FLYBY_PHASE_S = 20.0;       ///< each of approach, through, climb (seconds)
inline constexpr double FLYBY_DURATION_S = 60.0;    ///< the whole flight (seconds)
inline constexpr double FLYBY_FRAME_S = 1.0 / 30.0; ///< the benchmark's simulation step
/// Height (metres) the end of the climb clears the layer's top by, beyond the switch distance.
inline constexpr double FLYBY_TOP_CLEARANCE_M = 50.0;
/// Sampling step (seconds) of the candidate scoring.
inline constexpr double FLYBY_SCORE_STEP_S = 0.25;

/// The planned flyby.
struct StandardFlyby
{
  std::vector<Waypoint> waypoints;         ///< at 0, 20, 40, 60 s; attitude along the path
  /// The same points in the local frame (metres): on the planned line to the Earth's curvature
  /// (the level pass is at one altitude, so its local z sags by d^2 / 2R, 8 m at 10 km).
  std::vector<glm::dvec3> waypointsLocalM;
  std::size_t firstCloud = 0;              ///< index of the cloud entered first
  std::size_t secondCloud = 0;             ///< index of the second cloud
  double passHeightM = 0.0;                ///< local-frame z of the level pass (metres)
  double layerTopM = 0.0;                  ///< highest top of any cloud's bounds, local z (metres)
};

/// Plans the flyby through `clouds` (bounds in the local ENU frame of `origin`, metres) with
/// fly-through switch distance `switchDistanceM` (metres, >= 0). Throws InputError when the
/// origin is out of range, the switch distance is negative or NaN, there are fewer than two
/// clouds, a box is not finite, or no pair of clouds admits the plan (a clear 20 s approach and
/// both clouds entered within the 20 s window).
StandardFlyby planStandardFlyby(std::span<const OrientedBox> clouds,
  const GeodeticPosition& origin,
  double switchDistanceM = DEFAULT_SWITCH_DISTANCE_M);

} // namespace cloudlayer
