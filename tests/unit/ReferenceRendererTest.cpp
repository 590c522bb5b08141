// The reference renderer: ray marching the continuous density field (issue #4 item 3).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/ReferenceRenderer.h"
#include "cloudlayer/SplatImage.h"

using namespace cloudlayer;

namespace
{
constexpr double PI = std::numbers::pi;

// A distant camera with a narrow field: nearly orthographic, looking at `target` from `eye`.
PinholeCamera distantCamera(const glm::dvec3& eye, const glm::dvec3& target, double halfWidthM,
  int size)
{
  PinholeCamera c;
  c.eye = eye;
  c.target = target;
  c.up = std::abs(glm::normalize(target - eye).z) > 0.9 ? glm::dvec3(0.0, 1.0, 0.0)
                                                          : glm::dvec3(0.0, 0.0, 1.0);
  c.fovYDeg = 2.0 * std::atan(halfWidthM / glm::length(target - eye)) * 180.0 / PI;
  c.width = size;
  c.height = size;
  return c;
}

double pixel(const LinearImage& image, int x, int y, int c)
{
  return image.rgb[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3 + std::size_t(c)];
}

Particles smallHumilis(std::size_t count = 300)
{
  CloudBuildOptions options;
  options.type = CloudType::CumulusHumilis;
  options.seed = 7;
  options.particleCount = count;
  return buildCloud(options);
}
} // namespace

TEST(ReferenceRenderer, ThinParticleMatchesAnalyticSingleScattering)
{
  // Thin (tau 0.01): L(rho) = a colour p(cos theta) / (4 pi) * tau exp(-rho^2 / (2 s^2)) up to
  // attenuation of order tau / 2, so the image integrated over the particle's plane is
  // a colour p / (4 pi) * tau * 2 pi s^2.
  Particles ps;
  const double r = 8.0;
  const double s = r * SIGMA_PER_RADIUS;
  ps.push_back({ glm::vec3(0.0f), float(r), 0.01f, 0.9f, glm::vec3(1.0f, 0.5f, 0.25f) });
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.3, -0.8, 0.5));
  const double distance = 2000.0;
  const int size = 64;
  const PinholeCamera camera =
    distantCamera({ 0.0, -distance, 0.0 }, glm::dvec3(0.0), 5.0 * s, size);
  ReferenceSettings settings;
  const LinearImage image = renderReference(ps, toSun, camera, settings);
  const double focal = 0.5 * size / std::tan(0.5 * camera.fovYDeg * PI / 180.0);
  const double pixelArea = (distance / focal) * (distance / focal);
  const double cosTheta = glm::dot(-toSun, glm::dvec3(0.0, -1.0, 0.0));
  const double base = settings.phase(cosTheta) / (4.0 * PI) * 0.01 * 2.0 * PI * s * s;
  const double tint[3] = { 0.9, 0.45, 0.225 };
  for (int c = 0; c < 3; ++c)
  {
    double sum = 0.0;
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        sum += pixel(image, x, y, c);
      }
    }
    const double expected = tint[c] * base;
    EXPECT_NEAR(sum * pixelArea, expected, 0.02 * expected) << "channel " << c;
  }
}

