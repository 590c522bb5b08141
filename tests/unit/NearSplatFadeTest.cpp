// Unit tests of cloudlayer/NearSplatFade.h: the near fade weight (range, monotone, C1, the
// screen-coverage bound it guarantees), the default near distance against real cumulus
// particles, and the fill-cost estimate (exact for simple cases, the saving inside a cloud).
#include "cloudlayer/NearSplatFade.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"
#include "cloudlayer/Splat.h"

namespace
{
using namespace cloudlayer;
constexpr double DEG = M_PI / 180.0;

Particles oneParticle(glm::vec3 centre, float radius, float tau)
{
  Particles p;
  Particle q;
  q.centre = centre;
  q.radiusM = radius;
  q.tau = tau;
  p.push_back(q);
  return p;
}
} // namespace

// w = 0 up to startFraction * D, 1 from D on, in [0, 1] and non-decreasing in between (sampled
// every 0.1 m over [0, 2 D]: exact comparisons, the function is a polynomial of a clamp).
TEST(NearSplatFade, WeightIsZeroNearOneFarAndMonotone)
{
  const NearSplatFadeSettings s;
  const double tanHalf = std::tan(15.0 * DEG);
  for (double h : { 0.0, 10.0, 120.0, 300.0 })
  {
    const double end = nearFadeEndM(h, tanHalf, s);
    EXPECT_DOUBLE_EQ(end, std::max(s.nearDistanceM, h / tanHalf));
    double previous = -1.0;
    for (double d = 0.0; d <= 2.0 * end; d += 0.1)
    {
      const double w = nearSplatFadeWeight(d, h, tanHalf, s);
      ASSERT_GE(w, 0.0);
      ASSERT_LE(w, 1.0);
      ASSERT_GE(w, previous) << "h " << h << " d " << d;
      previous = w;
      if (d <= s.startFraction * end)
      {
        ASSERT_EQ(w, 0.0) << d;
      }
      if (d >= end)
      {
        ASSERT_EQ(w, 1.0) << d;
      }
    }
    // Half way through the fade, smoothstep gives exactly 1/2.
    EXPECT_NEAR(nearSplatFadeWeight(0.75 * end, h, tanHalf, s), 0.5, 1e-12);
  }
  EXPECT_EQ(nearSplatFadeWeight(std::numeric_limits<double>::quiet_NaN(), 50.0, tanHalf, s), 0.0);
}

// C1: the one-sided slopes at both ends of the fade are 0 and the slope is continuous inside.
// Smoothstep's slope is 6 t (1 - t) / L (L the fade length), so over a step delta the slope may
// change by at most 6 delta / L^2 (its second derivative is bounded by 6 / L^2); the finite
// differences below use delta = 1e-3 m, with a rounding allowance of 1e-9 / delta.
TEST(NearSplatFade, WeightIsContinuouslyDifferentiable)
{
  const NearSplatFadeSettings s;
  const double tanHalf = std::tan(20.0 * DEG);
  const double h = 150.0;
  const double end = nearFadeEndM(h, tanHalf, s);
  const double start = s.startFraction * end;
  const double length = end - start;
  const double delta = 1e-3;
  auto slope = [&](double d)
  {
    return (nearSplatFadeWeight(d + delta, h, tanHalf, s) - nearSplatFadeWeight(d, h, tanHalf, s)) /
           delta;
  };
  const double allowance = 6.0 * delta / (length * length) + 1e-9 / delta;
  EXPECT_NEAR(slope(start), 0.0, allowance + 3.0 * delta / (length * length));
  EXPECT_NEAR(slope(end - delta), 0.0, allowance + 3.0 * delta / (length * length));
  double largestJump = 0.0;
  for (double d = start - 1.0; d < end + 1.0; d += delta)
  {
    largestJump = std::max(largestJump, std::abs(slope(d + delta) - slope(d)));
  }
  EXPECT_LE(largestJump, 2.0 * allowance);
  // The peak slope is 1.5 / L, at the middle.
  EXPECT_NEAR(slope(start + 0.5 * length - 0.5 * delta), 1.5 / length, 1e-6 / length);
}

