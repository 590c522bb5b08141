#include "cloudlayer/FreeFlightCamera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double DEG = 3.14159265358979323846 / 180.0;

std::string number(double v)
{
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

void requirePositive(const char* field, double v)
{
  if (!(v > 0.0) || !std::isfinite(v))
  {
    throw InputError(std::string("free flight: ") + field +
      ": expected a finite number > 0, found " + number(v));
  }
}

bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double clampAxis(double v)
{
  return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0;
}

// The orientation whose body axes are `forward` (x), `right` (y) and `down` (z), all unit and
// orthogonal.
glm::dquat fromAxes(const glm::dvec3& forward, const glm::dvec3& right, const glm::dvec3& down)
{
  const glm::dmat3 m(forward, right, down); // columns: images of body x, y, z
  return glm::normalize(glm::quat_cast(m));
}

// A unit direction on the horizon for the heading of `state`; from the up vector (or the down
// vector when inverted) when looking straight up or down.
glm::dvec3 horizontalHeading(const FreeFlightState& state)
{
  const glm::dvec3 f = freeFlightForward(state);
  glm::dvec3 h(f.x, f.y, 0.0);
  if (glm::length(h) < 1e-9)
  {
    // Nose vertical: the heading the camera's top (looking up) or bottom points to... the up
    // vector points where the nose was heading before it came up to the vertical.
    const glm::dvec3 u = freeFlightUp(state);
    h = f.z > 0.0 ? glm::dvec3(-u.x, -u.y, 0.0) : glm::dvec3(u.x, u.y, 0.0);
    if (glm::length(h) < 1e-9)
    {
      h = glm::dvec3(0.0, 1.0, 0.0);
    }
  }
  return glm::normalize(h);
}
} // namespace

void validateFreeFlightSettings(const FreeFlightSettings& s)
{
  requirePositive("climbSpeedMps", s.climbSpeedMps);
  requirePositive("yawRateDegPerS", s.yawRateDegPerS);
  requirePositive("pitchRateDegPerS", s.pitchRateDegPerS);
  requirePositive("rollRateDegPerS", s.rollRateDegPerS);
  requirePositive("fastFactor", s.fastFactor);
  requirePositive("mouseDegPerPixel", s.mouseDegPerPixel);
  requirePositive("minSpeedMps", s.minSpeedMps);
  requirePositive("maxSpeedMps", s.maxSpeedMps);
  if (!(s.maxSpeedMps >= s.minSpeedMps))
  {
    throw InputError("free flight: maxSpeedMps: expected >= minSpeedMps (" +
      number(s.minSpeedMps) + "), found " + number(s.maxSpeedMps));
  }
  if (!std::isfinite(s.minHeightM))
  {
    throw InputError("free flight: minHeightM: expected a finite number, found " +
      number(s.minHeightM));
  }
}

FreeFlightState freeFlightFromPose(const glm::dvec3& positionM,
  const glm::dvec3& forward,
  const glm::dvec3& up,
  double speedMps)
{
  if (!finite(positionM) || !finite(forward) || !finite(up) || !std::isfinite(speedMps))
  {
    throw InputError("free flight: pose: expected finite position, forward, up and speed");
  }
  if (!(glm::length(forward) > 0.0))
  {
    throw InputError("free flight: pose: expected a non-zero forward direction");
  }
  const glm::dvec3 f = glm::normalize(forward);
  const glm::dvec3 across = up - glm::dot(up, f) * f;
  if (!(glm::length(across) > 1e-9 * std::max(1.0, glm::length(up))))
  {
    throw InputError("free flight: pose: expected an up direction not parallel to forward");
  }
  const glm::dvec3 u = glm::normalize(across);
  const glm::dvec3 right = glm::cross(f, u); // x forward, z down: y = z x x = -u x f = f x u
  FreeFlightState state;
  state.positionM = positionM;
  state.orientation = fromAxes(f, right, -u);
  const FreeFlightSettings defaults;
  state.speedMps = std::clamp(speedMps, defaults.minSpeedMps, defaults.maxSpeedMps);
  return state;
}

glm::dvec3 freeFlightForward(const FreeFlightState& state)
{
  return glm::normalize(state.orientation * glm::dvec3(1.0, 0.0, 0.0));
}

glm::dvec3 freeFlightUp(const FreeFlightState& state)
{
  return glm::normalize(state.orientation * glm::dvec3(0.0, 0.0, -1.0));
}

