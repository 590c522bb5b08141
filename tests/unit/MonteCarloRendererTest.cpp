// The Monte Carlo reference (MonteCarloRenderer.h): order 1 against the forward-model ray
// marcher without forward scattering, transmittance estimators against quadrature, energy
// sanity, determinism, and 1/sqrt(spp) convergence.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/MonteCarloRenderer.h"
#include "cloudlayer/ReferenceRenderer.h"

using namespace cloudlayer;

namespace
{
Particles humilis(std::size_t count, std::uint64_t seed = 7)
{
  CloudBuildOptions options;
  options.type = CloudType::CumulusHumilis;
  options.seed = seed;
  options.particleCount = count;
  return buildCloud(options);
}

double total(const LinearImage& image)
{
  double sum = 0.0;
  for (float v : image.rgb)
  {
    sum += v;
  }
  return sum;
}

// sqrt(mean(se^2)) / sqrt(mean(ref^2)): the relative RMSE that noise alone gives.
double noiseRelRmse(const LinearImage& standardError, const LinearImage& reference)
{
  double se2 = 0.0;
  double ref2 = 0.0;
  for (std::size_t i = 0; i < reference.rgb.size(); ++i)
  {
    se2 += double(standardError.rgb[i]) * standardError.rgb[i];
    ref2 += double(reference.rgb[i]) * reference.rgb[i];
  }
  return std::sqrt(se2 / ref2);
}

// Standard error of the image's total from per-pixel standard errors: pixels are independent,
// a pixel's three channels come from the same paths, so their errors add (the bound for
// perfectly correlated channels; with grey albedo they are).
double totalError(const LinearImage& standardError)
{
  double se2 = 0.0;
  for (std::size_t p = 0; p + 2 < standardError.rgb.size(); p += 3)
  {
    const double pixel =
      double(standardError.rgb[p]) + standardError.rgb[p + 1] + standardError.rgb[p + 2];
    se2 += pixel * pixel;
  }
  return std::sqrt(se2);
}

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

TEST(MonteCarloRenderer, SingleScatteringMatchesTheRayMarcherWithoutForwardScattering)
{
  // Order 1 estimates exactly the integral the ray marcher computes with forwardScattering off.
  // Tolerances: the marcher's own error at stepFraction 0.125 (its step-halving test measures
  // 0.23% rel_rmse from 0.25 to 0.125, second order, so about 0.06% left) and its 4-sigma cut
  // (at most e^-8 = 3e-4 of each particle's optical depth on any line) against 5 sigmas here:
  // 1% for the systematic part, plus 3 times the noise the standard errors predict.
  Particles ps = humilis(60);
  for (std::size_t k = 0; k < ps.size(); k += 4)
  {
    ps.colour[k] = glm::vec3(1.0f, 0.7f, 0.4f); // per-channel albedo tint
  }
  const PinholeCamera camera =
    framingCamera(fitBounds(ps), glm::normalize(glm::dvec3(0.2, -1.0, 0.3)), 40.0, 24, 24);
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.6, -0.3, 0.7));
  ReferenceSettings ref;
  ref.forwardScattering = false;
  ref.stepFraction = 0.125;
  const LinearImage marched = renderReference(ps, toSun, camera, ref);

  MonteCarloSettings mc;
  mc.maxOrder = 1;
  mc.samplesPerPixel = 1024;
  const auto t0 = std::chrono::steady_clock::now();
  const MonteCarloImage traced = MonteCarloRenderer(ps, toSun, mc).render(camera);
  const double rel = relRmse(traced.image.view(), marched.view());
  const double noise = noiseRelRmse(traced.standardError, marched);
  const double flux = total(traced.image) / total(marched) - 1.0;
  const double fluxNoise = totalError(traced.standardError) / total(marched);
  std::printf("montecarlo order 1 vs ray marcher: rel_rmse %.4f (noise %.4f), total %+.4f "
              "(noise %.4f); %.2f s, %.1f queries per path\n",
    rel,
    noise,
    flux,
    fluxNoise,
    seconds(t0),
    double(traced.densityQueries) / double(traced.paths));
  EXPECT_LT(rel, 0.01 + 3.0 * noise);
  EXPECT_LT(std::abs(flux), 0.01 + 3.0 * fluxNoise);
  EXPECT_LT(noise, 0.05); // the test has power
}