// The guarantee the fade is for, by formula (1): a full-weight splat never covers more than
// maxScreenFraction of the screen height, a drawn one never more than maxScreenFraction /
// startFraction; checked for 20,000 random particles, distances and fields of view, and for
// non-default settings. Tolerance 1e-12 relative (rounding of the comparisons).
TEST(NearSplatFade, BoundsTheScreenCoverageOfDrawnSplats)
{
  Random rng(7);
  for (const NearSplatFadeSettings s : { NearSplatFadeSettings{},
         NearSplatFadeSettings{ 0.0, 0.25, 0.2 },
         NearSplatFadeSettings{ 500.0, 2.0, 0.0 } })
  {
    int full = 0;
    int partial = 0;
    for (int i = 0; i < 20000; ++i)
    {
      const double r = rng.uniform(1.0, 300.0);
      const double tau = rng.uniform(0.05, 20.0);
      const double h = splatHalfSize(0.5 * r, tau);
      const double tanHalf = std::tan(0.5 * rng.uniform(10.0, 120.0) * DEG);
      const double d = rng.uniform(0.0, 3000.0);
      const double w = nearSplatFadeWeight(d, h, tanHalf, s);
      const double coverage = h / (d * tanHalf);
      if (w == 1.0)
      {
        ++full;
        ASSERT_LE(coverage, s.maxScreenFraction * (1.0 + 1e-12)) << r << " " << d;
      }
      else if (w > 0.0)
      {
        ++partial;
        if (s.startFraction > 0.0)
        {
          ASSERT_LE(coverage, s.maxScreenFraction / s.startFraction * (1.0 + 1e-12));
        }
      }
    }
    EXPECT_GT(full, 1000); // the test samples every case
    EXPECT_GT(partial, 500);
  }
}

// The default near distance against the clouds the scenes draw: the header says a cumulus of
// the scene budget (600 particles) has radii about 100 to 150 m and quads taller than the
// screen at 100 m for fovy below 100 degrees. Measured on 5 seeds: the median radius lies in
// [80, 180] m and the median quad at 100 m covers more than one screen height at fovy 100.
TEST(NearSplatFade, DefaultNearDistanceFitsSceneCumulus)
{
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
  {
    CloudBuildOptions o;
    o.type = CloudType::CumulusMediocris;
    o.seed = seed;
    o.particleCount = 600;
    const Particles p = buildCloud(o);
    std::vector<double> radii(p.radiusM.begin(), p.radiusM.end());
    std::vector<double> halves;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      halves.push_back(particleQuadHalfSizeM(p, i));
    }
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    std::nth_element(halves.begin(), halves.begin() + halves.size() / 2, halves.end());
    const double medianR = radii[radii.size() / 2];
    const double medianH = halves[halves.size() / 2];
    std::cout << "seed " << seed << ": median radius " << medianR << " m, median quad half-size "
              << medianH << " m\n";
    EXPECT_GE(medianR, 80.0);
    EXPECT_LE(medianR, 180.0);
    EXPECT_GT(medianH / (DEFAULT_NEAR_FADE_DISTANCE_M * std::tan(50.0 * DEG)), 1.0);
  }
}

TEST(NearSplatFade, WeightsOfACloudFollowTheDistance)
{
  Particles p = oneParticle({ 0.0f, 50.0f, 0.0f }, 20.0f, 5.0f);
  p.push_back(Particle{ { 0.0f, 5000.0f, 0.0f }, 20.0f, 5.0f, 0.9f, glm::vec3(1.0f) });
  const std::vector<float> w = nearSplatFadeWeights(p, glm::dvec3(0.0), std::tan(15.0 * DEG));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], 0.0f); // 50 m < half of the 100 m floor
  EXPECT_EQ(w[1], 1.0f);
  EXPECT_THROW(nearSplatFadeWeights(p, glm::dvec3(0.0), 0.0), InputError);
}

