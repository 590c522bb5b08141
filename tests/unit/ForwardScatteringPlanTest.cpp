// The decisions of pass 1 (ForwardScatteringPlan.h), shared by the CPU path and the GPU
// read-back path: they must be the ones computeForwardScattering uses, and each must hold its
// definition (DESIGN.md §2).
#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ForwardScatteringPlan.h"
#include "cloudlayer/Splat.h"

using namespace cloudlayer;

namespace
{
const glm::dvec3 TO_SUN(0.35, -0.4, 0.85);

Particles smallCloud()
{
  CloudBuildOptions o;
  o.type = CloudType::CumulusHumilis;
  o.seed = 5;
  o.particleCount = 400;
  return buildCloud(o);
}
} // namespace

TEST(ForwardScatteringPlan, IsWhatTheCpuPathUses)
{
  const Particles ps = smallCloud();
  const ForwardScatteringSettings s;
  const ForwardScatteringPlan plan = planForwardScattering(ps, TO_SUN, s);
  const ForwardScatteringResult r = computeForwardScattering(ps, TO_SUN, s);
  EXPECT_EQ(plan.result.order, r.order);
  EXPECT_EQ(plan.result.rasterOriginU, r.rasterOriginU);
  EXPECT_EQ(plan.result.rasterOriginV, r.rasterOriginV);
  EXPECT_EQ(plan.result.pixelSizeM, r.pixelSizeM);
  EXPECT_EQ(plan.result.forwardFraction, r.forwardFraction);
  EXPECT_EQ(plan.fGamma, r.forwardFraction);
  ASSERT_EQ(plan.footprints.size(), ps.size());
  EXPECT_EQ(plan.clear, s.sunlight);
  EXPECT_EQ(plan.ceiling, s.sunlight);
  EXPECT_DOUBLE_EQ(plan.pixelArea, r.pixelSizeM * r.pixelSizeM);
  // The upstream particle (first in the order) sees the sun.
  EXPECT_EQ(r.incident[r.order.front()], s.sunlight);
}

TEST(ForwardScatteringPlan, FootprintsCoverTheQuadInsideTheRaster)
{
  const Particles ps = smallCloud();
  ForwardScatteringSettings s;
  s.rasterSize = 48;
  const ForwardScatteringPlan plan = planForwardScattering(ps, TO_SUN, s);
  for (std::size_t k = 0; k < ps.size(); ++k)
  {
    const LightFootprint& f = plan.footprints[k];
    const double sigma = ps.radiusM[k] * SIGMA_PER_RADIUS;
    EXPECT_NEAR(f.reachPx, splatHalfSize(sigma, ps.tau[k]) / plan.result.pixelSizeM, 1e-9);
    // The raster is fitted to the quads: nothing is clamped away.
    EXPECT_GE(f.x - f.reachPx, -1e-9);
    EXPECT_LE(f.x + f.reachPx, s.rasterSize + 1e-9);
    EXPECT_EQ(f.x0, int(std::floor(f.x - f.reachPx)));
    EXPECT_LE(f.x1, s.rasterSize - 1);
    EXPECT_TRUE(f.x0 <= f.cx && f.cx <= f.x1 && f.y0 <= f.cy && f.cy <= f.y1);
    EXPECT_EQ(f.cx, int(std::floor(f.x)));
  }
}

TEST(ForwardScatteringPlan, WeightsAreTheGaussianProfileAtPixelCentres)
{
  const Particles ps = smallCloud();
  ForwardScatteringSettings s;
  s.rasterSize = 128; // several pixels per footprint
  const ForwardScatteringPlan plan = planForwardScattering(ps, TO_SUN, s);
  std::vector<float> weights;
  std::vector<float> scratch;
  const std::uint32_t k = plan.result.order[ps.size() / 2];
  const LightFootprint& f = plan.footprints[k];
  const double sum = footprintWeights(f, weights, scratch);
  ASSERT_EQ(weights.size(), std::size_t(f.width()) * std::size_t(f.height()));
  ASSERT_FALSE(isSubPixel(sum));
  const double sigmaPx = ps.radiusM[k] * SIGMA_PER_RADIUS / plan.result.pixelSizeM;
  double expectedSum = 0.0;
  for (int py = f.y0; py <= f.y1; ++py)
  {
    for (int px = f.x0; px <= f.x1; ++px)
    {
      const double rho = std::hypot(px + 0.5 - f.x, py + 0.5 - f.y);
      const double g = splatProfile(rho, sigmaPx);
      // float, separable: a few ulp of the double value
      EXPECT_NEAR(weights[std::size_t(py - f.y0) * std::size_t(f.width()) + std::size_t(px - f.x0)], g, 1e-6);
      expectedSum += g;
    }
  }
  EXPECT_NEAR(sum, expectedSum, 1e-5 * expectedSum);
}