TEST(ReferenceRenderer, RayIntoTheSunThroughACentreSeesTheAnalyticRadiance)
{
  // Looking straight into the sun through a particle's centre: at optical depth t' from the
  // sun's side, sunlight is exp(-(1 - a f) t') and the path to the eye transmits
  // exp(-(tau - t')), so L = p(1) / (4 pi) exp(-tau) (exp(a f tau) - 1) / f, and without the
  // forward pass a p(1) / (4 pi) tau exp(-tau). This checks the transmittance to the eye, the
  // attenuation of sunlight and the forward-scattering gain at once.
  const double tau = 3.0;
  const double a = 0.8;
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 8.0f, float(tau), float(a), glm::vec3(1.0f) });
  const glm::dvec3 toSun(0.0, -1.0, 0.0);
  const PinholeCamera camera = distantCamera({ 0.0, 5000.0, 0.0 }, glm::dvec3(0.0), 16.0, 33);
  ReferenceSettings settings;
  settings.phase = PhaseFunction::henyeyGreenstein(0.85);
  const double p = settings.phase(1.0) / (4.0 * PI);
  const double f = settings.phase.forwardConeFraction(settings.gammaSr);

  settings.forwardScattering = false;
  const ReferenceVolume plain(ps, toSun, settings);
  const double expectedOff = a * p * tau * std::exp(-tau);
  EXPECT_NEAR(pixel(plain.render(camera), 16, 16, 0), expectedOff, 0.01 * expectedOff);

  settings.forwardScattering = true;
  const double expectedOn = p * std::exp(-tau) * std::expm1(a * f * tau) / f;
  const LinearImage on = renderReference(ps, toSun, camera, settings);
  EXPECT_NEAR(pixel(on, 16, 16, 1), expectedOn, 0.01 * expectedOn);
  EXPECT_GT(expectedOn, 1.2 * expectedOff); // the forward pass matters here (f about 0.3)

  // The optical depth along lines through the centre and at offset s.
  EXPECT_NEAR(plain.opticalDepth({ -100.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 }), tau, 0.005 * tau);
  // A diagonal line at distance 2 from the centre: tau exp(-2^2 / (2 s^2)). Off the grid's
  // lines trilinear interpolation cuts the Gaussian's peak (measured: 0.9% low at h = s / 4).
  const glm::dvec3 diagonal = glm::normalize(glm::dvec3(1.0, 1.0, 1.0));
  const glm::dvec3 nearest = std::sqrt(2.0) * glm::dvec3(1.0, -1.0, 0.0);
  EXPECT_NEAR(plain.opticalDepth(nearest - 100.0 * diagonal, 3.0 * diagonal),
    tau * std::exp(-4.0 / 32.0), 0.015 * tau);
  EXPECT_NEAR(plain.opticalDepth({ 4.0, -100.0, 0.0 }, { 0.0, 1.0, 0.0 }), tau * std::exp(-0.5),
    0.005 * tau);
  EXPECT_EQ(plain.opticalDepth({ 100.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 }), 0.0);
}

TEST(ReferenceRenderer, HalvingTheStepChangesASmallCloudLittle)
{
  // cumulus_humilis, 300 particles, 48x48 framing view, sun to one side. Measured: rel_rmse
  // 0.0023 between stepFraction 0.25 (the default, 87^3 nodes) and 0.125 (172x250x171).
  // (cumulus_mediocris, 6000 particles, 256x256: 0.0076 from 0.5 to 0.25, 0.0019 from 0.25 to
  // 0.125: second order, as the trapezoid and trilinear errors should be.)
  const Particles ps = smallHumilis();
  const PinholeCamera camera =
    framingCamera(fitBounds(ps), glm::normalize(glm::dvec3(0.2, -1.0, 0.3)), 40.0, 48, 48);
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.6, -0.3, 0.7));
  ReferenceSettings settings;
  const auto t0 = std::chrono::steady_clock::now();
  const ReferenceVolume coarseVolume(ps, toSun, settings);
  const LinearImage coarse = coarseVolume.render(camera);
  const auto t1 = std::chrono::steady_clock::now();
  settings.stepFraction = 0.125;
  const ReferenceVolume fineVolume(ps, toSun, settings);
  const auto t2 = std::chrono::steady_clock::now();
  const LinearImage fine = fineVolume.render(camera);
  const auto t3 = std::chrono::steady_clock::now();
  const double change = relRmse(coarse.view(), fine.view());
  std::printf("reference: step halving on cumulus_humilis(300): rel_rmse %.5f; nodes %zu^3 -> "
              "%zux%zux%zu; %.3f s, build %.3f s, render %.3f s\n",
    change, coarseVolume.nodes(0), fineVolume.nodes(0), fineVolume.nodes(1), fineVolume.nodes(2),
    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
    std::chrono::duration<double>(t3 - t2).count());
  EXPECT_LT(change, 0.01);
  double sum = 0.0;
  for (float v : fine.rgb)
  {
    sum += v;
  }
  EXPECT_GT(sum, 0.0);
  // Deterministic.
  settings.stepFraction = 0.25;
  const LinearImage again = renderReference(ps, toSun, camera, settings);
  EXPECT_EQ(again.rgb, coarse.rgb);
}

