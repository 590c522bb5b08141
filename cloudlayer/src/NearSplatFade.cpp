#include "cloudlayer/NearSplatFade.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Splat.h"

namespace cloudlayer
{

namespace
{
std::string numberText(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void badSetting(const char* field, const char* expected, double found)
{
  throw InputError(std::string("near splat fade: ") + field + ": expected " + expected +
                   ", found " + numberText(found));
}
} // namespace

void validateNearSplatFadeSettings(const NearSplatFadeSettings& s)
{
  if (!(s.nearDistanceM >= 0.0 && s.nearDistanceM <= 1e6))
  {
    badSetting("nearDistanceM", "a number in [0, 1e6]", s.nearDistanceM);
  }
  if (!(s.maxScreenFraction > 0.0 && s.maxScreenFraction <= 100.0))
  {
    badSetting("maxScreenFraction", "a number in (0, 100]", s.maxScreenFraction);
  }
  if (!(s.startFraction >= 0.0 && s.startFraction < 1.0))
  {
    badSetting("startFraction", "a number in [0, 1)", s.startFraction);
  }
}

double nearFadeEndM(double quadHalfSizeM, double tanHalfFovY, const NearSplatFadeSettings& s)
{
  return std::max(s.nearDistanceM, quadHalfSizeM / (tanHalfFovY * s.maxScreenFraction));
}

double nearSplatFadeWeight(double distanceM,
  double quadHalfSizeM,
  double tanHalfFovY,
  const NearSplatFadeSettings& s)
{
  const double end = nearFadeEndM(quadHalfSizeM, tanHalfFovY, s);
  if (!(end > 0.0))
  {
    // No fade at all (near distance 0 and a point particle): full weight, except for NaN.
    return distanceM >= 0.0 ? 1.0 : 0.0;
  }
  const double start = s.startFraction * end;
  const double t = (distanceM - start) / (end - start);
  if (!(t > 0.0))
  {
    return 0.0; // also NaN
  }
  if (t >= 1.0)
  {
    return 1.0;
  }
  return t * t * (3.0 - 2.0 * t);
}

double particleQuadHalfSizeM(const Particles& particles, std::size_t i)
{
  return splatHalfSize(
    double(particles.radiusM[i]) * double(SIGMA_PER_RADIUS), double(particles.tau[i]));
}

std::vector<float> nearSplatFadeWeights(const Particles& particles,
  const glm::dvec3& eye,
  double tanHalfFovY,
  const NearSplatFadeSettings& settings)
{
  validateNearSplatFadeSettings(settings);
  if (!(tanHalfFovY > 0.0 && tanHalfFovY < 1e6))
  {
    throw InputError("near splat fade: tan(fovy / 2): expected a number in (0, 1e6), found " +
                     numberText(tanHalfFovY));
  }
  std::vector<float> w(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i)
  {
    const double d = glm::length(glm::dvec3(particles.centre[i]) - eye);
    w[i] =
      float(nearSplatFadeWeight(d, particleQuadHalfSizeM(particles, i), tanHalfFovY, settings));
  }
  return w;
}

SplatFillCost estimateSplatFillCost(const Particles& particles,
  const PinholeCamera& camera,
  double nearPlaneM,
  const std::optional<NearSplatFadeSettings>& fade)
{
  const CameraBasis basis = cameraBasis(camera);
  if (!(nearPlaneM > 0.0 && std::isfinite(nearPlaneM)))
  {
    throw InputError("splat fill cost: near plane: expected a finite number of metres > 0, "
                     "found " +
                     numberText(nearPlaneM));
  }
  if (fade)
  {
    validateNearSplatFadeSettings(*fade);
  }
  const double tanHalf = 0.5 * camera.height / basis.focalPx;
  const double width = camera.width;
  const double height = camera.height;
  SplatFillCost cost;
  for (std::size_t i = 0; i < particles.size(); ++i)
  {
    const glm::dvec3 d = glm::dvec3(particles.centre[i]) - camera.eye;
    const double depth = glm::dot(d, basis.forward);
    if (!(depth >= nearPlaneM))
    {
      continue; // the whole quad lies at the particle's depth: clipped by the near plane
    }
    const double h = particleQuadHalfSizeM(particles, i);
    if (fade && nearSplatFadeWeight(glm::length(d), h, tanHalf, *fade) <= 0.0)
    {
      continue;
    }
    const double scale = basis.focalPx / depth;
    const double x = 0.5 * width + glm::dot(d, basis.right) * scale;
    const double y = 0.5 * height + glm::dot(d, basis.up) * scale;
    const double reach = h * scale;
    const double x0 = std::max(0.0, x - reach);
    const double x1 = std::min(width, x + reach);
    const double y0 = std::max(0.0, y - reach);
    const double y1 = std::min(height, y + reach);
    if (!(x1 > x0 && y1 > y0))
    {
      continue;
    }
    cost.pixels += (x1 - x0) * (y1 - y0);
    ++cost.drawnSplats;
    if (x0 <= 0.0 && y0 <= 0.0 && x1 >= width && y1 >= height)
    {
      ++cost.fullScreenSplats;
    }
  }
  cost.screenFills = cost.pixels / (width * height);
  return cost;
}

} // namespace cloudlayer