TEST(ForwardScatteringPlan, SubPixelParticleReadsAndWritesOnePixel)
{
  Particles ps;
  ps.push_back({ { 0, 0, 0 }, 500.0f, 0.0f, 0.9f, glm::vec3(1.0f) }); // sets the extent
  ps.push_back({ { 1, 1, 5 }, 0.01f, 2.0f, 0.8f, glm::vec3(1.0f) });
  ForwardScatteringSettings s;
  s.rasterSize = 16;
  const ForwardScatteringPlan plan = planForwardScattering(ps, glm::dvec3(0, 0, 1), s);
  std::vector<float> weights;
  std::vector<float> scratch;
  EXPECT_TRUE(isSubPixel(footprintWeights(plan.footprints[1], weights, scratch)));
  const ForwardSplatTerms t = forwardSplatTerms(plan, ps, 1, glm::vec3(0.5f), true);
  const double sigma = 0.01 * SIGMA_PER_RADIUS;
  EXPECT_NEAR(t.alpha, splatOpacityArea(2.0, sigma) / plan.pixelArea, 1e-9);
  EXPECT_NEAR(t.source.x, 0.8 * plan.fGamma * 0.5 * t.alpha, 1e-12);
}

TEST(ForwardScatteringPlan, IncidentLightIsTheClampedWeightedMean)
{
  const glm::vec3 ceiling(1.0f, 0.5f, 2.0f);
  EXPECT_EQ(incidentLight(glm::dvec3(2.0, 2.0, 2.0), 4.0, glm::vec3(9.0f), false, ceiling),
    glm::vec3(0.5f, 0.5f, 0.5f));
  EXPECT_EQ(incidentLight(glm::dvec3(8.0, 8.0, -1.0), 4.0, glm::vec3(9.0f), false, ceiling),
    glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_EQ(incidentLight(glm::dvec3(0.0), 0.0, glm::vec3(0.25f, 3.0f, 1.0f), true, ceiling),
    glm::vec3(0.25f, 0.5f, 1.0f));
}

TEST(ForwardScatteringPlan, WriteTermsPerMode)
{
  const Particles ps = smallCloud();
  ForwardScatteringSettings s;
  const ForwardScatteringPlan bounded = planForwardScattering(ps, TO_SUN, s);
  const glm::vec3 light(0.7f, 0.6f, 0.5f);
  const ForwardSplatTerms b = forwardSplatTerms(bounded, ps, 3, light, false);
  EXPECT_NEAR(b.source.y, ps.albedo[3] * ps.colour[3].y * bounded.fGamma * 0.6f, 1e-7);
  EXPECT_FLOAT_EQ(b.tau, ps.tau[3]);
  s.forwardScattering = false;
  EXPECT_EQ(forwardSplatTerms(planForwardScattering(ps, TO_SUN, s), ps, 3, light, false).source,
    glm::vec3(0.0f)); // attenuation only
  s.forwardScattering = true;
  s.mode = ScatteringMode::Paper;
  s.phase = PhaseFunction::rayleigh();
  const ForwardScatteringPlan paper = planForwardScattering(ps, TO_SUN, s);
  EXPECT_EQ(paper.ceiling, glm::vec3(PAPER_MODE_LIMIT));
  EXPECT_NEAR(paper.paperGain, 1.5 * 0.09 / (4.0 * M_PI), 1e-7); // p(0) gamma / 4 pi
  const ForwardSplatTerms p = forwardSplatTerms(paper, ps, 3, light, false);
  EXPECT_NEAR(p.source.x, ps.albedo[3] * ps.colour[3].x * ps.tau[3] * paper.paperGain * 0.7f, 1e-6);
  EXPECT_NEAR(p.paperOpacity, -std::expm1(-double(ps.tau[3])), 1e-6);
}

TEST(ForwardScatteringPlan, ColumnOpacityIsOneMinusExpEverywhere)
{
  for (float x : { 0.0f, 1e-8f, 1e-4f, 0.0099f, 0.01f, 0.0101f, 0.5f, 3.0f, 50.0f, 1e30f })
  {
    const double exact = -std::expm1(-double(x));
    EXPECT_NEAR(columnOpacity(x), exact, 1e-5 * exact + 1e-12) << x;
  }
}

TEST(ForwardScatteringPlan, RejectsWhatComputeRejects)
{
  ForwardScatteringSettings s;
  s.gammaSr = 0.0;
  EXPECT_THROW(planForwardScattering(smallCloud(), TO_SUN, s), InputError);
  EXPECT_THROW(planForwardScattering(smallCloud(), glm::dvec3(0.0), {}), InputError);
}
