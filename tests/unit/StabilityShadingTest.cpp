// Issue #8 part 2, "hard cases stay numerically stable": the shading passes (pass 1, pass 2),
// the CPU splat compositor and the reference renderer on degenerate sun directions, coincident
// particles, extreme optical depths and sizes, and cameras inside clouds. Each test is named by
// the property it keeps: Finite, Bounded (no light created), Monotone, ScaleInvariant.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ForwardScatteringPlan.h"
#include "cloudlayer/LightFrame.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/ReferenceRenderer.h"
#include "cloudlayer/SplatImage.h"

namespace
{
using namespace cloudlayer;

// Sunlight with a colour, so that a channel mix-up or a channel created from another shows.
const glm::vec3 SUNLIGHT{ 1.0f, 0.6f, 0.25f };

// Sun directions (cloud to sun) that stress the light frame: the zenith, straight down, each
// horizontal axis (the horizon), an axis diagonal, and directions a hair off the vertical axis
// (where the frame's helper-axis choice switches).
std::vector<glm::dvec3> hardSunDirections()
{
  return { { 0.0, 0.0, 1.0 },
    { 0.0, 0.0, -1.0 },
    { 1.0, 0.0, 0.0 },
    { -1.0, 0.0, 0.0 },
    { 0.0, 1.0, 0.0 },
    { 0.0, -1.0, 0.0 },
    { 1.0, 1.0, 1.0 },
    { 1e-12, 0.0, 1.0 },
    { 0.0, 1e-12, 1.0 },
    { 1e-300, 1e-300, 1.0 },
    { 1e-9, -1e-9, -1.0 },
    { 1.0, 1e-15, 0.0 } };
}

Particles smallCumulus(std::size_t count = 600)
{
  CloudBuildOptions options;
  options.type = CloudType::CumulusHumilis;
  options.seed = 7;
  options.particleCount = count;
  return buildCloud(options);
}

bool finite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Largest value of the phase function over all angles (sampled every 0.05 degrees, ends
// included: the two-lobe HG peaks at theta = 0 and has its back lobe at 180 degrees).
double maxPhase(const PhaseFunction& phase)
{
  double m = 0.0;
  for (int i = 0; i <= 3600; ++i)
  {
    m = std::max(m, phase(std::cos(M_PI * i / 3600.0)));
  }
  return m;
}

// Every I_k finite and in [0, I_0] per channel: pass 1 creates no light.
void expectIncidentBounded(const std::vector<glm::vec3>& incident, const glm::vec3& sunlight)
{
  for (std::size_t k = 0; k < incident.size(); ++k)
  {
    ASSERT_TRUE(finite(incident[k])) << "particle " << k;
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_GE(incident[k][c], 0.0f) << "particle " << k << " channel " << c;
      ASSERT_LE(incident[k][c], sunlight[c]) << "particle " << k << " channel " << c;
    }
  }
}

Particles coincident(std::size_t n, const glm::vec3& at, float radius, float tau, float albedo)
{
  Particles p;
  for (std::size_t i = 0; i < n; ++i)
  {
    p.push_back({ at, radius, tau, albedo, glm::vec3(1.0f) });
  }
  return p;
}
} // namespace

// The light frame is orthonormal and right-handed for every hard direction (no degenerate cross
// product at the zenith, the nadir or a hair off them). Tolerance 1e-14: a few double ulps.
TEST(StabilityShading, LightFrameOrthonormalForDegenerateDirections)
{
  for (const glm::dvec3& toSun : hardSunDirections())
  {
    const LightFrame f = makeLightFrame(-toSun);
    EXPECT_NEAR(glm::length(f.u), 1.0, 1e-14);
    EXPECT_NEAR(glm::length(f.v), 1.0, 1e-14);
    EXPECT_NEAR(glm::length(f.travel), 1.0, 1e-14);
    EXPECT_NEAR(glm::dot(f.u, f.v), 0.0, 1e-14);
    EXPECT_NEAR(glm::dot(f.u, f.travel), 0.0, 1e-14);
    EXPECT_LT(glm::length(glm::cross(f.u, f.v) - f.travel), 1e-14);
    EXPECT_LT(glm::length(f.travel + glm::normalize(toSun)), 1e-14);
  }
}