// One splat straight ahead, wholly on screen: pixels = (2 h f / depth)^2 exactly (1e-9
// relative); behind the near plane: nothing; so close that it covers the viewport: W H and a
// full-screen splat.
TEST(NearSplatFade, FillCostOfSimpleSplatsIsExact)
{
  PinholeCamera cam;
  cam.eye = glm::dvec3(0.0);
  cam.target = glm::dvec3(0.0, 1.0, 0.0);
  cam.fovYDeg = 30.0;
  cam.width = 1280;
  cam.height = 720;
  const CameraBasis b = cameraBasis(cam);
  const Particles p = oneParticle({ 0.0f, 2000.0f, 0.0f }, 20.0f, 5.0f);
  const double h = particleQuadHalfSizeM(p, 0);
  const SplatFillCost c = estimateSplatFillCost(p, cam, 1.0);
  const double side = 2.0 * h * b.focalPx / 2000.0;
  EXPECT_NEAR(c.pixels, side * side, 1e-9 * side * side);
  EXPECT_EQ(c.drawnSplats, 1u);
  EXPECT_EQ(c.fullScreenSplats, 0u);
  EXPECT_NEAR(c.screenFills, side * side / (1280.0 * 720.0), 1e-12);

  EXPECT_EQ(
    estimateSplatFillCost(oneParticle({ 0.0f, 0.5f, 0.0f }, 20.0f, 5.0f), cam, 1.0).drawnSplats,
    0u);
  EXPECT_EQ(
    estimateSplatFillCost(oneParticle({ 0.0f, -50.0f, 0.0f }, 20.0f, 5.0f), cam, 1.0).pixels, 0.0);

  const SplatFillCost near =
    estimateSplatFillCost(oneParticle({ 0.0f, 30.0f, 0.0f }, 20.0f, 5.0f), cam, 1.0);
  EXPECT_DOUBLE_EQ(near.pixels, 1280.0 * 720.0);
  EXPECT_EQ(near.fullScreenSplats, 1u);
  // The default fade drops it: 30 m is less than half its fade end max(100, h / tan 15deg).
  EXPECT_EQ(estimateSplatFillCost(
              oneParticle({ 0.0f, 30.0f, 0.0f }, 20.0f, 5.0f), cam, 1.0, NearSplatFadeSettings{})
              .drawnSplats,
    0u);
  // A splat off to the side is clipped to its visible part: centre on the right edge, half of it.
  const double x = 1000.0 * (640.0 / b.focalPx);
  const SplatFillCost edge =
    estimateSplatFillCost(oneParticle({ float(x), 1000.0f, 0.0f }, 20.0f, 5.0f), cam, 1.0);
  const double side2 = 2.0 * h * b.focalPx / 1000.0;
  EXPECT_NEAR(edge.pixels, 0.5 * side2 * side2, 1e-3 * side2 * side2);
}

// Inside a cumulus (10,000 particles, camera at its box centre, fovy 30, 1280x720): the fill
// without the fade and with it, printed. Asserted: without the fade some splats cover the whole
// viewport; the fade saves at least half of the fill (the figure measured is printed).
TEST(NearSplatFade, FadeCutsTheFillInsideACloud)
{
  CloudBuildOptions o;
  o.type = CloudType::CumulusMediocris;
  o.particleCount = 10000;
  const Particles p = buildCloud(o);
  const OrientedBox box = fitBounds(p);
  PinholeCamera cam;
  cam.eye = box.centre;
  cam.target = box.centre + glm::dvec3(0.0, 1.0, 0.0);
  cam.fovYDeg = 30.0;
  cam.width = 1280;
  cam.height = 720;
  const SplatFillCost all = estimateSplatFillCost(p, cam, 1.0);
  const SplatFillCost faded = estimateSplatFillCost(p, cam, 1.0, NearSplatFadeSettings{});
  std::cout << "inside a 10k-particle cumulus: " << all.screenFills << " screen fills ("
            << all.fullScreenSplats << " full-screen splats) without the fade, "
            << faded.screenFills << " (" << faded.fullScreenSplats << ") with it\n";
  EXPECT_GT(all.fullScreenSplats, 0u);
  EXPECT_LT(faded.pixels, 0.5 * all.pixels);
  EXPECT_LE(faded.drawnSplats, all.drawnSplats);
}

TEST(NearSplatFade, BadSettingsThrowOneClearLine)
{
  NearSplatFadeSettings s;
  s.nearDistanceM = -1.0;
  try
  {
    validateNearSplatFadeSettings(s);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(
      e.what(), "error: near splat fade: nearDistanceM: expected a number in [0, 1e6], found -1");
  }
  s = {};
  s.maxScreenFraction = 0.0;
  EXPECT_THROW(validateNearSplatFadeSettings(s), InputError);
  s = {};
  s.startFraction = 1.0;
  EXPECT_THROW(validateNearSplatFadeSettings(s), InputError);
  s = {};
  s.startFraction = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validateNearSplatFadeSettings(s), InputError);
  PinholeCamera cam;
  EXPECT_THROW(estimateSplatFillCost(Particles{}, cam, 0.0), InputError);
}
