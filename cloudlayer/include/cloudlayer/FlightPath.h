#pragma once
// A scripted flight path: timed waypoints on the WGS84 ellipsoid, interpolated along the
// geodesic of each leg (GeographicLib::GeodesicLine), with a camera attitude at every instant.
// sample(t) is what a benchmark or sim_demo flies, one call per frame.
//
// Interpolation scheme (all C1 in time, so no speed or rate jumps beyond what the waypoint times
// imply):
// - Along-path distance: D(t), the cumulative geodesic distance, is a piecewise-cubic Hermite of
//   the waypoint times with monotone tangents (Fritsch-Butland weighted harmonic mean of the two
//   adjacent leg speeds; the end tangents are the first and last leg's own mean speed). D never
//   goes backwards, the ground speed is continuous at waypoints, and a leg between two waypoints
//   with no neighbours (or between legs of equal mean speed) is flown at constant speed.
// - Altitude: the same monotone cubic Hermite over time of the waypoint altitudes: on each leg the
//   altitude stays between its two waypoints' altitudes (no overshoot); a waypoint that is a local
//   extremum gets a zero vertical speed.
// - Attitude, per waypoint one of:
//   * along the path: heading from the geodesic azimuth at the current point (degrees clockwise
//     from true north in the local east-north-up frame), pitch the climb angle atan2(climb rate,
//     ground speed). The azimuth jumps at a waypoint by the turn angle; that jump is spread over a
//     turn window centred on the waypoint (a quintic smootherstep, C2), so the heading is
//     continuous and its rate C1. The window lasts |turn| / PATH_TURN_RATE_DEG_PER_S, at most the
//     shorter adjacent leg's duration. Positions stay on the geodesics (the heading leads into and
//     lags out of the turn; the track is not filleted). Roll is the coordinated-turn bank
//     atan(V * turn rate / g) from the rounding's turn rate (a geodesic itself does not turn),
//     V the ground speed, limited to +-PATH_MAX_BANK_DEG; it is continuous and zero away from
//     turns.
//   * explicit heading/pitch/roll (degrees; heading clockwise from true north, pitch nose up,
//     roll right wing down).
//   * look at a target (lat, lon, altitude MSL): the camera points from the current position at
//     the target with no roll (up is the local vertical's part across the view); when the target
//     is straight above or below, up is the along-path heading's horizontal direction.
//   On a leg the orientations given by its two waypoints' attitudes (each evaluated at the current
//   time and place) are blended by quaternion slerp on the shortest arc, with weight the leg's
//   time fraction. So two explicit attitudes are slerped; two along-path (or two look-at at the
//   same target) ends give exactly that attitude; mixed ends blend. At a waypoint both adjacent
//   legs give that waypoint's attitude, so the orientation is continuous there (no flips).
//   Orientations are handled in ECEF, so a leg over a pole is continuous even though the local
//   heading swings by 180 degrees at the pole (north up to it, south after it).
// - Times before the first waypoint give exactly the pose at the first waypoint's time, times
//   after the last the pose at the last's (clamped: the camera waits there; the reported speeds
//   are those of the end time).
//
// Heights: altitudes above mean sea level are taken as heights above the WGS84 ellipsoid
// (GeoFrame.h). The path is pure and immutable once built: sample() is const and thread-safe.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "cloudlayer/GeoFrame.h"

namespace cloudlayer
{

/// Turn rate (degrees per second) used to size the rounding of turns of along-path attitude: the
/// standard-rate turn of instrument flying (360 degrees in two minutes).
inline constexpr double PATH_TURN_RATE_DEG_PER_S = 3.0;
/// Largest bank (degrees) the coordinated-turn roll takes.
inline constexpr double PATH_MAX_BANK_DEG = 60.0;
/// Standard gravity (m/s^2) for the coordinated-turn bank.
inline constexpr double STANDARD_GRAVITY_MPS2 = 9.80665;
/// Smallest distance (metres) from a waypoint to its look-at target.
inline constexpr double PATH_MIN_LOOK_AT_DISTANCE_M = 1.0;

/// How a waypoint gives the camera's attitude.
enum class AttitudeMode
{
  AlongPath, ///< heading along the geodesic, pitch the climb angle, roll the turn's bank
  Explicit,  ///< headingDeg, pitchDeg, rollDeg
  LookAt,    ///< towards `target`, no roll
};

/// The attitude of a waypoint.
struct WaypointAttitude
{
  AttitudeMode mode = AttitudeMode::AlongPath;
  double headingDeg = 0.0; ///< Explicit: clockwise from true north, any finite value
  double pitchDeg = 0.0;   ///< Explicit: nose up, in [-90, 90]
  double rollDeg = 0.0;    ///< Explicit: right wing down, in [-180, 180]
  /// LookAt: the target; heightM is its altitude MSL (metres), in the GeoFrame.h height range.
  GeodeticPosition target;
};

/// One timed waypoint.
struct Waypoint
{
  double timeS = 0.0;        ///< seconds, finite, strictly increasing along the path
  double latitudeDeg = 0.0;  ///< degrees, in [-90, 90]
  double longitudeDeg = 0.0; ///< degrees, any finite value
  /// Altitude above mean sea level (metres), in [GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M].
  double altitudeMslM = 0.0;
  WaypointAttitude attitude;
};

/// What is wrong with a list of waypoints: the waypoint's index, the key (the path-file key:
/// `time_s`, `lat_deg`, `lon_deg`, `alt_msl_m`, `heading_deg`, `pitch_deg`, `roll_deg`,
/// `look_at.lat_deg`, `look_at.lon_deg`, `look_at.alt_msl_m`, `look_at`; empty for the list
/// itself), what was expected and what was found. The file reader turns it into a
/// `FILE:LINE:COL: error: waypoints[I].KEY: expected ..., found ...` line.
struct WaypointProblem
{
  std::size_t index = 0;
  std::string key;
  std::string expected;
  std::string found;

