#include "cloudlayer/ForwardScatteringPlan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Splat.h"

namespace cloudlayer
{

namespace
{
void validateSettings(const ForwardScatteringSettings& s, const glm::dvec3& toSun)
{
  if (!(s.rasterSize >= 1 && s.rasterSize <= 4096))
  {
    throw InputError("forward scattering: raster size: expected 1..4096 pixels, found " +
      std::to_string(s.rasterSize));
  }
  if (!(s.gammaSr > 0.0 && s.gammaSr <= 4.0 * M_PI))
  {
    throw InputError("forward scattering: gamma: expected (0, 4 pi] steradians, found " +
      std::to_string(s.gammaSr));
  }
  for (int c = 0; c < 3; ++c)
  {
    if (!(s.sunlight[c] >= 0.0f && std::isfinite(s.sunlight[c])))
    {
      throw InputError("forward scattering: sunlight: expected finite components >= 0, found " +
        std::to_string(s.sunlight[c]));
    }
  }
  const double length = glm::length(toSun);
  if (!(length > 0.0 && std::isfinite(length)))
  {
    throw InputError("forward scattering: sun direction: expected a finite non-zero vector");
  }
}
} // namespace

ForwardScatteringPlan planForwardScattering(
  const Particles& particles, const glm::dvec3& directionToSun, const ForwardScatteringSettings& settings)
{
  validateParticles(particles);
  validateSettings(settings, directionToSun);

  ForwardScatteringPlan plan;
  ForwardScatteringResult& result = plan.result;
  const std::size_t count = particles.size();
  result.frame = makeLightFrame(-directionToSun);
  result.rasterSize = settings.rasterSize;
  result.incident.assign(count, settings.sunlight);
  result.forwardFraction = float(settings.phase.forwardConeFraction(settings.gammaSr));
  plan.paper = settings.mode == ScatteringMode::Paper;
  plan.clear = settings.sunlight;
  plan.ceiling = plan.paper ? glm::vec3(PAPER_MODE_LIMIT) : settings.sunlight;
  plan.fGamma = settings.forwardScattering ? result.forwardFraction : 0.0f;
  plan.paperGain = settings.forwardScattering
    ? float(settings.phase(1.0) * settings.gammaSr / (4.0 * M_PI)) // p(0) gamma / 4 pi
    : 0.0f;
  if (count == 0)
  {
    return plan;
  }

  // Light-space positions, footprint sizes, and the raster fitted to them.
  std::vector<double> pu(count);
  std::vector<double> pv(count);
  std::vector<double> depth(count);
  std::vector<double> halfSize(count);
  double uMin = std::numeric_limits<double>::infinity();
  double vMin = uMin;
  double uMax = -uMin;
  double vMax = -uMin;
  for (std::size_t i = 0; i < count; ++i)
  {
    const glm::dvec3 c(particles.centre[i]);
    pu[i] = glm::dot(c, result.frame.u);
    pv[i] = glm::dot(c, result.frame.v);
    depth[i] = glm::dot(c, result.frame.travel);
    const double sigma = double(particles.radiusM[i]) * SIGMA_PER_RADIUS;
    halfSize[i] = splatHalfSize(sigma, particles.tau[i]);
    uMin = std::min(uMin, pu[i] - halfSize[i]);
    uMax = std::max(uMax, pu[i] + halfSize[i]);
    vMin = std::min(vMin, pv[i] - halfSize[i]);
    vMax = std::max(vMax, pv[i] + halfSize[i]);
  }
  const double side = std::max(uMax - uMin, vMax - vMin);
  const int n = settings.rasterSize;
  const double pixel = side / n;
  result.pixelSizeM = pixel;
  result.rasterOriginU = 0.5 * (uMin + uMax) - 0.5 * side;
  result.rasterOriginV = 0.5 * (vMin + vMax) - 0.5 * side;
  plan.pixelArea = pixel * pixel;

  // Upstream first; ties by index, so the order is deterministic.
  result.order.resize(count);
  std::iota(result.order.begin(), result.order.end(), 0u);
  std::sort(result.order.begin(), result.order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return depth[a] < depth[b] || (depth[a] == depth[b] && a < b);
  });