TEST(ReferenceRenderer, RadianceIsBoundedAndForwardScatteringOnlyAddsLight)
{
  // Albedo 1: sunlight never exceeds I_0, so no pixel exceeds max p / (4 pi) (1 for isotropic);
  // the forward pass only cuts the attenuation of sunlight.
  Particles ps = smallHumilis(200);
  std::fill(ps.albedo.begin(), ps.albedo.end(), 1.0f);
  std::fill(ps.colour.begin(), ps.colour.end(), glm::vec3(1.0f));
  std::transform(ps.tau.begin(), ps.tau.end(), ps.tau.begin(), [](float t) { return 4.0f * t; });
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.0, 1.0, 0.2)); // sun behind the cloud
  const PinholeCamera camera =
    framingCamera(fitBounds(ps), glm::dvec3(0.0, -1.0, 0.0), 40.0, 32, 32);
  ReferenceSettings settings;
  settings.stepFraction = 0.5;
  settings.phase = PhaseFunction::isotropic();
  const LinearImage iso = renderReference(ps, toSun, camera, settings);
  for (float v : iso.rgb)
  {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0 / (4.0 * PI) * 1.0001);
  }

  settings.phase = PhaseFunction::henyeyGreenstein(0.85);
  settings.forwardScattering = false;
  const LinearImage off = renderReference(ps, toSun, camera, settings);
  settings.forwardScattering = true;
  const LinearImage on = renderReference(ps, toSun, camera, settings);
  const double bound = settings.phase(1.0) / (4.0 * PI);
  double sumOn = 0.0;
  double sumOff = 0.0;
  for (std::size_t i = 0; i < on.rgb.size(); ++i)
  {
    ASSERT_TRUE(std::isfinite(on.rgb[i]));
    ASSERT_LE(on.rgb[i], bound * 1.0001);
    ASSERT_GE(on.rgb[i], off.rgb[i] * (1.0f - 1e-5f)) << i;
    sumOn += on.rgb[i];
    sumOff += off.rgb[i];
  }
  EXPECT_GT(sumOn, 1.05 * sumOff);
}

TEST(ReferenceRenderer, EmptyCloudIsBlack)
{
  const PinholeCamera camera = distantCamera({ 0.0, -100.0, 0.0 }, glm::dvec3(0.0), 10.0, 8);
  const LinearImage image = renderReference(Particles{}, { 0.0, 0.0, 1.0 }, camera);
  EXPECT_EQ(image.width, 8);
  EXPECT_EQ(image.rgb.size(), std::size_t(8 * 8 * 3));
  EXPECT_TRUE(std::all_of(image.rgb.begin(), image.rgb.end(), [](float v) { return v == 0.0f; }));
}

TEST(ReferenceRenderer, BadInputsThrowInputError)
{
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 8.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  const PinholeCamera camera = distantCamera({ 0.0, -100.0, 0.0 }, glm::dvec3(0.0), 10.0, 8);
  const glm::dvec3 toSun(0.0, 0.0, 1.0);
  const auto with = [](auto change) {
    ReferenceSettings s;
    change(s);
    return s;
  };
  EXPECT_THROW(renderReference(ps, { 0.0, 0.0, 0.0 }, camera), InputError);
  EXPECT_THROW(renderReference(ps, { NAN, 0.0, 1.0 }, camera), InputError);
  EXPECT_THROW(renderReference(ps, toSun, camera, with([](auto& s) { s.stepFraction = 0.0; })), InputError);
  EXPECT_THROW(renderReference(ps, toSun, camera, with([](auto& s) { s.stepFraction = NAN; })), InputError);
  EXPECT_THROW(renderReference(ps, toSun, camera, with([](auto& s) { s.gammaSr = -0.1; })), InputError);
  EXPECT_THROW(renderReference(ps, toSun, camera, with([](auto& s) { s.gammaSr = 13.0; })), InputError);
  EXPECT_THROW(renderReference(ps, toSun, camera, with([](auto& s) { s.maxVoxels = 10; })), InputError);
  EXPECT_THROW(renderReference(ps, toSun, camera, with([](auto& s) { s.sunlight = glm::vec3(1.0f, -1.0f, 1.0f); })), InputError);
  PinholeCamera badCamera = camera;
  badCamera.width = 0;
  EXPECT_THROW(renderReference(ps, toSun, badCamera), InputError);
  badCamera = camera;
  badCamera.target = badCamera.eye;
  EXPECT_THROW(renderReference(ps, toSun, badCamera), InputError);
  Particles bad = ps;
  bad.radiusM[0] = NAN;
  EXPECT_THROW(renderReference(bad, toSun, camera), InputError);
  bad = ps;
  bad.albedo[0] = 1.5f;
  EXPECT_THROW(ReferenceVolume(bad, toSun), InputError);
  const ReferenceVolume volume(ps, toSun);
  EXPECT_THROW(volume.opticalDepth(glm::dvec3(0.0), glm::dvec3(0.0)), InputError);
}