// Pass 1 then pass 2 for every hard sun direction, in both modes' default (bounded): I_k finite
// and in [0, I_0] per channel; the eye colours finite, >= 0 and at most
// a_k colour_k max_theta p / (4 pi) I_k (the pass-2 factor at its largest; relative 1e-6 for the
// float product).
TEST(StabilityShading, PassesFiniteAndBoundedForDegenerateSunDirections)
{
  const Particles particles = smallCumulus();
  ForwardScatteringSettings settings;
  settings.sunlight = SUNLIGHT;
  const double pMax4pi = maxPhase(settings.phase) / (4.0 * M_PI);
  for (const glm::dvec3& toSun : hardSunDirections())
  {
    SCOPED_TRACE(testing::Message() << "sun " << toSun.x << " " << toSun.y << " " << toSun.z);
    const ForwardScatteringResult r = computeForwardScattering(particles, toSun, settings);
    ASSERT_EQ(r.incident.size(), particles.size());
    expectIncidentBounded(r.incident, SUNLIGHT);
    EXPECT_GT(r.pixelSizeM, 0.0);
    EXPECT_TRUE(std::isfinite(r.pixelSizeM));

    // Views: into the sun, away from it, across it, and from a point inside the cloud.
    const std::vector<glm::dvec3> eyes = { toSun * 1e4,
      -toSun * 1e4,
      glm::cross(toSun, glm::dvec3(0.3, 0.5, 0.7)) * 1e4,
      glm::dvec3(particles.centre[0]) };
    for (const glm::dvec3& eye : eyes)
    {
      const std::vector<glm::vec3> s = computeEyeScattering(particles, r.incident, toSun, eye);
      for (std::size_t k = 0; k < s.size(); ++k)
      {
        ASSERT_TRUE(finite(s[k])) << k;
        for (int c = 0; c < 3; ++c)
        {
          const double bound =
            particles.albedo[k] * particles.colour[k][c] * pMax4pi * r.incident[k][c];
          ASSERT_GE(s[k][c], 0.0f) << k;
          ASSERT_LE(s[k][c], bound * (1.0 + 1e-6)) << k;
        }
      }
    }
  }
}

// Paper mode (the linear form, unbounded by design) with Rayleigh stays finite and >= 0 for the
// same directions: its raster is clamped at PAPER_MODE_LIMIT.
TEST(StabilityShading, PaperModeFiniteForDegenerateSunDirections)
{
  const Particles particles = smallCumulus();
  ForwardScatteringSettings settings;
  settings.mode = ScatteringMode::Paper;
  settings.phase = PhaseFunction::rayleigh();
  for (const glm::dvec3& toSun : hardSunDirections())
  {
    const ForwardScatteringResult r = computeForwardScattering(particles, toSun, settings);
    for (const glm::vec3& i : r.incident)
    {
      ASSERT_TRUE(finite(i));
      ASSERT_GE(std::min({ i.x, i.y, i.z }), 0.0f);
      ASSERT_LE(std::max({ i.x, i.y, i.z }), PAPER_MODE_LIMIT);
    }
  }
}

// The sun a hair (1e-12 rad, 1e-9 rad) off the zenith against exactly at it: the light frame's
// helper axis switches there (x at the zenith, y next to it), turning the raster by 90 degrees
// about the light. The fitted raster is the bounding square, which a quarter turn maps onto
// itself pixel for pixel, so I_k must be continuous: the largest difference is set by float
// summation order and by particles whose depths differ by less than the tilt moves them (their
// order along the light can swap). Measured: max 0 over 600 particles for 1e-12, 1.0e-7 for
// 1e-9; asserted 1e-4 of I_0 (a swap of two overlapping particles would show as ~1e-1).
TEST(StabilityShading, PassOneContinuousAtTheZenith)
{
  const Particles particles = smallCumulus();
  ForwardScatteringSettings settings;
  const ForwardScatteringResult zenith =
    computeForwardScattering(particles, { 0.0, 0.0, 1.0 }, settings);
  for (double tilt : { 1e-12, 1e-9 })
  {
    for (const glm::dvec3& toSun :
      { glm::dvec3(tilt, 0.0, 1.0), glm::dvec3(0.0, tilt, 1.0), glm::dvec3(-tilt, tilt, 1.0) })
    {
      const ForwardScatteringResult r = computeForwardScattering(particles, toSun, settings);
      double maxDiff = 0.0;
      for (std::size_t k = 0; k < particles.size(); ++k)
      {
        maxDiff = std::max(maxDiff, double(glm::length(r.incident[k] - zenith.incident[k])));
      }
      EXPECT_LT(maxDiff, 1e-4) << "tilt " << tilt << " sun " << toSun.x << " " << toSun.y;
    }
  }
}