TEST(MonteCarloRenderer, TransmittanceEstimatorsMatchQuadratureOfTheField)
{
  // Ratio tracking (shadow rays) and delta tracking (free paths) against exp(-integral sigma),
  // the integral by the trapezoid rule at 1/20 of the smallest s_k (error < 1e-5 relative).
  // Tolerance: 5 standard errors (ratio tracking's spread measured from the same draws would be
  // circular; its weights are in [0, 1] so its standard deviation is at most 1/2; delta
  // tracking's is sqrt(T (1 - T))) plus 1e-4.
  const Particles ps = humilis(120);
  MonteCarloRenderer renderer(ps, { 0.0, 0.0, 1.0 });
  const DensityField& field = renderer.field();
  double smallest = INFINITY;
  for (float r : ps.radiusM)
  {
    smallest = std::min(smallest, 0.5 * double(r));
  }
  const glm::dvec3 centre = 0.5 * (field.lo() + field.hi());
  const glm::dvec3 dirs[] = { glm::normalize(glm::dvec3(1.0, 0.2, 0.1)),
    glm::normalize(glm::dvec3(-0.3, 0.5, 0.8)),
    { 0.0, 0.0, 1.0 } };
  constexpr int SAMPLES = 20000;
  for (const glm::dvec3& d : dirs)
  {
    double t0 = 0.0, t1 = 0.0;
    ASSERT_TRUE(field.clip(centre, d, t0, t1));
    const double h = smallest / 20.0;
    const int steps = int(std::ceil((t1 - t0) / h));
    const double dt = (t1 - t0) / steps;
    double depth = 0.0;
    for (int i = 0; i <= steps; ++i)
    {
      depth += (i == 0 || i == steps ? 0.5 : 1.0) * dt * field.sigma(centre + d * (t0 + i * dt));
    }
    const double expected = std::exp(-depth);
    const auto estimate = renderer.estimateTransmittance(centre, d, SAMPLES, 3);
    std::printf("transmittance: optical depth %.3f, exact %.5f, ratio tracking %.5f, delta "
                "tracking %.5f\n",
      depth,
      expected,
      estimate.ratioTracking,
      estimate.deltaTracking);
    EXPECT_GT(depth, 0.1); // a ray that actually crosses cloud
    EXPECT_NEAR(estimate.ratioTracking, expected, 5.0 * 0.5 / std::sqrt(SAMPLES) + 1e-4);
    EXPECT_NEAR(estimate.deltaTracking,
      expected,
      5.0 * std::sqrt(expected * (1.0 - expected) / SAMPLES) + 1e-4);
  }
}

