#include "cloudlayer/ForwardScattering.h"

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

// 1 - exp(-x) for x >= 0 in float: a series where 1 - exp(-x) would cancel, else expf (about
// four times cheaper than expm1f; relative error below 1e-5).
inline float columnOpacity(float x)
{
  if (x < 1e-2f)
  {
    return x * (1.0f - x * (0.5f - x * (1.0f / 6.0f)));
  }
  return 1.0f - std::exp(-x);
}

struct Raster
{
  int n = 0;
  std::vector<glm::vec3> pixels;
  glm::vec3& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(n) + std::size_t(x)]; }
};
} // namespace

ForwardScatteringResult computeForwardScattering(const Particles& particles,
  const glm::dvec3& directionToSun, const ForwardScatteringSettings& settings)
{
  validateParticles(particles);
  validateSettings(settings, directionToSun);

  ForwardScatteringResult result;
  const std::size_t count = particles.size();
  result.frame = makeLightFrame(-directionToSun);
  result.rasterSize = settings.rasterSize;
  result.incident.assign(count, settings.sunlight);
  result.forwardFraction = float(settings.phase.forwardConeFraction(settings.gammaSr));
  if (count == 0)
  {
    return result;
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

  // Upstream first; ties by index, so the order is deterministic.
  result.order.resize(count);
  std::iota(result.order.begin(), result.order.end(), 0u);
  std::sort(result.order.begin(), result.order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return depth[a] < depth[b] || (depth[a] == depth[b] && a < b);
  });

  Raster raster;
  raster.n = n;
  raster.pixels.assign(std::size_t(n) * std::size_t(n), settings.sunlight);
  const bool paper = settings.mode == ScatteringMode::Paper;
  const float fGamma = settings.forwardScattering ? result.forwardFraction : 0.0f;
  const float paperGain = settings.forwardScattering
    ? float(settings.phase(1.0) * settings.gammaSr / (4.0 * M_PI)) // p(0) gamma / 4 pi
    : 0.0f;
  const double pixelArea = pixel * pixel;
  std::vector<float> weights; // G per footprint pixel, reused across particles
  std::vector<float> columnFactors;
  const glm::vec3 ceiling = paper ? glm::vec3(PAPER_MODE_LIMIT) : settings.sunlight;

  for (std::uint32_t k : result.order)
  {
    const double sigma = double(particles.radiusM[k]) * SIGMA_PER_RADIUS;
    const double tau = particles.tau[k];
    // Raster coordinates (pixel centres at integer + 0.5).
    const double x = (pu[k] - result.rasterOriginU) / pixel;
    const double y = (pv[k] - result.rasterOriginV) / pixel;
    const int cx = std::clamp(int(std::floor(x)), 0, n - 1);
    const int cy = std::clamp(int(std::floor(y)), 0, n - 1);
    const double reach = halfSize[k] / pixel;
    const int x0 = std::clamp(int(std::floor(x - reach)), 0, n - 1);
    const int x1 = std::clamp(int(std::floor(x + reach)), 0, n - 1);
    const int y0 = std::clamp(int(std::floor(y - reach)), 0, n - 1);
    const int y1 = std::clamp(int(std::floor(y + reach)), 0, n - 1);
    const glm::vec3 tint = particles.albedo[k] * particles.colour[k];

    // Read: the Gaussian-weighted mean over the footprint; the pixel under the centre when the
    // footprint holds no pixel centre (smaller than a pixel). The weights G are kept for the
    // write, which needs the same values.
    const int width = x1 - x0 + 1;
    weights.resize(std::size_t(width) * std::size_t(y1 - y0 + 1));
    glm::dvec3 sum(0.0); // double sums: footprints can hold thousands of pixels
    double weightSum = 0.0;
    if (reach >= 0.5)
    {
      // G is separable: exp(-(dx^2 + dy^2) k) = exp(-dx^2 k) exp(-dy^2 k), one exp per row and
      // per column instead of one per pixel.
      const float invTwoSigma2 = float(pixel * pixel / (2.0 * sigma * sigma));
      columnFactors.resize(std::size_t(width));
      for (int px = x0; px <= x1; ++px)
      {
        const float dx = float(px + 0.5 - x);
        columnFactors[std::size_t(px - x0)] = std::exp(-dx * dx * invTwoSigma2);
      }
      for (int py = y0; py <= y1; ++py)
      {
        const float dy = float(py + 0.5 - y);
        const float rowFactor = std::exp(-dy * dy * invTwoSigma2);
        float* row = weights.data() + std::size_t(py - y0) * std::size_t(width);
        for (int px = x0; px <= x1; ++px)
        {
          const float g = rowFactor * columnFactors[std::size_t(px - x0)];
          row[px - x0] = g;
          sum += double(g) * glm::dvec3(raster.at(px, py));
          weightSum += g;
        }
      }
    }
    const bool subPixel = !(weightSum > 1e-12);
    // Clamped so that float rounding in the mean can never make light: in bounded mode no
    // pixel exceeds the sunlight, in paper mode none exceeds the limit.
    const glm::vec3 incident =
      glm::clamp(subPixel ? raster.at(cx, cy) : glm::vec3(sum / weightSum), glm::vec3(0.0f), ceiling);
    result.incident[k] = incident;

    // Write.
    if (subPixel)
    {
      // Smaller than a pixel: the opacity integrated over the footprint, spread over the pixel.
      const double areaFraction = std::min(1.0, 2.0 * M_PI * sigma * sigma / pixelArea);
      const float alpha = paper
        ? float(std::min(1.0, areaFraction * -std::expm1(-tau)))
        : float(std::min(1.0, splatOpacityArea(tau, sigma) / pixelArea));
      glm::vec3& dst = raster.at(cx, cy);
      const glm::vec3 source = paper ? tint * float(tau * areaFraction) * paperGain * incident
                                     : tint * fGamma * incident * alpha;
      dst = source + (1.0f - alpha) * dst;
      if (paper)
      {
        dst = glm::min(dst, glm::vec3(PAPER_MODE_LIMIT));
      }
      continue;
    }
    const float tauF = float(tau);
    const float paperOpacity = float(-std::expm1(-tau));
    const glm::vec3 boundedSource = tint * fGamma * incident;
    const glm::vec3 paperSource = tint * tauF * paperGain * incident;
    for (int py = y0; py <= y1; ++py)
    {
      const float* row = weights.data() + std::size_t(py - y0) * std::size_t(width);
      for (int px = x0; px <= x1; ++px)
      {
        const float g = row[px - x0];
        glm::vec3& dst = raster.at(px, py);
        if (paper)
        {
          const float alpha = paperOpacity * g;
          dst = glm::min(paperSource * g + (1.0f - alpha) * dst, glm::vec3(PAPER_MODE_LIMIT));
        }
        else
        {
          const float alpha = columnOpacity(tauF * g);
          dst = boundedSource * alpha + (1.0f - alpha) * dst;
        }
      }
    }
  }
  return result;
}

} // namespace cloudlayer
