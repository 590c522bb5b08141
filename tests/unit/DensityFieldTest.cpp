// The exact density query (DensityField.h): against brute-force sums over all particles, the
// truncation bound, majorants that bound sigma in their cells, and the cell walk.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/DensityField.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"
#include "cloudlayer/ReferenceRenderer.h"

using namespace cloudlayer;

namespace
{
Particles humilis(std::size_t count)
{
  CloudBuildOptions options;
  options.type = CloudType::CumulusHumilis;
  options.seed = 3;
  options.particleCount = count;
  return buildCloud(options);
}

struct Brute
{
  double truncated = 0.0; // the sum over particles within the cut
  glm::dvec3 scattering{ 0.0 };
  double full = 0.0;         // the untruncated sum
  double omittedBound = 0.0; // exp(-c^2/2) * peak over the particles left out
};

Brute brute(const Particles& ps, const glm::dvec3& x, double cut)
{
  Brute b;
  for (std::size_t k = 0; k < ps.size(); ++k)
  {
    const double s = double(ps.radiusM[k]) * double(SIGMA_PER_RADIUS);
    const double v = particleDensity(ps[k], x);
    const double r = glm::length(x - glm::dvec3(ps.centre[k]));
    b.full += v;
    if (r < cut * s)
    {
      b.truncated += v;
      b.scattering += v * double(ps.albedo[k]) * glm::dvec3(ps.colour[k]);
    }
    else
    {
      b.omittedBound +=
        std::exp(-0.5 * cut * cut) * double(ps.tau[k]) / (s * std::sqrt(2.0 * std::numbers::pi));
    }
  }
  return b;
}

// Points: half near particle centres (where the density peaks), half uniform in the grid's box.
glm::dvec3 testPoint(const Particles& ps, const DensityField& f, Random& rng, int i)
{
  if (i % 2 == 0)
  {
    const std::size_t k = std::size_t(rng.below(ps.size()));
    const double s = double(ps.radiusM[k]) * 0.5;
    return glm::dvec3(ps.centre[k]) + glm::dvec3(rng.normal(), rng.normal(), rng.normal()) * s;
  }
  const glm::dvec3 u(rng.uniform(), rng.uniform(), rng.uniform());
  return f.lo() + u * (f.hi() - f.lo());
}
} // namespace

TEST(DensityField, MatchesBruteForceSumsWithinTheTruncationBound)
{
  Particles ps = humilis(400);
  ps.tau[5] = 0.0f; // a particle without density is left out
  for (std::size_t k = 0; k < ps.size(); k += 3)
  {
    ps.albedo[k] = 0.5f;
    ps.colour[k] = glm::vec3(1.0f, 0.5f, 0.25f);
  }
  for (double cut : { 3.0, 5.0 })
  {
    DensityFieldSettings settings;
    settings.cutoffSigmas = cut;
    const DensityField field(ps, settings);
    Random rng(11);
    double worstOmitted = 0.0;
    double peak = 0.0;
    for (int i = 0; i < 3000; ++i)
    {
      const glm::dvec3 x = testPoint(ps, field, rng, i);
      const Brute b = brute(ps, x, cut);
      const DensitySample s = field.sample(x);
      // Same terms, summed in the same order (index order): equal to rounding.
      ASSERT_NEAR(s.sigma, b.truncated, 1e-12 * b.truncated + 1e-300) << i;
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_NEAR(s.scattering[c], b.scattering[c], 1e-12 * b.truncated + 1e-300);
        ASSERT_LE(s.scattering[c], s.sigma * (1.0 + 1e-12));
      }
      // Against the untruncated field: within the stated bound.
      ASSERT_LE(std::abs(s.sigma - b.full), b.omittedBound * (1.0 + 1e-9) + 1e-300) << i;
      worstOmitted = std::max(worstOmitted, b.full - s.sigma);
      peak = std::max(peak, b.full);
    }
    EXPECT_EQ(field.sigma(field.lo() - glm::dvec3(1.0)), 0.0);
    EXPECT_EQ(field.majorant(field.hi() + glm::dvec3(1.0)), 0.0);
    if (cut == 5.0)
    {
      // What the cut leaves out is a few e^-12.5 = 3.7e-6 of the field's peak.
      EXPECT_LT(worstOmitted, 2e-5 * peak);
      std::printf(
        "density field: cut 5 s: largest omitted density %.3g of the peak\n", worstOmitted / peak);
    }
  }
}