// 5,000 coincident particles of tau 5 each on one ray (total tau 25,000), in float: every I_k
// finite and in [0, I_0]; along the order (downstream) I_k never increases (tolerance 1e-6 of
// I_0: one float rounding of the weighted mean); without forward scattering, and with albedo 0,
// the light downstream is dark: I_k is the G-weighted mean of the transmittance exp(-T G) over
// the footprint, T = 5,000 * 5, which for the whole Gaussian is
// integral G e^(-T G) dA / integral G dA = (1 - e^(-T)) / T = 4e-5 (the dim tails keep some
// light); the quad cuts part of the tails (measured 1.3e-5), so at most 1 / T.
TEST(StabilityShading, CoincidentParticlesFiniteBoundedMonotone)
{
  for (float albedo : { 0.0f, 0.9f, 1.0f })
  {
    for (bool forward : { true, false })
    {
      SCOPED_TRACE(testing::Message() << "albedo " << albedo << " forward " << forward);
      const Particles p = coincident(5000, glm::vec3(10.0f, -3.0f, 1500.0f), 50.0f, 5.0f, albedo);
      ForwardScatteringSettings settings;
      settings.sunlight = SUNLIGHT;
      settings.forwardScattering = forward;
      settings.rasterSize = 32; // the footprint still covers 1,000 pixels; 4x faster than 64
      const ForwardScatteringResult r = computeForwardScattering(p, { 0.0, 0.0, 1.0 }, settings);
      expectIncidentBounded(r.incident, SUNLIGHT);
      for (std::size_t i = 1; i < r.order.size(); ++i)
      {
        const glm::vec3 up = r.incident[r.order[i - 1]];
        const glm::vec3 down = r.incident[r.order[i]];
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_LE(down[c], up[c] + 1e-6f) << "step " << i << " channel " << c;
        }
      }
      EXPECT_EQ(r.incident[r.order.front()], SUNLIGHT); // the first sees the sun unattenuated
      const glm::vec3 last = r.incident[r.order.back()];
      if (!forward || albedo == 0.0f)
      {
        EXPECT_LE(std::max({ last.x, last.y, last.z }), SUNLIGHT.x / (5000.0f * 5.0f));
      }
    }
  }
}

// Thousands of particles strung along one ray (spread in depth, like a long dense column):
// bounded and monotone downstream, and the eye colours after them finite.
TEST(StabilityShading, ColumnOfParticlesAlongOneRayMonotone)
{
  Particles p;
  for (int i = 0; i < 3000; ++i)
  {
    p.push_back({ glm::vec3(0.0f, 0.0f, float(i) * 0.5f), 20.0f, 2.0f, 1.0f, glm::vec3(1.0f) });
  }
  ForwardScatteringSettings settings;
  settings.sunlight = SUNLIGHT;
  const ForwardScatteringResult r = computeForwardScattering(p, { 0.0, 0.0, 1.0 }, settings);
  expectIncidentBounded(r.incident, SUNLIGHT);
  for (std::size_t i = 1; i < r.order.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_LE(r.incident[r.order[i]][c], r.incident[r.order[i - 1]][c] + 1e-6f) << i;
    }
  }
  const std::vector<glm::vec3> s =
    computeEyeScattering(p, r.incident, { 0.0, 0.0, 1.0 }, { 0.0, -5000.0, 700.0 });
  for (const glm::vec3& c : s)
  {
    ASSERT_TRUE(finite(c));
  }
}