TEST(MonteCarloRenderer, EnergySanity)
{
  const Particles base = humilis(60);
  const PinholeCamera camera =
    framingCamera(fitBounds(base), glm::normalize(glm::dvec3(0.2, -1.0, 0.3)), 40.0, 16, 16);
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(-0.5, 0.6, 0.4)); // side and behind
  MonteCarloSettings mc;
  mc.samplesPerPixel = 64;

  // Albedo 0: nothing is scattered, only attenuated: the image is black (background 0).
  Particles black = base;
  std::fill(black.albedo.begin(), black.albedo.end(), 0.0f);
  const LinearImage none = renderMonteCarlo(black, toSun, camera, mc);
  EXPECT_TRUE(std::all_of(none.rgb.begin(), none.rgb.end(), [](float v) { return v == 0.0f; }));

  // A thin cloud converges to single scattering; a thick one does not. Isotropic phase, albedo 1.
  // The full and the order-1 renderings share a seed, so every path draws the same first
  // collision and sun sample in both: full - single is exactly the higher orders, >= 0. Bound:
  // with T = sum_k tau_k (no line crosses more optical depth), a scattered path collides again
  // with probability <= 1 - e^-T <= T, each sun sample weighs <= 1/(4 pi) against >= e^-T/(4 pi)
  // for order 1, so (full - single) / single <= T e^T / (1 - T) (all orders). Thin: tau / 250
  // (T = 0.32, bound 0.65; measured 0.0105); thick: tau x 4, where they must add at least 30%.
  mc.phase = PhaseFunction::isotropic();
  const auto scaled = [&](float f)
  {
    Particles p = base;
    std::transform(p.tau.begin(), p.tau.end(), p.tau.begin(), [f](float t) { return f * t; });
    std::fill(p.albedo.begin(), p.albedo.end(), 1.0f);
    return p;
  };
  for (float f : { 0.004f, 4.0f })
  {
    const Particles ps = scaled(f);
    double sumTau = 0.0;
    for (float t : ps.tau)
    {
      sumTau += double(t);
    }
    MonteCarloSettings full = mc;
    full.samplesPerPixel = f < 1.0f ? 4096 : 64; // thin: few paths collide at all
    MonteCarloSettings single = full;
    single.maxOrder = 1;
    const MonteCarloImage all = MonteCarloRenderer(ps, toSun, full).render(camera);
    const MonteCarloImage one = MonteCarloRenderer(ps, toSun, single).render(camera);
    for (std::size_t i = 0; i < all.image.rgb.size(); ++i)
    {
      ASSERT_TRUE(std::isfinite(all.image.rgb[i]) && std::isfinite(one.image.rgb[i]));
      ASSERT_GE(all.image.rgb[i], one.image.rgb[i] * (1.0f - 1e-6f)) << i; // higher orders add
    }
    const double gain = total(all.image) / total(one.image) - 1.0;
    const double bound = sumTau * std::exp(sumTau) / (1.0 - sumTau);
    std::printf("tau x %.3f (sum tau %.3f): multiple / single scattering - 1 = %.3g; collisions "
                "per path %.4g (order 1: %.4g)\n",
      double(f),
      sumTau,
      gain,
      double(all.collisions) / double(all.paths),
      double(one.collisions) / double(one.paths));
    EXPECT_GT(total(one.image), 0.0);
    if (f < 1.0f)
    {
      EXPECT_LT(gain, bound);
    }
    else
    {
      EXPECT_GT(gain, 0.3);
    }
  }

  // Deterministic for a seed; another seed gives other noise.
  MonteCarloSettings few = mc;
  few.samplesPerPixel = 4;
  const LinearImage a = renderMonteCarlo(base, toSun, camera, few);
  const LinearImage b = renderMonteCarlo(base, toSun, camera, few);
  EXPECT_EQ(a.rgb, b.rgb);
  few.seed = 2;
  EXPECT_NE(renderMonteCarlo(base, toSun, camera, few).rgb, a.rgb);
}