glm::dvec3 freeFlightRight(const FreeFlightState& state)
{
  return glm::normalize(state.orientation * glm::dvec3(0.0, 1.0, 0.0));
}

FreeFlightState stepFreeFlight(const FreeFlightState& state,
  const FreeFlightInput& input,
  double dtS,
  const FreeFlightSettings& settings)
{
  validateFreeFlightSettings(settings);
  if (!(dtS >= 0.0) || !std::isfinite(dtS))
  {
    throw InputError("free flight: dt: expected a finite number of seconds >= 0, found " +
      number(dtS));
  }
  FreeFlightState next = state;
  // Body angular velocity (rad/s): roll about x, pitch about y, yaw about z (z down: a positive
  // rotation about it turns the nose right; about y (right) it lifts the nose; about x it
  // lowers the right wing).
  const glm::dvec3 omega(clampAxis(input.roll) * settings.rollRateDegPerS * DEG,
    clampAxis(input.pitch) * settings.pitchRateDegPerS * DEG,
    clampAxis(input.yaw) * settings.yawRateDegPerS * DEG);
  const double angle = glm::length(omega) * dtS;
  if (angle > 0.0)
  {
    const glm::dquat turn = glm::angleAxis(angle, glm::normalize(omega));
    next.orientation = glm::normalize(state.orientation * turn);
  }
  const double fast = input.fast ? settings.fastFactor : 1.0;
  const glm::dvec3 forward = freeFlightForward(state);
  next.positionM += forward * (clampAxis(input.thrust) * state.speedMps * fast * dtS);
  next.positionM.z += clampAxis(input.climb) * settings.climbSpeedMps * fast * dtS;
  next.positionM.z = std::max(next.positionM.z, settings.minHeightM);
  return next;
}

FreeFlightState mouseLookFreeFlight(const FreeFlightState& state,
  double dxPixels,
  double dyPixels,
  const FreeFlightSettings& settings)
{
  validateFreeFlightSettings(settings);
  if (!std::isfinite(dxPixels) || !std::isfinite(dyPixels))
  {
    throw InputError("free flight: mouse look: expected finite pixel deltas, found " +
      number(dxPixels) + ", " + number(dyPixels));
  }
  const double k = settings.mouseDegPerPixel * DEG;
  // Yaw about the world vertical (+z up: a positive angle turns left, so a drag right is a
  // negative one), applied in the world frame; pitch about the body's right axis, in the body
  // frame.
  const glm::dquat yaw = glm::angleAxis(-dxPixels * k, glm::dvec3(0.0, 0.0, 1.0));
  const glm::dquat pitch = glm::angleAxis(dyPixels * k, glm::dvec3(0.0, 1.0, 0.0));
  FreeFlightState next = state;
  next.orientation = glm::normalize(yaw * state.orientation * pitch);
  return next;
}

FreeFlightState scaleFreeFlightSpeed(const FreeFlightState& state,
  double factor,
  const FreeFlightSettings& settings)
{
  validateFreeFlightSettings(settings);
  requirePositive("speed factor", factor);
  FreeFlightState next = state;
  next.speedMps = std::clamp(state.speedMps * factor, settings.minSpeedMps, settings.maxSpeedMps);
  return next;
}

FreeFlightState levelFreeFlight(const FreeFlightState& state)
{
  const glm::dvec3 f = horizontalHeading(state);
  const glm::dvec3 down(0.0, 0.0, -1.0);
  FreeFlightState next = state;
  next.orientation = fromAxes(f, glm::cross(down, f), down);
  return next;
}

FreeFlightAttitude freeFlightAttitude(const FreeFlightState& state)
{
  const glm::dvec3 f = freeFlightForward(state);
  const glm::dvec3 u = freeFlightUp(state);
  const glm::dvec3 r = freeFlightRight(state);
  FreeFlightAttitude a;
  a.pitchDeg = std::asin(std::clamp(f.z, -1.0, 1.0)) / DEG;
  const glm::dvec3 h = horizontalHeading(state);
  double heading = std::atan2(h.x, h.y) / DEG;
  if (heading < 0.0)
  {
    heading += 360.0;
  }
  a.headingDeg = heading >= 360.0 ? 0.0 : heading;
  if (std::hypot(f.x, f.y) > 1e-9)
  {
    a.rollDeg = std::atan2(-r.z, u.z) / DEG;
    if (a.rollDeg <= -180.0)
    {
      a.rollDeg = 180.0;
    }
  }
  return a;
}

} // namespace cloudlayer