// What an 8-bit light raster would do with the same recurrence (a CPU simulation of the blend
// at the pixel under the centres, dst = source alpha + (1 - alpha) dst rounded to 1/255 after
// every particle, with the library's column opacity and f_gamma): it creates no light either
// (stays in [0, 1]), but thin particles stall it: with tau 0.001 a step changes the pixel by
// under half a level (0.001 * (1 - f_gamma a) < 0.5 / 255) and rounding undoes it, so 5,000 of
// them (total tau 5) leave the raster at full sunlight, where float attenuates it to the
// fixed-point value. Thick particles (tau 5) agree with float within 2 levels.
TEST(StabilityShading, EightBitBlendStallsOnThinParticles)
{
  const PhaseFunction phase = PhaseFunction::cloudDroplets();
  const float fGamma = float(phase.forwardConeFraction(0.09));
  const float albedo = 0.9f;
  auto simulate = [&](float tau, int n, bool eightBit)
  {
    float dst = 1.0f;
    const float alpha = columnOpacity(tau); // G = 1 at the centre
    for (int i = 0; i < n; ++i)
    {
      const float incident = dst; // a centred footprint reads (about) the centre pixel
      dst = albedo * fGamma * incident * alpha + (1.0f - alpha) * dst;
      if (eightBit)
      {
        dst = std::round(dst * 255.0f) / 255.0f;
      }
      EXPECT_GE(dst, 0.0f);
      EXPECT_LE(dst, 1.0f);
    }
    return dst;
  };
  // Float: the centre pixel after total tau 5 of thin particles is exp(-5 (1 - a f)) within the
  // first-order error of splitting it into 5,000 steps (relative 1e-3).
  const float thinFloat = simulate(0.001f, 5000, false);
  EXPECT_NEAR(thinFloat, std::exp(-5.0f * (1.0f - albedo * fGamma)), 1e-3f);
  EXPECT_EQ(simulate(0.001f, 5000, true), 1.0f); // 8 bits: no attenuation at all
  EXPECT_LT(thinFloat, 0.5f);
  const float thickFloat = simulate(5.0f, 5000, false);
  const float thick8 = simulate(5.0f, 5000, true);
  EXPECT_NEAR(thick8, thickFloat, 2.0f / 255.0f);
}

// Extreme optical depths: tau 1e6 (a wall), 1e-12 (nothing) and 0 beside ordinary particles;
// albedo 0 and 1. Pass 1, pass 2 and the splats stay finite and bounded. A tau 1e-12 particle
// in front of another changes its light by under 1e-6; behind a tau 1e6 wall without forward
// scattering the light is under 1e-6 of I_0 (not 0: the corners of the downstream particle's
// square footprint, 100 m from the wall's centre where its G is 1e-6 and tau G ~ 1, keep light,
// at weight G ~ (1/2560)^2 of the centre's; measured 2.2e-8).
TEST(StabilityShading, ExtremeOpticalDepthsFiniteBounded)
{
  const glm::dvec3 toSun(0.0, 0.0, 1.0);
  for (float tau : { 1e6f, 1e-12f, 0.0f, 3e38f })
  {
    for (float albedo : { 0.0f, 1.0f })
    {
      SCOPED_TRACE(testing::Message() << "tau " << tau << " albedo " << albedo);
      Particles p;
      p.push_back({ glm::vec3(0.0f, 0.0f, 100.0f), 40.0f, tau, albedo, glm::vec3(1.0f) });
      p.push_back({ glm::vec3(5.0f, 0.0f, 0.0f), 40.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
      ForwardScatteringSettings settings;
      settings.sunlight = SUNLIGHT;
      const ForwardScatteringResult r = computeForwardScattering(p, toSun, settings);
      expectIncidentBounded(r.incident, SUNLIGHT);
      if (tau < 1e-6f)
      {
        EXPECT_LT(glm::length(r.incident[1] - SUNLIGHT), 1e-6f);
      }
      settings.forwardScattering = false;
      const ForwardScatteringResult dark = computeForwardScattering(p, toSun, settings);
      if (tau >= 1e6f)
      {
        EXPECT_LT(std::max({ dark.incident[1].x, dark.incident[1].y, dark.incident[1].z }), 1e-6f);
      }
      const std::vector<glm::vec3> s =
        computeEyeScattering(p, r.incident, toSun, { 0.0, -800.0, 50.0 });
      for (const glm::vec3& c : s)
      {
        ASSERT_TRUE(finite(c));
      }
      if (albedo == 0.0f)
      {
        EXPECT_EQ(s[0], glm::vec3(0.0f)); // albedo 0 scatters nothing toward the eye
      }
      PinholeCamera camera;
      camera.eye = { 0.0, -800.0, 50.0 };
      camera.target = { 0.0, 0.0, 50.0 };
      camera.width = camera.height = 48;
      const LinearImage image = compositeSplats(p, s, camera);
      const glm::vec3 sMax = glm::max(s[0], s[1]);
      for (std::size_t i = 0; i < image.rgb.size(); ++i)
      {
        ASSERT_TRUE(std::isfinite(image.rgb[i]));
        ASSERT_GE(image.rgb[i], 0.0f);
        // Back-to-front "over" is a convex combination: no pixel exceeds the brightest splat
        // colour (relative 1e-6 for float rounding).
        ASSERT_LE(image.rgb[i], sMax[int(i % 3)] * (1.0f + 1e-6f) + 1e-30f);
      }
    }
  }
}

// Scale invariance: a cloud scaled by k (centres and radii) with tau unchanged has the same
// optical geometry, so pass 1 gives the same I_k: the raster, footprints and order scale with it.
// From a 1 km cumulus to a 1 m one (k = 1e-3) and a 200 km one (k = 200). The difference comes
// from rounding the scaled float centres and radii (relative 6e-8, a 1e-5 pixel shift), measured
// 2.1e-7 of I_0 for both; asserted 1e-4.
TEST(StabilityShading, PassOneScaleInvariantFromOneMetreTo200Km)
{
  const Particles base = smallCumulus();
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.4, -0.3, 0.8));
  ForwardScatteringSettings settings;
  const ForwardScatteringResult r0 = computeForwardScattering(base, toSun, settings);
  for (float k : { 1e-3f, 200.0f })
  {
    Particles scaled = base;
    for (std::size_t i = 0; i < scaled.size(); ++i)
    {
      scaled.centre[i] *= k;
      scaled.radiusM[i] *= k;
    }
    const ForwardScatteringResult r = computeForwardScattering(scaled, toSun, settings);
    EXPECT_NEAR(r.pixelSizeM / r0.pixelSizeM, double(k), 1e-6 * k);
    double maxDiff = 0.0;
    for (std::size_t i = 0; i < base.size(); ++i)
    {
      maxDiff = std::max(maxDiff, double(glm::length(r.incident[i] - r0.incident[i])));
    }
    EXPECT_LT(maxDiff, 1e-4) << "k " << k;
    // Pass 2 for an eye direction is scale free too.
    const glm::dvec3 toEye(0.0, -1.0, 0.2);
    const auto s0 = computeEyeScatteringForDirection(base, r0.incident, toSun, toEye);
    const auto s = computeEyeScatteringForDirection(scaled, r.incident, toSun, toEye);
    for (std::size_t i = 0; i < base.size(); ++i)
    {
      ASSERT_LT(glm::length(s[i] - s0[i]), 1e-4f) << i;
    }
  }
}

