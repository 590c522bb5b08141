#include "cloudlayer/LightFrame.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace cloudlayer
{

LightFrame makeLightFrame(const glm::dvec3& travelDirection)
{
  LightFrame frame;
  frame.travel = glm::normalize(travelDirection);
  const glm::dvec3 a = glm::abs(frame.travel);
  glm::dvec3 helper(0.0);
  if (a.x <= a.y && a.x <= a.z)
  {
    helper.x = 1.0;
  }
  else if (a.y <= a.z)
  {
    helper.y = 1.0;
  }
  else
  {
    helper.z = 1.0;
  }
  frame.u = glm::normalize(glm::cross(helper, frame.travel));
  frame.v = glm::cross(frame.travel, frame.u);
  return frame;
}

} // namespace cloudlayer
