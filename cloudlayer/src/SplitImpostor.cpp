#include "cloudlayer/SplitImpostor.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

OrientedBox axisAlignedBox(const glm::dvec3& lo, const glm::dvec3& hi)
{
  if (!finite(lo) || !finite(hi) || hi.x < lo.x || hi.y < lo.y || hi.z < lo.z)
  {
    throw InputError("object box: expected finite corners with lo <= hi on every axis");
  }
  OrientedBox b;
  b.centre = 0.5 * (lo + hi);
  b.halfExtentsM = 0.5 * (hi - lo);
  return b;
}

SplitPlane splitPlaneFor(const glm::dvec3& eye,
  const glm::dvec3& cloudCentre,
  const OrientedBox& object)
{
  if (!finite(eye) || !finite(cloudCentre) || !finite(object.centre) ||
      !finite(object.halfExtentsM))
  {
    throw InputError("split impostor: expected a finite eye, cloud centre and object box");
  }
  const glm::dvec3 toCentre = cloudCentre - eye;
  const double d = glm::length(toCentre);
  if (!(d > 0.0))
  {
    throw InputError("split impostor: expected an eye away from the cloud's centre");
  }
  SplitPlane plane;
  plane.axis = toCentre / d;
  plane.object = depthExtent(object, eye, plane.axis);
  plane.depthM = plane.object.centreM;
  return plane;
}

double splitPlaneOffsetM(const SplitImpostorCapture& capture, const OrientedBox& object)
{
  return std::abs(
    glm::dot(object.centre - capture.capture.eye, capture.axis) - capture.splitDepthM);
}

SplitImpostorDecision decideSplitImpostor(const std::optional<SplitImpostorCapture>& capture,
  const glm::dvec3& eye,
  int requiredResolution,
  std::uint64_t shadingVersion,
  double toleranceDeg,
  const OrientedBox& object,
  double splitToleranceM)
{
  if (!(splitToleranceM >= 0.0 && std::isfinite(splitToleranceM)))
  {
    throw InputError("split impostor: split tolerance: expected a finite number >= 0, found " +
                     std::to_string(splitToleranceM));
  }
  SplitImpostorDecision out;
  out.impostor =
    decideImpostor(capture ? std::optional<ImpostorCapture>(capture->capture) : std::nullopt,
      eye,
      requiredResolution,
      shadingVersion,
      toleranceDeg);
  if (out.impostor.regenerate)
  {
    out.regenerate = true;
    out.reason = SplitReason::Impostor;
    return out;
  }
  out.splitOffsetM = splitPlaneOffsetM(*capture, object);
  if (out.splitOffsetM > splitToleranceM)
  {
    out.regenerate = true;
    out.reason = SplitReason::SplitMoved;
  }
  return out;
}

SplitQuadDistances splitQuadDistances(const SplitImpostorCapture& capture,
  const OrientedBox& object,
  const glm::dvec3& eye,
  double minAheadM)
{
  if (!(minAheadM > 0.0 && std::isfinite(minAheadM)) || !finite(eye))
  {
    throw InputError("split impostor: expected a finite eye and a distance ahead > 0");
  }
  const DepthExtent e = depthExtent(object, capture.capture.eye, capture.axis);
  const double margin = std::max(1.0e-3, 1.0e-3 * std::abs(e.farM));
  const double eyeDepth = glm::dot(eye - capture.capture.eye, capture.axis);
  SplitQuadDistances out;
  out.nearM = e.nearM - margin;
  if (out.nearM < eyeDepth + minAheadM)
  {
    out.nearM = eyeDepth + minAheadM;
    out.nearClamped = true;
  }
  out.farM = std::max(e.farM + margin, out.nearM + margin);
  return out;
}

} // namespace cloudlayer