// The reference renderer is scale invariant too (its spacing is a fraction of the median sigma):
// a 64-particle cluster at 1 m and at 200 km, each seen by a camera scaled with it, gives the
// same image within 1e-4 (relative RMSE; rounding of scaled float centres; measured 2.3e-5).
TEST(StabilityShading, ReferenceScaleInvariantFromOneMetreTo200Km)
{
  const Particles base = smallCumulus(64);
  const OrientedBox bounds0 = fitBounds(base);
  ReferenceSettings settings;
  settings.stepFraction = 0.5;
  const glm::dvec3 toSun(0.3, -0.2, 0.9);
  std::vector<LinearImage> images;
  // The cloud is about 1 km across: scale it to a 1 m and a 200 km cloud.
  for (float k : { 1e-3f, 200.0f })
  {
    Particles p = base;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      p.centre[i] *= k;
      p.radiusM[i] *= k;
    }
    OrientedBox bounds = bounds0;
    bounds.centre *= double(k);
    bounds.halfExtentsM *= double(k);
    const PinholeCamera camera = framingCamera(bounds, { 0.2, -1.0, 0.3 }, 40.0, 40, 40);
    images.push_back(renderReference(p, toSun, camera, settings));
  }
  double num = 0.0;
  double den = 0.0;
  for (std::size_t i = 0; i < images[0].rgb.size(); ++i)
  {
    ASSERT_TRUE(std::isfinite(images[1].rgb[i]));
    const double d = double(images[1].rgb[i]) - double(images[0].rgb[i]);
    num += d * d;
    den += double(images[0].rgb[i]) * double(images[0].rgb[i]);
  }
  ASSERT_GT(den, 0.0);
  EXPECT_LT(std::sqrt(num / den), 1e-4);
}

