#include "cloudlayer/RenderCamera.h"

#include <glm/geometric.hpp>

namespace cloudlayer
{

RenderCameraPose renderCameraPose(const FlightPose& pose, const FloatingOrigin& origin)
{
  RenderCameraPose out;
  out.positionM = origin.toRender(pose.positionEcefM);
  // Rotated in double and normalised after the one rounding to float.
  out.forward = glm::normalize(origin.toRenderDirection(pose.forwardEcef));
  out.up = glm::normalize(origin.toRenderDirection(pose.upEcef));
  return out;
}

FlownCamera flyCamera(const FlightPath& path, FloatingOrigin& origin, double timeS)
{
  FlownCamera out;
  out.pose = path.sample(timeS);
  out.rebase = origin.update(out.pose.positionEcefM);
  out.render = renderCameraPose(out.pose, origin);
  return out;
}

} // namespace cloudlayer
