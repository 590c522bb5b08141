#include "cloudlayer/ReshadeRule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
// The unit vector along `v`, refusing a zero or non-finite one. Scaled by its largest component
// first, so that lengths like 1e300 or 1e-300 neither overflow nor underflow the squares.
glm::dvec3 unitDirection(const glm::dvec3& v, const char* what)
{
  const double scale = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  if (!(scale > 0.0 && std::isfinite(scale)))
  {
    throw InputError(std::string("re-shade rule: ") + what + ": expected a finite non-zero vector");
  }
  const glm::dvec3 s = v / scale;
  return s / glm::length(s);
}
} // namespace

double angleBetweenDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  const glm::dvec3 ua = unitDirection(a, "first direction");
  const glm::dvec3 ub = unitDirection(b, "second direction");
  return std::atan2(glm::length(glm::cross(ua, ub)), glm::dot(ua, ub)) * (180.0 / M_PI);
}

bool needsReshade(const glm::dvec3& lastShadedSunDir,
  const glm::dvec3& currentSunDir,
  double thresholdDeg)
{
  if (!(thresholdDeg > 0.0 && thresholdDeg <= 180.0))
  {
    throw InputError(
      "re-shade rule: threshold: expected (0, 180] degrees, found " + std::to_string(thresholdDeg));
  }
  const glm::dvec3 last = unitDirection(lastShadedSunDir, "last shaded sun direction");
  const glm::dvec3 current = unitDirection(currentSunDir, "current sun direction");
  return std::atan2(glm::length(glm::cross(last, current)), glm::dot(last, current)) *
           (180.0 / M_PI) >=
         thresholdDeg;
}

} // namespace cloudlayer