// The camera exactly at a particle's centre, on the cloud's bounding box, and deep inside a
// dense cloud: the splat compositor, pass 2 and the reference renderer stay finite and >= 0.
// Bounds: splats at most the brightest S_k (a convex combination); the reference at most
// max_theta p / (4 pi) * I_0 per channel (ReferenceRenderer.h: L <= max p/4pi I_0 (1 - T)),
// relative 1e-5 for float accumulation.
TEST(StabilityShading, CameraInsideCloudFiniteBounded)
{
  Particles dense = smallCumulus(400);
  for (float& t : dense.tau)
  {
    t *= 200.0f; // optical depth ~ 1e3 through the cloud
  }
  const OrientedBox bounds = fitBounds(dense);
  const glm::dvec3 toSun(0.2, 0.1, 1.0);
  ForwardScatteringSettings fs;
  fs.sunlight = SUNLIGHT;
  const ForwardScatteringResult r = computeForwardScattering(dense, toSun, fs);
  expectIncidentBounded(r.incident, SUNLIGHT);
  ReferenceSettings rs;
  rs.sunlight = SUNLIGHT;
  rs.stepFraction = 0.5;
  const ReferenceVolume volume(dense, toSun, rs);
  const double pMax4pi = maxPhase(rs.phase) / (4.0 * M_PI);

  const glm::dvec3 onBounds =
    bounds.centre + bounds.axes[0] * bounds.halfExtentsM.x; // the middle of a face
  const std::vector<glm::dvec3> eyes = {
    glm::dvec3(dense.centre[17]), onBounds, bounds.centre, glm::dvec3(dense.centre[0])
  };
  for (const glm::dvec3& eye : eyes)
  {
    SCOPED_TRACE(testing::Message() << "eye " << eye.x << " " << eye.y << " " << eye.z);
    const std::vector<glm::vec3> s = computeEyeScattering(dense, r.incident, toSun, eye);
    glm::vec3 sMax(0.0f);
    for (const glm::vec3& c : s)
    {
      ASSERT_TRUE(finite(c));
      ASSERT_GE(std::min({ c.x, c.y, c.z }), 0.0f);
      sMax = glm::max(sMax, c);
    }
    for (const glm::dvec3& look :
      { glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(0.0, 0.0, -1.0), -toSun })
    {
      PinholeCamera camera;
      camera.eye = eye;
      camera.target = eye + look * 100.0;
      camera.up = std::abs(look.z) > 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
      camera.fovYDeg = 90.0;
      camera.width = camera.height = 24;
      const LinearImage splats = compositeSplats(dense, s, camera);
      const LinearImage reference = volume.render(camera);
      for (std::size_t i = 0; i < splats.rgb.size(); ++i)
      {
        const int c = int(i % 3);
        ASSERT_TRUE(std::isfinite(splats.rgb[i]));
        ASSERT_GE(splats.rgb[i], 0.0f);
        ASSERT_LE(splats.rgb[i], sMax[c] * (1.0f + 1e-6f));
        ASSERT_TRUE(std::isfinite(reference.rgb[i]));
        ASSERT_GE(reference.rgb[i], 0.0f);
        ASSERT_LE(reference.rgb[i], pMax4pi * SUNLIGHT[c] * (1.0 + 1e-5));
      }
    }
  }
}

// A particle right in front of a camera with a very narrow field of view covers the whole image
// with a footprint of billions of pixels (reach = halfSize * focal / depth): it must be drawn,
// filling the view with its colour times alpha, not dropped by an overflowing pixel range.
// Here depth 0.02 sigma, fov 1e-4 degrees at 64 px: focal 3.7e7 px, reach ~ 7e9 px.
TEST(StabilityShading, SplatFillingTheViewIsDrawnAtNarrowFieldOfView)
{
  Particles p;
  p.push_back({ glm::vec3(0.0f, 0.0f, 0.0f), 2.0f, 5.0f, 1.0f, glm::vec3(1.0f) });
  const std::vector<glm::vec3> colours = { glm::vec3(0.5f, 0.25f, 0.125f) };
  PinholeCamera camera;
  camera.eye = { 0.0, -0.02, 0.0 }; // sigma 1 m: depth 0.02 sigma
  camera.target = { 0.0, 0.0, 0.0 };
  camera.fovYDeg = 1e-4;
  camera.width = camera.height = 64;
  const LinearImage image = compositeSplats(p, colours, camera);
  // The whole view lies within ~1e-9 m of the axis: G = 1 there, alpha = 1 - exp(-5).
  const float alpha = float(-std::expm1(-5.0));
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
  {
    ASSERT_NEAR(image.rgb[i], colours[0][int(i % 3)] * alpha, 1e-6f) << "pixel " << i / 3;
  }
}