  /// `flight path: waypoint I: KEY: expected ..., found ...` (or `flight path: waypoints: ...`).
  std::string message() const;
};

/// The first problem with `waypoints` (fewer than two, a time not finite or not after the
/// previous one, a coordinate out of range, an attitude value out of range, a look-at target
/// within PATH_MIN_LOOK_AT_DISTANCE_M of its waypoint), or nothing when they make a path.
std::optional<WaypointProblem> findWaypointProblem(const std::vector<Waypoint>& waypoints);

/// The camera's pose at one instant.
struct FlightPose
{
  double timeS = 0.0;        ///< the sampled time after clamping
  GeodeticPosition position; ///< longitude in [-180, 180); heightM is the altitude MSL
  glm::dvec3 positionEcefM{ 0.0 };
  double headingDeg = 0.0;                ///< in [0, 360), clockwise from true north
  double pitchDeg = 0.0;                  ///< in [-90, 90], nose up
  double rollDeg = 0.0;                   ///< in (-180, 180], right wing down
  glm::dvec3 forwardEnu{ 0.0, 1.0, 0.0 }; ///< unit view direction, local ENU at `position`
  glm::dvec3 upEnu{ 0.0, 0.0, 1.0 };      ///< unit camera up, local ENU, across `forwardEnu`
  glm::dvec3 forwardEcef{ 0.0 };          ///< the same directions in ECEF
  glm::dvec3 upEcef{ 0.0 };
  /// Rotation from camera axes (x forward, y right, z down: aircraft body axes) to ECEF. Its sign
  /// is arbitrary (q and -q are the same rotation).
  glm::dquat cameraToEcef{ 1.0, 0.0, 0.0, 0.0 };
  double groundSpeedMps = 0.0; ///< dD/dt along the geodesic (metres per second)
  double climbRateMps = 0.0;   ///< d(altitude)/dt
  std::size_t leg = 0;         ///< index of the leg (waypoints leg, leg + 1) holding timeS
};

/// A validated flight path. Copyable; sample() is const.
class FlightPath
{
public:
  /// Throws InputError with WaypointProblem::message() when findWaypointProblem finds one.
  explicit FlightPath(std::vector<Waypoint> waypoints);

  const std::vector<Waypoint>& waypoints() const { return mWaypoints; }
  double startTimeS() const { return mWaypoints.front().timeS; }
  double endTimeS() const { return mWaypoints.back().timeS; }
  /// Geodesic length (metres, on the ellipsoid) of leg `leg` (waypoints leg, leg + 1).
  double legLengthM(std::size_t leg) const;
  /// Sum of the legs' geodesic lengths (metres).
  double totalLengthM() const { return mCumulativeM.back(); }
  /// Geodesic distance flown (metres) at time `timeS` (clamped to the waypoint times).
  double distanceAtM(double timeS) const;

  /// The pose at `timeS` (seconds), clamped to [startTimeS(), endTimeS()]. Throws InputError
  /// when `timeS` is NaN or infinite (a caller's bug, caught before it reaches a camera).
  FlightPose sample(double timeS) const;

private:
  struct Leg
  {
    double startAzimuthDeg = 0.0; ///< geodesic azimuth at the leg's first waypoint
    double lengthM = 0.0;         ///< geodesic length
  };
  struct Turn
  {
    double timeS = 0.0;
    double angleDeg = 0.0; ///< signed heading jump at the waypoint (-180, 180]
    double windowS = 0.0;  ///< duration of the rounding, centred on timeS
  };

  double clampTime(double timeS) const;
  std::size_t legAt(double timeS) const;
  double altitudeAt(double timeS, std::size_t leg, double* rate) const;
  double distanceAt(double timeS, std::size_t leg, double* rate) const;
  /// Heading correction (degrees) of the turn rounding at `timeS`, and its rate (deg/s).
  double turnCorrectionDeg(double timeS, double* rateDegPerS) const;

  std::vector<Waypoint> mWaypoints;
  std::vector<double> mCumulativeM;   ///< D at each waypoint
  std::vector<double> mDistanceSlope; ///< Hermite tangent of D at each waypoint (m/s)
  std::vector<double> mAltitudeSlope; ///< Hermite tangent of altitude at each waypoint (m/s)
  std::vector<Turn> mTurns;
  std::vector<Leg> mLegs;
};

} // namespace cloudlayer
