#include "cloudlayer/ImpostorRule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"

namespace cloudlayer
{
namespace
{
bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool isPowerOfTwo(int v)
{
  return v >= 1 && (v & (v - 1)) == 0;
}

constexpr double PI = 3.14159265358979323846;
} // namespace

ImpostorCapture makeImpostorCapture(const glm::dvec3& eye, const glm::dvec3& centre,
  double radiusM, int resolution, std::uint64_t shadingVersion)
{
  if (!finite(eye) || !finite(centre))
  {
    throw InputError("impostor capture: expected a finite eye and centre");
  }
  if (!(radiusM > 0.0 && std::isfinite(radiusM)))
  {
    throw InputError(
      "impostor capture: radius: expected a finite number > 0, found " + formatNumber(radiusM));
  }
  if (resolution < 1)
  {
    throw InputError("impostor capture: resolution: expected >= 1, found " +
      std::to_string(resolution));
  }
  const glm::dvec3 toCentre = centre - eye;
  const double d = glm::length(toCentre);
  const glm::dvec3 dir = d > 0.0 ? toCentre / d : glm::dvec3(0.0, 0.0, 1.0);
  ImpostorCapture c;
  c.eye = eye;
  c.nearPoint = centre - radiusM * dir;
  c.farPoint = centre + radiusM * dir;
  c.centre = centre;
  c.radiusM = radiusM;
  c.resolution = resolution;
  c.shadingVersion = shadingVersion;
  return c;
}

double impostorAngularErrorDeg(const ImpostorCapture& capture, const glm::dvec3& eye)
{
  const glm::dvec3 a = capture.nearPoint - eye;
  const glm::dvec3 b = capture.farPoint - eye;
  const double la = glm::length(a);
  const double lb = glm::length(b);
  if (!(la > 0.0) || !(lb > 0.0))
  {
    return 180.0;
  }
  // atan2 of |a x b| and a.b: accurate for the tiny angles that matter here (acos is not).
  const double s = glm::length(glm::cross(a, b));
  const double c = glm::dot(a, b);
  return std::atan2(s, c) * 180.0 / PI;
}

namespace
{
double angleDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / PI;
}
} // namespace

double impostorParallaxErrorDeg(const ImpostorCapture& capture, const glm::dvec3& eye)
{
  const glm::dvec3 axis = capture.farPoint - capture.nearPoint;
  const double axisLength = glm::length(axis);
  if (!(axisLength > 0.0) || !(capture.radiusM > 0.0))
  {
    return 180.0;
  }
  const glm::dvec3 f = axis / axisLength; // capture view direction
  const glm::dvec3 seed = std::abs(f.z) < 0.9 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 right = glm::normalize(glm::cross(f, seed));
  const glm::dvec3 up = glm::cross(right, f);
  const double r = capture.radiusM;
  const double k = r / std::sqrt(2.0);
  const glm::dvec3 offsets[10] = { -r * f, r * f, k * (right + f), k * (right - f),
    k * (-right + f), k * (-right - f), k * (up + f), k * (up - f), k * (-up + f), k * (-up - f) };
  if (glm::length(eye - capture.centre) <= r)
  {
    return 180.0;
  }
  double worst = 0.0;
  for (const glm::dvec3& o : offsets)
  {
    const glm::dvec3 p = capture.centre + o;
    // Where the impostor shows p: its capture ray from the capture eye met with the quad plane.
    const glm::dvec3 ray = p - capture.eye;
    const double along = glm::dot(ray, f);
    if (!(along > 0.0))
    {
      return 180.0;
    }
    const double t = glm::dot(capture.centre - capture.eye, f) / along;
    const glm::dvec3 shown = capture.eye + t * ray;
    const glm::dvec3 a = p - eye;
    const glm::dvec3 b = shown - eye;
    if (!(glm::length(a) > 0.0) || !(glm::length(b) > 0.0))
    {
      return 180.0;
    }
    worst = std::max(worst, angleDeg(a, b));
  }
  return worst;
}