// Paper mode with optical depths up to the largest float (validateParticles accepts any finite
// tau): the paper's source a tau p(0) gamma / (4 pi) I_k overflows float for tau above ~1e10
// once I_k has reached PAPER_MODE_LIMIT, and inf * G(rho) = NaN where the Gaussian underflows
// to 0 at a footprint's corners. Pass 1's I_k, pass 2's colours and the splats must stay
// finite, >= 0 and at most PAPER_MODE_LIMIT (the paper mode's documented ceiling).
TEST(StabilityShading, PaperModeFiniteForExtremeOpticalDepths)
{
  for (float tau : { 1e6f, 1e12f, 3e38f })
  {
    SCOPED_TRACE(testing::Message() << "tau " << tau);
    Particles p = coincident(3, glm::vec3(0.0f), 30.0f, tau, 1.0f);
    p.push_back({ glm::vec3(4.0f, 2.0f, -50.0f), 30.0f, tau, 1.0f, glm::vec3(1.0f) });
    ForwardScatteringSettings settings;
    settings.mode = ScatteringMode::Paper;
    settings.phase = PhaseFunction::rayleigh();
    const glm::dvec3 toSun(0.0, 0.0, 1.0);
    const ForwardScatteringResult r = computeForwardScattering(p, toSun, settings);
    for (const glm::vec3& i : r.incident)
    {
      ASSERT_TRUE(finite(i));
      ASSERT_GE(std::min({ i.x, i.y, i.z }), 0.0f);
      ASSERT_LE(std::max({ i.x, i.y, i.z }), PAPER_MODE_LIMIT);
    }
    EyeScatteringSettings eye;
    eye.mode = ScatteringMode::Paper;
    eye.phase = PhaseFunction::rayleigh();
    const std::vector<glm::vec3> s =
      computeEyeScattering(p, r.incident, toSun, { 0.0, -500.0, 0.0 }, eye);
    for (const glm::vec3& c : s)
    {
      ASSERT_TRUE(finite(c));
      ASSERT_GE(std::min({ c.x, c.y, c.z }), 0.0f);
      ASSERT_LE(std::max({ c.x, c.y, c.z }), PAPER_MODE_LIMIT);
    }
    PinholeCamera camera;
    camera.eye = { 0.0, -500.0, 0.0 };
    camera.width = camera.height = 32;
    const LinearImage image = compositeSplats(p, s, camera, ScatteringMode::Paper);
    for (float v : image.rgb)
    {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.0f);
    }
  }
}

namespace
{
double maxIncidentDifference(const ForwardScatteringResult& a, const ForwardScatteringResult& b)
{
  double m = 0.0;
  for (std::size_t i = 0; i < a.incident.size(); ++i)
  {
    m = std::max(m, double(glm::length(a.incident[i] - b.incident[i])));
  }
  return m;
}
} // namespace

// A sun that moves a hair: pass 1 is continuous in the sun direction away from the light frame's
// helper switches (a move of 1e-6 rad changes no I_k by more than 1e-4 of I_0; measured 2.1e-6,
// linear in the move), and where the helper axis switches (|x| = |y| < |z|, |x| = |z| < |y|)
// the raster turns about the light by a non-right angle, so I_k jumps by the raster's
// discretisation error: measured 0.26% and 0.23% of I_0 at 64 pixels, asserted under 1%, and
// well under the change a re-shade brings for a 0.5-degree move (measured 11%, asserted > 3x
// the jump): the switch cannot make a visible pop of its own.
TEST(StabilityShading, PassOneContinuousForAHairMoveAndSmallJumpAtFrameSwitch)
{
  const Particles particles = smallCumulus();
  const ForwardScatteringSettings settings;
  const glm::dvec3 s0 = glm::normalize(glm::dvec3(0.4, -0.3, 0.8));
  const ForwardScatteringResult r0 = computeForwardScattering(particles, s0, settings);
  const double hair = maxIncidentDifference(
    r0, computeForwardScattering(particles, s0 + glm::dvec3(1e-6, 0.0, 0.0), settings));
  EXPECT_LT(hair, 1e-4);
  const double reshadeStep = maxIncidentDifference(r0,
    computeForwardScattering(particles, s0 + glm::dvec3(0.5 * M_PI / 180.0, 0.0, 0.0), settings));
  const double eps = 1e-9;
  const double jumpXY =
    maxIncidentDifference(computeForwardScattering(particles, { 0.5, 0.5 - eps, 1.0 }, settings),
      computeForwardScattering(particles, { 0.5, 0.5 + eps, 1.0 }, settings));
  const double jumpXZ =
    maxIncidentDifference(computeForwardScattering(particles, { 0.3, 1.0, 0.3 - eps }, settings),
      computeForwardScattering(particles, { 0.3, 1.0, 0.3 + eps }, settings));
  EXPECT_LT(jumpXY, 0.01);
  EXPECT_LT(jumpXZ, 0.01);
  EXPECT_GT(reshadeStep, 3.0 * std::max(jumpXY, jumpXZ));
}