// About 2 s: ctest label `slow` (tests/unit/CMakeLists.txt runs the DISABLED_Slow* tests).
TEST(MonteCarloRenderer, DISABLED_SlowErrorFallsAsOneOverRootSpp)
{
  // A tiny cloud, 16x16: the RMS error against a 1024-spp image of another seed, with that
  // image's own noise (from its standard errors) taken out, for 4, 16 and 64 spp. 1/sqrt(spp)
  // predicts a factor 2 per step and 4 over both; accepted: 1.3 to 3 per step and 3 to 5.3 over
  // both (an RMS over a few hundred noisy values is itself uncertain by several per cent, more
  // where a few pixels have long tails; measured 1.54 and 2.60). HG 0.5: a forward peak as high as
  // the droplets' (p(0) = 57) gives the estimates a heavy tail, and at 4 spp a few pixels would
  // decide the RMS.
  const Particles ps = humilis(25, 9);
  const PinholeCamera camera =
    framingCamera(fitBounds(ps), glm::normalize(glm::dvec3(0.2, -1.0, 0.3)), 40.0, 16, 16);
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.4, 0.5, 0.6));
  MonteCarloSettings mc;
  mc.phase = PhaseFunction::henyeyGreenstein(0.5);
  mc.samplesPerPixel = 1024;
  mc.seed = 1000;
  const auto t0 = std::chrono::steady_clock::now();
  const MonteCarloImage truth = MonteCarloRenderer(ps, toSun, mc).render(camera);
  const double truthSeconds = seconds(t0);
  double truthNoise2 = 0.0;
  for (float v : truth.standardError.rgb)
  {
    truthNoise2 += double(v) * v;
  }
  truthNoise2 /= double(truth.standardError.rgb.size());
  double previous = 0.0;
  double first = 0.0;
  for (int spp : { 4, 16, 64 })
  {
    mc.samplesPerPixel = spp;
    mc.seed = std::uint64_t(spp);
    const LinearImage image = renderMonteCarlo(ps, toSun, camera, mc);
    double mse = 0.0;
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
    {
      const double d = double(image.rgb[i]) - truth.image.rgb[i];
      mse += d * d;
    }
    mse /= double(image.rgb.size());
    const double rmse = std::sqrt(std::max(0.0, mse - truthNoise2));
    std::printf("spp %d: rmse %.4g against 1024 spp (%.2f s)%s\n",
      spp,
      rmse,
      truthSeconds,
      previous > 0.0 ? (" ratio " + std::to_string(previous / rmse)).c_str() : "");
    if (previous > 0.0)
    {
      EXPECT_GT(previous / rmse, 1.3);
      EXPECT_LT(previous / rmse, 3.0);
    }
    else
    {
      first = rmse;
    }
    previous = rmse;
  }
  EXPECT_GT(first / previous, 3.0);
  EXPECT_LT(first / previous, 5.3);
}

// About 5 s: ctest label `slow`. With albedo 1 every bit of sunlight the cloud takes out of the
// beam leaves it again, scattered once or many times: the power the cloud takes,
// P_in = integral (1 - T) dA over the plane across the sun (sun irradiance 1; T by ratio tracking
// on a 48x48 grid of lines), equals the power it radiates,
// P_out = integral over directions of the radiant intensity I(w) = integral L dA, measured by 64
// distant cameras on a Fibonacci sphere (I = sum of pixel radiance times pixel area at the
// cloud). This checks every order at once: tracking, roulette, sun samples, phase sampling.
// Tolerance 3%: direction quadrature (64 points of a smooth function, isotropic phase), pixel
// quadrature (24x24 over soft edges), perspective (camera at 40 radii: depth spread +-2.5%, which
// averages out to first order) and noise (measured below).
TEST(MonteCarloRenderer, DISABLED_SlowScatteredPowerEqualsThePowerTakenFromTheSun)
{
  Particles ps = humilis(60);
  std::fill(ps.albedo.begin(), ps.albedo.end(), 1.0f);
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  for (const char* phaseName : { "isotropic", "rayleigh", "hg:0.5" })
  {
    MonteCarloSettings mc;
    mc.phase = PhaseFunction::parse(phaseName);
    mc.samplesPerPixel = 32;
    const MonteCarloRenderer renderer(ps, toSun, mc);
    const DensityField& field = renderer.field();
    const glm::dvec3 centre = 0.5 * (field.lo() + field.hi());
    const double radius = 0.5 * glm::length(field.hi() - field.lo());

    // P_in: lines along the sun direction over a square of side 2 radius.
    const glm::dvec3 a = glm::normalize(glm::cross(toSun, glm::dvec3(0.0, 0.0, 1.0)));
    const glm::dvec3 b = glm::cross(toSun, a);
    constexpr int LINES = 48;
    const double cell = 2.0 * radius / LINES;
    double powerIn = 0.0;
    for (int i = 0; i < LINES; ++i)
    {
      for (int j = 0; j < LINES; ++j)
      {
        const glm::dvec3 o = centre + a * (-radius + (i + 0.5) * cell) +
                             b * (-radius + (j + 0.5) * cell) + toSun * (2.0 * radius);
        const double t =
          renderer.estimateTransmittance(o, -toSun, 16, std::uint64_t(i * LINES + j)).ratioTracking;
        powerIn += (1.0 - t) * cell * cell;
      }
    }

    // P_out: 64 directions, each a narrow camera at 40 radii.
    constexpr int DIRECTIONS = 64;
    const double distance = 40.0 * radius;
    double powerOut = 0.0;
    double variance = 0.0;
    for (int k = 0; k < DIRECTIONS; ++k)
    {
      const double z = 1.0 - (2.0 * k + 1.0) / DIRECTIONS;
      const double phi = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
      const double rho = std::sqrt(1.0 - z * z);
      const glm::dvec3 w(rho * std::cos(phi), rho * std::sin(phi), z);
      PinholeCamera camera;
      camera.eye = centre + w * distance;
      camera.target = centre;
      camera.up = std::abs(w.z) > 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
      camera.fovYDeg = 2.0 * std::atan(radius / distance) * 180.0 / std::numbers::pi;
      camera.width = camera.height = 24;
      const double pixelArea = std::pow(2.0 * radius / camera.width, 2.0);
      const MonteCarloImage image = renderer.render(camera);
      double intensity = 0.0;
      for (std::size_t p = 0; p < image.image.rgb.size(); p += 3)
      {
        intensity += image.image.rgb[p] * pixelArea;
        variance += std::pow(
          image.standardError.rgb[p] * pixelArea * 4.0 * std::numbers::pi / DIRECTIONS, 2.0);
      }
      powerOut += intensity * 4.0 * std::numbers::pi / DIRECTIONS;
    }
    std::printf("albedo 1, %s: power taken from the sun %.1f m^2, scattered out %.1f m^2 (ratio "
                "%.4f, noise %.4f)\n",
      phaseName,
      powerIn,
      powerOut,
      powerOut / powerIn,
      std::sqrt(variance) / powerIn);
    EXPECT_NEAR(powerOut / powerIn, 1.0, 0.03) << phaseName;
  }
}