  plan.footprints.resize(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    LightFootprint& f = plan.footprints[k];
    const double sigma = double(particles.radiusM[k]) * SIGMA_PER_RADIUS;
    // Raster coordinates (pixel centres at integer + 0.5).
    f.x = (pu[k] - result.rasterOriginU) / pixel;
    f.y = (pv[k] - result.rasterOriginV) / pixel;
    f.cx = std::clamp(int(std::floor(f.x)), 0, n - 1);
    f.cy = std::clamp(int(std::floor(f.y)), 0, n - 1);
    f.reachPx = halfSize[k] / pixel;
    f.x0 = std::clamp(int(std::floor(f.x - f.reachPx)), 0, n - 1);
    f.x1 = std::clamp(int(std::floor(f.x + f.reachPx)), 0, n - 1);
    f.y0 = std::clamp(int(std::floor(f.y - f.reachPx)), 0, n - 1);
    f.y1 = std::clamp(int(std::floor(f.y + f.reachPx)), 0, n - 1);
    f.invTwoSigma2 = float(pixel * pixel / (2.0 * sigma * sigma));
  }
  return plan;
}

double footprintWeights(const LightFootprint& f, std::vector<float>& weights, std::vector<float>& scratch)
{
  const int width = f.width();
  weights.resize(std::size_t(width) * std::size_t(f.height()));
  if (!(f.reachPx >= 0.5))
  {
    return 0.0;
  }
  // G is separable: exp(-(dx^2 + dy^2) k) = exp(-dx^2 k) exp(-dy^2 k), one exp per row and per
  // column instead of one per pixel.
  std::vector<float>& columnFactors = scratch;
  columnFactors.resize(std::size_t(width));
  for (int px = f.x0; px <= f.x1; ++px)
  {
    const float dx = float(px + 0.5 - f.x);
    columnFactors[std::size_t(px - f.x0)] = std::exp(-dx * dx * f.invTwoSigma2);
  }
  double weightSum = 0.0;
  for (int py = f.y0; py <= f.y1; ++py)
  {
    const float dy = float(py + 0.5 - f.y);
    const float rowFactor = std::exp(-dy * dy * f.invTwoSigma2);
    float* row = weights.data() + std::size_t(py - f.y0) * std::size_t(width);
    for (int px = f.x0; px <= f.x1; ++px)
    {
      const float g = rowFactor * columnFactors[std::size_t(px - f.x0)];
      row[px - f.x0] = g;
      weightSum += g;
    }
  }
  return weightSum;
}

glm::vec3 incidentLight(const glm::dvec3& weightedSum, double weightSum, const glm::vec3& centrePixel,
  bool subPixel, const glm::vec3& ceiling)
{
  return glm::clamp(
    subPixel ? centrePixel : glm::vec3(weightedSum / weightSum), glm::vec3(0.0f), ceiling);
}

namespace
{
// The paper mode's source tint * gain * I_k, formed in double and clamped at PAPER_MODE_LIMIT:
// with tau above ~1e10 and I_k at the limit it would overflow float to inf, and inf times a
// Gaussian weight that underflowed to 0 (a footprint's corners) is NaN in the raster.
glm::vec3 paperSource(const glm::vec3& tint, double gain, const glm::vec3& incident)
{
  const glm::dvec3 s = glm::dvec3(tint) * gain * glm::dvec3(incident);
  return glm::vec3(glm::min(s, glm::dvec3(PAPER_MODE_LIMIT)));
}
} // namespace

ForwardSplatTerms forwardSplatTerms(const ForwardScatteringPlan& plan, const Particles& particles,
  std::uint32_t k, const glm::vec3& incident, bool subPixel)
{
  const double sigma = double(particles.radiusM[k]) * SIGMA_PER_RADIUS;
  const double tau = particles.tau[k];
  const glm::vec3 tint = particles.albedo[k] * particles.colour[k];
  ForwardSplatTerms t;
  if (subPixel)
  {
    // Smaller than a pixel: the opacity integrated over the footprint, spread over the pixel.
    const double areaFraction = std::min(1.0, 2.0 * M_PI * sigma * sigma / plan.pixelArea);
    t.alpha = plan.paper ? float(std::min(1.0, areaFraction * -std::expm1(-tau)))
                         : float(std::min(1.0, splatOpacityArea(tau, sigma) / plan.pixelArea));
    t.source = plan.paper ? paperSource(tint, tau * areaFraction * plan.paperGain, incident)
                          : tint * plan.fGamma * incident * t.alpha;
    return t;
  }
  t.tau = float(tau);
  t.paperOpacity = float(-std::expm1(-tau));
  t.source = plan.paper ? paperSource(tint, tau * plan.paperGain, incident)
                        : tint * plan.fGamma * incident;
  return t;
}

} // namespace cloudlayer