// Thousands of coincident splats on one pixel ray (pass 2's compositing) in float: 5,000 of tau 5
// converge to their colour S (back-to-front "over" is a convex combination: never above S), and
// 5,000 of tau 0.001 (total 5) reach S (1 - e^-5) within 1e-3 relative (float accumulation over
// 5,000 blends). An 8-bit framebuffer blending the same thin splats (simulated: rounded to
// 1/255 after each blend) stays at 0: each adds S alpha = 5e-4 < half a level, so a cloud of
// many thin particles vanishes in 8 bits, while float shows it; thick splats agree within a
// level.
TEST(StabilityShading, CoincidentSplatsBoundedAndWhatEightBitsDo)
{
  const glm::vec3 colour(0.5f, 0.3f, 0.1f);
  PinholeCamera camera;
  camera.eye = { 0.0, -1000.0, 0.0 };
  camera.width = camera.height = 9;
  camera.fovYDeg = 2.0; // the splat (sigma 25 m at 1 km) covers the whole image
  for (float tau : { 5.0f, 1e-3f })
  {
    const Particles p = coincident(5000, glm::vec3(0.0f), 50.0f, tau, 1.0f);
    const std::vector<glm::vec3> colours(p.size(), colour);
    const LinearImage image = compositeSplats(p, colours, camera);
    const std::size_t centre = (std::size_t(4) * 9 + 4) * 3;
    const double expected = -std::expm1(-5000.0 * tau);
    for (int c = 0; c < 3; ++c)
    {
      // The centre pixel lies on the axis through the particles: G = 1 there.
      EXPECT_NEAR(image.rgb[centre + std::size_t(c)], colour[c] * expected, 1e-3 * colour[c])
        << tau;
      for (std::size_t i = std::size_t(c); i < image.rgb.size(); i += 3)
      {
        ASSERT_LE(image.rgb[i], colour[c] * (1.0f + 1e-6f));
        ASSERT_GE(image.rgb[i], 0.0f);
      }
    }
    // The same blend in 8 bits at the centre, green channel.
    float dst8 = 0.0f;
    const float alpha = float(-std::expm1(-double(tau)));
    for (int i = 0; i < 5000; ++i)
    {
      dst8 = std::round((colour.y * alpha + (1.0f - alpha) * dst8) * 255.0f) / 255.0f;
    }
    if (tau < 1.0f)
    {
      EXPECT_EQ(dst8, 0.0f);
      EXPECT_GT(image.rgb[centre + 1], 0.29f);
    }
    else
    {
      EXPECT_NEAR(dst8, image.rgb[centre + 1], 1.0f / 255.0f);
    }
  }
}

// The reference renderer for every hard sun direction (its grid has one axis along the light,
// so the zenith and the axes are its degenerate cases): finite, >= 0 and at most
// max_theta p / (4 pi) * I_0 per channel (ReferenceRenderer.h), relative 1e-5.
TEST(StabilityShading, ReferenceFiniteAndBoundedForDegenerateSunDirections)
{
  const Particles particles = smallCumulus(64);
  ReferenceSettings settings;
  settings.sunlight = SUNLIGHT;
  settings.stepFraction = 0.5;
  const double pMax4pi = maxPhase(settings.phase) / (4.0 * M_PI);
  const PinholeCamera camera =
    framingCamera(fitBounds(particles), { 0.3, -1.0, 0.2 }, 40.0, 16, 16);
  for (const glm::dvec3& toSun : hardSunDirections())
  {
    SCOPED_TRACE(testing::Message() << "sun " << toSun.x << " " << toSun.y << " " << toSun.z);
    const LinearImage image = renderReference(particles, toSun, camera, settings);
    double total = 0.0;
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
    {
      ASSERT_TRUE(std::isfinite(image.rgb[i]));
      ASSERT_GE(image.rgb[i], 0.0f);
      ASSERT_LE(image.rgb[i], pMax4pi * SUNLIGHT[int(i % 3)] * (1.0 + 1e-5));
      total += image.rgb[i];
    }
    EXPECT_GT(total, 0.0); // the cloud is seen, lit
  }
}