int nextPowerOfTwo(double value)
{
  if (!(value >= 1.0 && value <= double(1 << 30)))
  {
    throw InputError("impostor resolution: expected a value in [1, 2^30], found " +
      formatNumber(value));
  }
  int p = 1;
  while (double(p) < value)
  {
    p *= 2;
  }
  return p;
}

int requiredImpostorResolution(double radiusM, double distanceM, int viewportHeightPx,
  double fovyDeg, int minResolution, int maxResolution)
{
  if (!(radiusM > 0.0 && std::isfinite(radiusM)) || !(distanceM >= 0.0 && std::isfinite(distanceM)))
  {
    throw InputError("impostor resolution: expected a finite radius > 0 and distance >= 0, found " +
      formatNumber(radiusM) + " and " + formatNumber(distanceM));
  }
  if (viewportHeightPx < 1 || !(fovyDeg > 0.0 && fovyDeg < 180.0))
  {
    throw InputError("impostor resolution: expected a viewport height >= 1 and a field of view in "
                     "(0, 180) degrees, found " +
      std::to_string(viewportHeightPx) + " and " + formatNumber(fovyDeg));
  }
  if (!isPowerOfTwo(minResolution) || !isPowerOfTwo(maxResolution) || minResolution > maxResolution)
  {
    throw InputError("impostor resolution: expected powers of two min <= max, found " +
      std::to_string(minResolution) + " and " + std::to_string(maxResolution));
  }
  if (distanceM <= radiusM)
  {
    return maxResolution;
  }
  const double projected = (2.0 * radiusM / distanceM) * (0.5 * viewportHeightPx) /
    std::tan(0.5 * fovyDeg * PI / 180.0);
  if (projected >= double(maxResolution))
  {
    return maxResolution;
  }
  return std::max(minResolution, nextPowerOfTwo(std::max(1.0, projected)));
}

std::string_view impostorReasonName(ImpostorReason reason)
{
  switch (reason)
  {
    case ImpostorReason::Valid: return "valid";
    case ImpostorReason::NoCapture: return "no_capture";
    case ImpostorReason::ShadingChanged: return "shading_changed";
    case ImpostorReason::ResolutionRose: return "resolution_rose";
    case ImpostorReason::AngularError: return "angular_error";
  }
  return "valid";
}

ImpostorDecision decideImpostor(const std::optional<ImpostorCapture>& capture,
  const glm::dvec3& eye, int requiredResolution, std::uint64_t shadingVersion, double toleranceDeg)
{
  if (!(toleranceDeg > 0.0 && std::isfinite(toleranceDeg)))
  {
    throw InputError("impostor rule: tolerance: expected a finite number > 0 (degrees), found " +
      formatNumber(toleranceDeg));
  }
  ImpostorDecision d;
  if (!capture)
  {
    d.regenerate = true;
    d.reason = ImpostorReason::NoCapture;
    d.urgency = std::numeric_limits<double>::infinity();
    return d;
  }
  d.angularErrorDeg =
    std::max(impostorAngularErrorDeg(*capture, eye), impostorParallaxErrorDeg(*capture, eye));
  const bool shading = capture->shadingVersion != shadingVersion;
  const bool rose = requiredResolution > capture->resolution;
  const bool error = d.angularErrorDeg > toleranceDeg;
  if (shading)
  {
    d.reason = ImpostorReason::ShadingChanged;
  }
  else if (rose)
  {
    d.reason = ImpostorReason::ResolutionRose;
  }
  else if (error)
  {
    d.reason = ImpostorReason::AngularError;
  }
  d.regenerate = shading || rose || error;
  if (d.regenerate)
  {
    d.urgency = std::max({ d.angularErrorDeg / toleranceDeg,
      rose ? double(requiredResolution) / double(std::max(1, capture->resolution)) : 0.0,
      shading ? 1.0 : 0.0 });
  }
  return d;
}

} // namespace cloudlayer