TEST(DensityField, SmallGridBudgetsStayExact)
{
  // Cells and references capped far below need: the cells grow, the query stays exact.
  const Particles ps = humilis(200);
  DensityFieldSettings settings;
  settings.maxCells = 64;
  settings.maxEntries = 5000;
  const DensityField field(ps, settings);
  EXPECT_LE(field.cells(0) * field.cells(1) * field.cells(2), std::size_t(64));
  EXPECT_LE(field.entries(), std::size_t(5000));
  Random rng(5);
  for (int i = 0; i < 500; ++i)
  {
    const glm::dvec3 x = testPoint(ps, field, rng, i);
    const Brute b = brute(ps, x, settings.cutoffSigmas);
    ASSERT_NEAR(field.sigma(x), b.truncated, 1e-12 * b.truncated + 1e-300);
  }
}

TEST(DensityField, MajorantBoundsSigmaInEveryCellAndTheWalkCoversTheRay)
{
  const Particles ps = humilis(400);
  const DensityField field(ps);
  Random rng(17);
  double sumSigma = 0.0;
  double sumMajorant = 0.0;
  for (int i = 0; i < 20000; ++i)
  {
    const glm::dvec3 x = testPoint(ps, field, rng, i);
    const double s = field.sigma(x);
    const double m = field.majorant(x);
    ASSERT_LE(s, m) << i;
    sumSigma += s;
    sumMajorant += m;
  }
  // Not a vacuous bound: a global majorant would be far looser than the per-cell ones.
  EXPECT_GT(sumSigma / sumMajorant, 0.2);
  EXPECT_LT(sumMajorant / 20000.0, 0.5 * field.maxMajorant());

  // Rays in random directions through random points: spans are contiguous, cover the clipped
  // ray, and each span's majorant bounds sigma on it.
  for (int r = 0; r < 200; ++r)
  {
    const glm::dvec3 through = testPoint(ps, field, rng, r);
    double dx = 0.0, dy = 0.0, dz = 0.0;
    rng.unitBall(dx, dy, dz);
    glm::dvec3 d(dx, dy, dz);
    if (r % 7 == 0)
    {
      d = glm::dvec3(0.0, 0.0, r % 2 ? 1.0 : -1.0); // along an axis
    }
    d = glm::normalize(d);
    const glm::dvec3 o = through - 2000.0 * d;
    double c0 = 0.0, c1 = 0.0;
    if (!field.clip(o, d, c0, c1))
    {
      continue;
    }
    MajorantWalk walk(field, o, d);
    double t0 = 0.0, t1 = 0.0, m = 0.0;
    double expect = c0;
    int spans = 0;
    while (walk.next(t0, t1, m))
    {
      ASSERT_NEAR(t0, expect, 1e-9);
      ASSERT_GE(t1, t0);
      for (double f : { 0.01, 0.3, 0.5, 0.77, 0.99 })
      {
        const double t = t0 + f * (t1 - t0);
        ASSERT_LE(field.sigma(o + d * t), m * (1.0 + 1e-6)) << r << " span " << spans;
      }
      expect = t1;
      ++spans;
    }
    EXPECT_NEAR(expect, c1, 1e-6 * (1.0 + c1)) << r;
    EXPECT_GT(spans, 0);
  }
  // A walk that stops at tMax.
  const glm::dvec3 centre = 0.5 * (field.lo() + field.hi());
  MajorantWalk shortWalk(field, centre, { 1.0, 0.0, 0.0 }, 1.5 * field.cellSizeM());
  double t0 = 0.0, t1 = 0.0, m = 0.0, last = 0.0;
  while (shortWalk.next(t0, t1, m))
  {
    last = t1;
  }
  EXPECT_DOUBLE_EQ(last, 1.5 * field.cellSizeM());
}

