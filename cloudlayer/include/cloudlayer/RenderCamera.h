#pragma once
// The camera for rendering: a flight path's pose (FlightPath.h, double, ECEF and local ENU) put
// into the floating origin's render frame (FloatingOrigin.h, float, east-north-up at the current
// origin), re-centring the frame first when the camera has gone too far from its origin. This is
// the one place where FlightPath and FloatingOrigin meet; the VTK side only copies the result
// into a vtkCamera (position, focal point = position + forward, view up).
#include <optional>

#include <glm/vec3.hpp>

#include "cloudlayer/FlightPath.h"
#include "cloudlayer/FloatingOrigin.h"

namespace cloudlayer
{

/// A camera in render coordinates (metres, float, the render frame's east-north-up axes).
struct RenderCameraPose
{
  glm::vec3 positionM{ 0.0f };
  glm::vec3 forward{ 0.0f, 1.0f, 0.0f }; ///< unit view direction
  glm::vec3 up{ 0.0f, 0.0f, 1.0f };      ///< unit camera up, across `forward`
};

/// `pose` in the render frame of `origin` as it is (no re-centring). Does not throw.
RenderCameraPose renderCameraPose(const FlightPose& pose, const FloatingOrigin& origin);

/// One frame's camera.
struct FlownCamera
{
  FlightPose pose;                    ///< the path's pose at the (clamped) time
  RenderCameraPose render;            ///< that pose in the render frame after re-centring
  std::optional<RenderRebase> rebase; ///< set when this frame re-centred the render frame
};

/// Once per frame: samples `path` at `timeS` (seconds), lets `origin` re-centre on the camera
/// (FloatingOrigin::update), then gives the pose in the (new) render frame. So the camera is
/// never further than origin.recentreDistanceM() from the render origin. Throws as
/// FlightPath::sample (a non-finite time).
FlownCamera flyCamera(const FlightPath& path, FloatingOrigin& origin, double timeS);

} // namespace cloudlayer
