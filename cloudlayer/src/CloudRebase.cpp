#include "cloudlayer/CloudRebase.h"

namespace cloudlayer
{

Particles rebaseParticles(const Particles& particles, const RenderRebase& rebase)
{
  Particles out = particles;
  for (glm::vec3& c : out.centre)
  {
    c = glm::vec3(rebase.applyToDirection(glm::dvec3(c)));
  }
  return out;
}

OrientedBox rebaseBox(const OrientedBox& box, const RenderRebase& rebase)
{
  OrientedBox out = box;
  out.centre = rebase.applyToPoint(box.centre);
  out.axes = rebase.rotation * box.axes;
  return out;
}

ImpostorCapture rebaseCapture(const ImpostorCapture& capture, const RenderRebase& rebase)
{
  ImpostorCapture out = capture;
  out.eye = rebase.applyToPoint(capture.eye);
  out.nearPoint = rebase.applyToPoint(capture.nearPoint);
  out.farPoint = rebase.applyToPoint(capture.farPoint);
  out.centre = rebase.applyToPoint(capture.centre);
  return out;
}

} // namespace cloudlayer