// Timing and convergence on a full cumulus mediocris (not run by default: seconds, not ms).
// --gtest_also_run_disabled_tests --gtest_filter='*ReferenceMediocris*'
TEST(ReferenceRenderer, DISABLED_ReferenceMediocrisTiming)
{
  CloudBuildOptions options;
  options.type = CloudType::CumulusMediocris;
  options.particleCount = 6000;
  const Particles ps = buildCloud(options);
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.5, -0.4, 0.75));
  const PinholeCamera camera =
    framingCamera(fitBounds(ps), glm::normalize(glm::dvec3(0.3, -1.0, 0.25)), 40.0, 256, 256);
  ReferenceSettings settings;
  LinearImage previous;
  for (double fraction : { 0.5, 0.25, 0.125 })
  {
    settings.stepFraction = fraction;
    settings.maxVoxels = std::size_t(1) << 26;
    const auto t0 = std::chrono::steady_clock::now();
    const ReferenceVolume volume(ps, toSun, settings);
    const auto t1 = std::chrono::steady_clock::now();
    const LinearImage image = volume.render(camera);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("mediocris 6000 256x256 stepFraction %.3f: spacing %.2f m, nodes %zux%zux%zu, "
                "build %.2f s, render %.2f s",
      fraction, volume.spacingM(), volume.nodes(0), volume.nodes(1), volume.nodes(2),
      std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
    if (!previous.rgb.empty())
    {
      std::printf(", rel_rmse vs previous %.5f", relRmse(previous.view(), image.view()));
    }
    std::printf("\n");
    previous = image;
  }
}

// The grid budget at high particle counts (issue #4 item 3): cumulus congestus with 100000
// particles, 128x128, the default maxVoxels 2^23 against 2^25 and 2^26, with time and the change
// against the finest. Minutes, not run by default:
// --gtest_also_run_disabled_tests --gtest_filter='*ReferenceHundredThousand*'
TEST(ReferenceRenderer, DISABLED_ReferenceHundredThousandBudget)
{
  CloudBuildOptions options;
  options.type = CloudType::CumulusCongestus;
  options.particleCount = 100000;
  const Particles ps = buildCloud(options);
  std::vector<double> sigmas;
  for (float r : ps.radiusM)
  {
    sigmas.push_back(0.5 * double(r));
  }
  std::nth_element(sigmas.begin(), sigmas.begin() + std::ptrdiff_t(sigmas.size() / 2), sigmas.end());
  const double medianS = sigmas[sigmas.size() / 2];
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.5, -0.4, 0.75));
  const PinholeCamera camera =
    framingCamera(fitBounds(ps), glm::normalize(glm::dvec3(0.3, -1.0, 0.25)), 40.0, 128, 128);
  ReferenceSettings settings;
  std::vector<LinearImage> images;
  for (int log2 : { 23, 25, 26 })
  {
    settings.maxVoxels = std::size_t(1) << log2;
    const auto t0 = std::chrono::steady_clock::now();
    const ReferenceVolume volume(ps, toSun, settings);
    const auto t1 = std::chrono::steady_clock::now();
    images.push_back(volume.render(camera));
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("congestus 100000 128x128 maxVoxels 2^%d: spacing %.3f m = %.3f median s, nodes "
                "%zux%zux%zu, build %.2f s, render %.2f s\n",
      log2, volume.spacingM(), volume.spacingM() / medianS, volume.nodes(0), volume.nodes(1),
      volume.nodes(2), std::chrono::duration<double>(t1 - t0).count(),
      std::chrono::duration<double>(t2 - t1).count());
  }
  for (std::size_t i = 0; i + 1 < images.size(); ++i)
  {
    std::printf("rel_rmse against 2^26: %.5f\n", relRmse(images[i].view(), images.back().view()));
  }
}