TEST(DensityField, EmptyAndBadInputs)
{
  const DensityField empty{ Particles{} };
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.sigma(glm::dvec3(0.0)), 0.0);
  MajorantWalk walk(empty, glm::dvec3(0.0), { 1.0, 0.0, 0.0 });
  double t0 = 0.0, t1 = 0.0, m = 0.0;
  EXPECT_FALSE(walk.next(t0, t1, m));
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 8.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  const auto with = [](auto change)
  {
    DensityFieldSettings s;
    change(s);
    return s;
  };
  EXPECT_THROW(DensityField(ps, with([](auto& s) { s.cutoffSigmas = 2.0; })), InputError);
  EXPECT_THROW(DensityField(ps, with([](auto& s) { s.cutoffSigmas = NAN; })), InputError);
  EXPECT_THROW(DensityField(ps, with([](auto& s) { s.cellFraction = 0.0; })), InputError);
  EXPECT_THROW(DensityField(ps, with([](auto& s) { s.maxCells = 0; })), InputError);
  ps.radiusM[0] = -1.0f;
  EXPECT_THROW(DensityField{ ps }, InputError);
}

TEST(DensityField, TheRayMarchersOpticalDepthAgreesWithTheExactField)
{
  // The forward-model reference samples the field on a grid (trilinear, cut at 4 s); along lines
  // through a real cloud its optical depth must agree with quadrature of the exact field. Its
  // header states the trilinear flattening: at most 3 h^2 / (8 s^2) = 2.3% at h = s / 4 for the
  // median particle, less on average (lines cross many particles at random offsets); the 4 s cut
  // leaves out at most e^-8 = 3.4e-4 of each particle's tau. Accepted: 2.5% on each line and
  // 1% on the mean, on lines of optical depth > 0.5 (measured: 0.9991 on the mean, worst line
  // 0.88% off).
  const Particles ps = humilis(300);
  const DensityField field(ps);
  const ReferenceVolume volume(ps, { 0.3, -0.4, 0.8 });
  double smallest = INFINITY;
  for (float r : ps.radiusM)
  {
    smallest = std::min(smallest, 0.5 * double(r));
  }
  Random rng(23);
  double sumExact = 0.0;
  double sumMarched = 0.0;
  int lines = 0;
  double worst = 0.0;
  for (int i = 0; i < 60; ++i)
  {
    const glm::dvec3 through = testPoint(ps, field, rng, 0);
    double dx = 0.0, dy = 0.0, dz = 0.0;
    rng.unitBall(dx, dy, dz);
    const glm::dvec3 d = glm::normalize(glm::dvec3(dx, dy, dz));
    const glm::dvec3 o = through - 3000.0 * d;
    double t0 = 0.0, t1 = 0.0;
    if (!field.clip(o, d, t0, t1))
    {
      continue;
    }
    const double h = smallest / 10.0;
    const int steps = int(std::ceil((t1 - t0) / h));
    const double dt = (t1 - t0) / steps;
    double exact = 0.0;
    for (int k = 0; k <= steps; ++k)
    {
      exact += (k == 0 || k == steps ? 0.5 : 1.0) * dt * field.sigma(o + d * (t0 + k * dt));
    }
    if (exact < 0.5)
    {
      continue;
    }
    const double marched = volume.opticalDepth(o, d);
    EXPECT_NEAR(marched, exact, 0.025 * exact) << i;
    worst = std::max(worst, std::abs(marched / exact - 1.0));
    sumExact += exact;
    sumMarched += marched;
    ++lines;
  }
  std::printf("ray marcher optical depth over %d lines: %.4f of the exact field's (worst line "
              "%.4f off)\n",
    lines,
    sumMarched / sumExact,
    worst);
  EXPECT_GT(lines, 30);
  EXPECT_NEAR(sumMarched / sumExact, 1.0, 0.01);
}
