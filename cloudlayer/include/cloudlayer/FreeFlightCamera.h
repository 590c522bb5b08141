#pragma once
// The free-flight camera of `sim_demo view`: a position and an orientation in the render frame
// (FloatingOrigin.h: metres, east-north-up at the render origin, the ground at z = 0), moved
// once per frame from what the user holds (FreeFlightInput) and how long the frame took.
//
// The orientation is a unit quaternion from the camera's body axes (x forward, y right, z down:
// the aircraft axes FlightPose uses) to the render frame. It is never taken apart into Euler
// angles to be put back together, and the view up handed to the renderer is the body's own up
// (-z), not the world vertical: so looking straight up or down is an ordinary attitude, and
// pitching through +-90 degrees carries on over the top (as a loop does) with no flip and no
// singular frame (a look-at with a fixed world up would spin the view there).
//
// Keyboard rates are about the body axes (rudder, elevator, ailerons): yaw about body z, pitch
// about body y, roll about body x, combined into one rotation of angle |w| dt about the angular
// velocity w (so the result does not depend on an order of the three). Mouse look turns about
// the world vertical (yaw: a drag sideways keeps the horizon level) and the body's right axis
// (pitch). Translation: along the view direction (thrust) at the cruise speed, and along the
// world vertical (climb), both times the fast factor while shift is held; the camera stays at
// least minHeightM above the ground plane.
#include <numbers>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace cloudlayer
{

/// Cruise speed (m/s) of a new free-flight camera: about a light aircraft's approach speed.
inline constexpr double DEFAULT_FREE_FLIGHT_SPEED_MPS = 60.0;

/// How fast the controls move the camera. Every field finite and > 0 (minHeightM may be any
/// finite value); validateFreeFlightSettings says which is not.
struct FreeFlightSettings
{
  double climbSpeedMps = 20.0;     ///< vertical speed of Q/E (m/s), before the fast factor
  double yawRateDegPerS = 30.0;    ///< rudder (A/D)
  double pitchRateDegPerS = 30.0;  ///< elevator (arrows up/down)
  double rollRateDegPerS = 60.0;   ///< ailerons (arrows left/right)
  double fastFactor = 5.0;         ///< shift: speeds (not turn rates) times this
  double mouseDegPerPixel = 0.2;   ///< mouse look (degrees per pixel dragged)
  double minSpeedMps = 1.0;        ///< cruise speed range of SpeedUp/SpeedDown
  double maxSpeedMps = 2000.0;
  double minHeightM = 2.0;         ///< lowest camera z (metres above the ground plane z = 0)
};

/// Throws InputError (`free flight: FIELD: expected ..., found ...`) for a bad field.
void validateFreeFlightSettings(const FreeFlightSettings& settings);

/// The camera.
struct FreeFlightState
{
  glm::dvec3 positionM{ 0.0, 0.0, 100.0 }; ///< render frame (metres)
  /// Body (x forward, y right, z down) to render frame, unit (w, x, y, z). The default looks
  /// north (+y), level: half a turn about (1, 1, 0).
  glm::dquat orientation{ 0.0, std::numbers::sqrt2 / 2.0, std::numbers::sqrt2 / 2.0, 0.0 };
  double speedMps = DEFAULT_FREE_FLIGHT_SPEED_MPS; ///< cruise speed of W/S
};

/// What the user holds this frame; each axis in [-1, 1] (clamped), positive as named.
struct FreeFlightInput
{
  double thrust = 0.0; ///< +1 forward along the view (W), -1 back (S)
  double climb = 0.0;  ///< +1 up along the world vertical (E), -1 down (Q)
  double yaw = 0.0;    ///< +1 nose right (D), -1 left (A)
  double pitch = 0.0;  ///< +1 nose up, -1 nose down
  double roll = 0.0;   ///< +1 right wing down, -1 left wing down
  bool fast = false;   ///< shift held: speeds times fastFactor
};

/// The camera at `positionM` looking along `forward` with `up` (any length; up need not be
/// exactly across forward: its part across forward is used). Throws InputError for a
/// non-finite value, a zero forward, or an up parallel to forward. Speed in
/// [minSpeedMps, maxSpeedMps] of the default settings (clamped).
FreeFlightState freeFlightFromPose(const glm::dvec3& positionM,
  const glm::dvec3& forward,
  const glm::dvec3& up,
  double speedMps = DEFAULT_FREE_FLIGHT_SPEED_MPS);

/// Unit view direction (body x) in the render frame.
glm::dvec3 freeFlightForward(const FreeFlightState& state);
/// Unit camera up (body -z) in the render frame, across the forward direction.
glm::dvec3 freeFlightUp(const FreeFlightState& state);
/// Unit right (body y).
glm::dvec3 freeFlightRight(const FreeFlightState& state);

/// One frame: `input` held for `dtS` seconds (finite, >= 0). Pure. Throws InputError for a bad
/// dt or bad settings. The orientation stays unit (re-normalised each step).
FreeFlightState stepFreeFlight(const FreeFlightState& state,
  const FreeFlightInput& input,
  double dtS,
  const FreeFlightSettings& settings = {});

/// Mouse look for a drag of (dxPixels, dyPixels), x to the right, y up (VTK's event
/// coordinates): dragging right turns the view right (about the world vertical), dragging up
/// looks up (about the body's right axis). Pure; throws InputError for non-finite deltas.
FreeFlightState mouseLookFreeFlight(const FreeFlightState& state,
  double dxPixels,
  double dyPixels,
  const FreeFlightSettings& settings = {});

/// The cruise speed times `factor` (finite, > 0), clamped to [minSpeedMps, maxSpeedMps].
FreeFlightState scaleFreeFlightSpeed(const FreeFlightState& state,
  double factor,
  const FreeFlightSettings& settings = {});

/// Wings level and nose on the horizon, heading kept (when looking straight up or down, the
/// heading of the camera's up, or of its down when inverted). Position and speed kept. Pure.
FreeFlightState levelFreeFlight(const FreeFlightState& state);

/// Heading, pitch and roll for display (degrees): heading clockwise from the render frame's
/// north (+y) in [0, 360), pitch nose up in [-90, 90], roll right wing down in (-180, 180]. At
/// pitch +-90 heading and roll are not defined; roll is then 0 and heading that of the up
/// vector (as levelFreeFlight).
struct FreeFlightAttitude
{
  double headingDeg = 0.0;
  double pitchDeg = 0.0;
  double rollDeg = 0.0;
};
FreeFlightAttitude freeFlightAttitude(const FreeFlightState& state);

} // namespace cloudlayer