TEST(MonteCarloRenderer, EmptyCloudAndBadInputs)
{
  PinholeCamera camera;
  camera.width = camera.height = 8;
  const LinearImage image = renderMonteCarlo(Particles{}, { 0.0, 0.0, 1.0 }, camera);
  EXPECT_EQ(image.rgb.size(), std::size_t(8 * 8 * 3));
  EXPECT_TRUE(std::all_of(image.rgb.begin(), image.rgb.end(), [](float v) { return v == 0.0f; }));
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 8.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  const auto with = [](auto change)
  {
    MonteCarloSettings s;
    change(s);
    return s;
  };
  const glm::dvec3 up(0.0, 0.0, 1.0);
  EXPECT_THROW(renderMonteCarlo(ps, { 0.0, 0.0, 0.0 }, camera), InputError);
  EXPECT_THROW(renderMonteCarlo(ps, { NAN, 0.0, 1.0 }, camera), InputError);
  EXPECT_THROW(
    renderMonteCarlo(ps, up, camera, with([](auto& s) { s.samplesPerPixel = 0; })), InputError);
  EXPECT_THROW(renderMonteCarlo(ps, up, camera, with([](auto& s) { s.maxOrder = 0; })), InputError);
  EXPECT_THROW(
    renderMonteCarlo(ps, up, camera, with([](auto& s) { s.rouletteOrder = 0; })), InputError);
  EXPECT_THROW(
    renderMonteCarlo(ps, up, camera, with([](auto& s) { s.sunlight.y = -1.0f; })), InputError);
  EXPECT_THROW(renderMonteCarlo(ps, up, camera, with([](auto& s) { s.field.cutoffSigmas = 1.0; })),
    InputError);
  PinholeCamera bad = camera;
  bad.width = 0;
  EXPECT_THROW(renderMonteCarlo(ps, up, bad), InputError);
  ps.albedo[0] = 2.0f;
  EXPECT_THROW(renderMonteCarlo(ps, up, camera), InputError);
}
