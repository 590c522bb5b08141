#include "cloudlayer/ForwardScattering.h"

#include <vector>

#include <glm/common.hpp>

#include "cloudlayer/ForwardScatteringPlan.h"

namespace cloudlayer
{

namespace
{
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
  ForwardScatteringPlan plan = planForwardScattering(particles, directionToSun, settings);
  ForwardScatteringResult& result = plan.result;
  if (particles.empty())
  {
    return std::move(plan.result);
  }

  Raster raster;
  raster.n = result.rasterSize;
  raster.pixels.assign(std::size_t(raster.n) * std::size_t(raster.n), plan.clear);
  std::vector<float> weights; // G per footprint pixel, reused across particles
  std::vector<float> scratch;

  for (std::uint32_t k : result.order)
  {
    const LightFootprint& f = plan.footprints[k];
    // Read: the Gaussian-weighted mean over the footprint; the pixel under the centre when the
    // footprint holds no pixel centre (smaller than a pixel). The weights G are kept for the
    // write, which needs the same values.
    const double weightSum = footprintWeights(f, weights, scratch);
    const bool subPixel = isSubPixel(weightSum);
    const int width = f.width();
    glm::dvec3 sum(0.0); // double sums: footprints can hold thousands of pixels
    if (!subPixel)
    {
      for (int py = f.y0; py <= f.y1; ++py)
      {
        const float* row = weights.data() + std::size_t(py - f.y0) * std::size_t(width);
        for (int px = f.x0; px <= f.x1; ++px)
        {
          sum += double(row[px - f.x0]) * glm::dvec3(raster.at(px, py));
        }
      }
    }
    const glm::vec3 incident = incidentLight(sum, weightSum, raster.at(f.cx, f.cy), subPixel, plan.ceiling);
    result.incident[k] = incident;

    // Write.
    const ForwardSplatTerms t = forwardSplatTerms(plan, particles, k, incident, subPixel);
    if (subPixel)
    {
      glm::vec3& dst = raster.at(f.cx, f.cy);
      dst = t.source + (1.0f - t.alpha) * dst;
      if (plan.paper)
      {
        dst = glm::min(dst, glm::vec3(PAPER_MODE_LIMIT));
      }
      continue;
    }
    for (int py = f.y0; py <= f.y1; ++py)
    {
      const float* row = weights.data() + std::size_t(py - f.y0) * std::size_t(width);
      for (int px = f.x0; px <= f.x1; ++px)
      {
        const float g = row[px - f.x0];
        glm::vec3& dst = raster.at(px, py);
        if (plan.paper)
        {
          const float alpha = t.paperOpacity * g;
          dst = glm::min(t.source * g + (1.0f - alpha) * dst, glm::vec3(PAPER_MODE_LIMIT));
        }
        else
        {
          const float alpha = columnOpacity(t.tau * g);
          dst = t.source * alpha + (1.0f - alpha) * dst;
        }
      }
    }
  }
  return std::move(plan.result);
}

} // namespace cloudlayer
