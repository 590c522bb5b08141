// Pass 1 (multiple forward scattering) on the CPU: physics checks and the hard cases of issue #3,
// each with the property it keeps (finite, bounded by the sunlight, no light created, monotone).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/LightFrame.h"

using namespace cloudlayer;

namespace
{
Particle particle(glm::vec3 c, float r = 10.0f, float tau = 1.0f, float albedo = 0.9f)
{
  return { c, r, tau, albedo, glm::vec3(1.0f) };
}

// Every component finite and in [0, sunlight].
void expectBounded(const ForwardScatteringResult& result, glm::vec3 sunlight = glm::vec3(1.0f))
{
  for (std::size_t k = 0; k < result.incident.size(); ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      const float v = result.incident[k][c];
      ASSERT_TRUE(std::isfinite(v)) << "particle " << k;
      ASSERT_GE(v, 0.0f) << "particle " << k;
      ASSERT_LE(v, sunlight[c] * (1.0f + 1e-6f)) << "particle " << k;
    }
  }
}

const glm::dvec3 ZENITH(0.0, 0.0, 1.0);
} // namespace

TEST(LightFrame, OrthonormalRightHandedForEveryDirection)
{
  const glm::dvec3 directions[] = { { 0, 0, 1 }, { 0, 0, -1 }, { 1, 0, 0 }, { -1, 0, 0 },
    { 0, 1, 0 }, { 0, -1, 0 }, { 1, 1, 1 }, { 1e-300, 0, 1 }, { 0.3, -0.2, 0.9 } };
  for (const glm::dvec3& d : directions)
  {
    const LightFrame f = makeLightFrame(d);
    EXPECT_NEAR(glm::length(f.u), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(f.v), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.u, f.v), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.u, f.travel), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(f.u, f.v) - f.travel), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(f.travel - glm::normalize(d)), 0.0, 1e-12);
  }
}

TEST(ForwardScattering, OneParticleSeesTheSun)
{
  Particles ps;
  ps.push_back(particle({ 0, 0, 0 }));
  ForwardScatteringSettings s;
  s.sunlight = glm::vec3(1.0f, 0.9f, 0.8f);
  const auto r = computeForwardScattering(ps, ZENITH, s);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(r.incident[0][c], s.sunlight[c], 1e-6f);
  }
  EXPECT_EQ(r.order.size(), 1u);
}

TEST(ForwardScattering, UpstreamParticleShadesTheOneBehindIt)
{
  // Two equal particles on the sun's axis, the sun at the zenith: the lower one reads the
  // Gaussian-weighted mean of the upper one's attenuated profile,
  //   I/I0 = 1 - (1 - a f) (1 - (1 - e^-tau) / tau)
  // (integrals of G and G e^-tau G over the plane). Fine raster: within 0.5%.
  for (double tau : { 0.3, 2.0, 8.0 })
  {
    Particles ps;
    ps.push_back(particle({ 0, 0, 0 }, 20.0f, float(tau), 0.9f));  // below: downstream
    ps.push_back(particle({ 0, 0, 50 }, 20.0f, float(tau), 0.9f)); // above: upstream
    ForwardScatteringSettings s;
    s.rasterSize = 512;
    const auto r = computeForwardScattering(ps, ZENITH, s);
    EXPECT_EQ(r.order[0], 1u);
    EXPECT_NEAR(r.incident[1].x, 1.0f, 1e-6f);
    const double af = 0.9 * r.forwardFraction;
    const double expected = 1.0 - (1.0 - af) * (1.0 - (1.0 - std::exp(-tau)) / tau);
    EXPECT_NEAR(r.incident[0].x, expected, 5e-3 * expected) << "tau " << tau;
  }
}

TEST(ForwardScattering, Deterministic)
{
  Particles ps;
  for (int i = 0; i < 2000; ++i)
  {
    ps.push_back(particle({ float((i * 37) % 200), float((i * 91) % 170), float((i * 53) % 150) },
      8.0f + float(i % 7), 0.5f + float(i % 5)));
  }
  const auto a = computeForwardScattering(ps, { 0.3, 0.4, 0.8 });
  const auto b = computeForwardScattering(ps, { 0.3, 0.4, 0.8 });
  EXPECT_EQ(a.incident, b.incident);
  EXPECT_EQ(a.order, b.order);
}

TEST(ForwardScatteringHardCases, TauZeroChangesNothing)
{
  Particles ps;
  for (int i = 0; i < 10; ++i)
  {
    ps.push_back(particle({ 0, 0, float(10 * i) }, 20.0f, 0.0f));
  }
  const auto r = computeForwardScattering(ps, ZENITH);
  for (const glm::vec3& v : r.incident)
  {
    EXPECT_NEAR(v.x, 1.0f, 1e-6f);
  }
}

TEST(ForwardScatteringHardCases, TauHugeBlocksWithoutUnderflowTrouble)
{
  // tau 1e30: exp underflows to 0; the particle behind sees only the forward-scattered part
  // (a f of the light), never NaN.
  Particles ps;
  ps.push_back(particle({ 0, 0, 0 }, 20.0f, 1e30f, 0.9f));
  ps.push_back(particle({ 0, 0, 50 }, 20.0f, 1e30f, 0.9f));
  ForwardScatteringSettings s;
  s.rasterSize = 256;
  const auto r = computeForwardScattering(ps, ZENITH, s);
  expectBounded(r);
  EXPECT_LT(r.incident[0].x, 0.9 * r.forwardFraction * 1.05 + 0.02);
}

TEST(ForwardScatteringHardCases, AlbedoZeroAbsorbsAlbedoOneStaysBounded)
{
  for (float albedo : { 0.0f, 1.0f })
  {
    Particles ps;
    for (int i = 0; i < 200; ++i)
    {
      ps.push_back(particle({ 0, 0, float(5 * i) }, 30.0f, 3.0f, albedo));
    }
    ForwardScatteringSettings s;
    s.phase = PhaseFunction::henyeyGreenstein(0.99); // f_gamma near 1: the hardest bounded case
    const auto r = computeForwardScattering(ps, ZENITH, s);
    expectBounded(r);
    const float bottom = r.incident[0].x; // the last shaded, under 199 others
    if (albedo == 0.0f)
    {
      // Only the rims of the footprint, where the stack is thin, still let light through.
      EXPECT_LT(bottom, 0.01f);
    }
    else
    {
      EXPECT_GT(bottom, 0.0f);
    }
  }
}

TEST(ForwardScatteringHardCases, RadiusTinyAndHuge)
{
  for (float radius : { 1e-6f, 1e6f })
  {
    Particles ps;
    ps.push_back(particle({ 0, 0, 0 }, radius, 5.0f));
    ps.push_back(particle({ 0, 0, 10 }, radius, 5.0f));
    ps.push_back(particle({ 100, 0, 20 }, 10.0f, 5.0f));
    const auto r = computeForwardScattering(ps, ZENITH);
    expectBounded(r);
    EXPECT_GT(r.pixelSizeM, 0.0);
  }
}

TEST(ForwardScatteringHardCases, ZeroParticles)
{
  const auto r = computeForwardScattering(Particles{}, ZENITH);
  EXPECT_TRUE(r.incident.empty());
  EXPECT_TRUE(r.order.empty());
}

TEST(ForwardScatteringHardCases, ManyAtTheSamePositionAttenuateMonotonically)
{
  Particles ps;
  for (int i = 0; i < 1000; ++i)
  {
    ps.push_back(particle({ 5, 5, 5 }, 10.0f, 0.5f, 0.95f));
  }
  const auto r = computeForwardScattering(ps, { 0.2, -0.1, 1.0 });
  expectBounded(r);
  for (std::size_t i = 1; i < r.order.size(); ++i)
  {
    EXPECT_LE(r.incident[r.order[i]].x, r.incident[r.order[i - 1]].x) << i;
  }
  EXPECT_EQ(r.order[0], 0u); // ties in depth go by index
}

TEST(ForwardScatteringHardCases, SunAlongEachAxisAndAtTheZenith)
{
  Particles ps;
  for (int i = 0; i < 300; ++i)
  {
    ps.push_back(particle({ float((i * 13) % 100), float((i * 29) % 100), float((i * 7) % 100) },
      12.0f, 2.0f));
  }
  const glm::dvec3 suns[] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  for (const glm::dvec3& sun : suns)
  {
    const auto r = computeForwardScattering(ps, sun);
    expectBounded(r);
    // A hair off the axis gives nearly the same light (no degenerate frame, no jump).
    const auto nearby = computeForwardScattering(ps, sun + glm::dvec3(1e-7, 2e-7, -1e-7));
    double maxDiff = 0.0;
    for (std::size_t k = 0; k < ps.size(); ++k)
    {
      maxDiff = std::max(maxDiff, double(glm::length(r.incident[k] - nearby.incident[k])));
    }
    EXPECT_LT(maxDiff, 0.05) << sun.x << "," << sun.y << "," << sun.z;
  }
}

TEST(ForwardScatteringHardCases, FootprintUnderOnePixel)
{
  // A 1 km field with 1 cm particles on a 16-pixel raster: every footprint is a tiny fraction of
  // a pixel. No division by zero; the opacity is spread over the pixel, so a stack of them
  // attenuates by their area fraction, not as if each filled the pixel.
  Particles ps;
  ps.push_back(particle({ 0, 0, 0 }, 500.0f, 0.0f));   // sets the raster's extent
  for (int i = 0; i < 100; ++i)
  {
    ps.push_back(particle({ 1, 1, float(10 + i) }, 0.01f, 1e6f));
  }
  ps.push_back(particle({ 1, 1, 0 }, 0.01f, 1.0f)); // under the stack
  ForwardScatteringSettings s;
  s.rasterSize = 16;
  const auto r = computeForwardScattering(ps, ZENITH, s);
  expectBounded(r);
  EXPECT_GT(r.incident.back().x, 0.99f);
}

TEST(ForwardScatteringHardCases, StronglyForwardPhaseNeverExceedsTheSun)
{
  // HG g = 0.99 with the bounded form: incident light never exceeds I_0, never goes negative,
  // over a dense cloud of thousands of particles.
  Particles ps;
  for (int i = 0; i < 5000; ++i)
  {
    const float a = float(i) * 2.39996f;
    const float rr = 200.0f * std::sqrt(float(i) / 5000.0f);
    ps.push_back(particle({ rr * std::cos(a), rr * std::sin(a), float((i * 31) % 400) }, 25.0f,
      4.0f, 1.0f));
  }
  ForwardScatteringSettings s;
  s.phase = PhaseFunction::henyeyGreenstein(0.99);
  s.sunlight = glm::vec3(2.0f, 1.5f, 1.0f);
  const auto r = computeForwardScattering(ps, { 0.1, 0.2, 1.0 }, s);
  expectBounded(r, s.sunlight);
}

TEST(ForwardScatteringHardCases, ThousandsAlongOneRay)
{
  Particles ps;
  for (int i = 0; i < 5000; ++i)
  {
    ps.push_back(particle({ 0, 0, float(i) }, 5.0f, 0.2f, 0.9f));
  }
  const auto r = computeForwardScattering(ps, ZENITH);
  expectBounded(r);
  for (std::size_t i = 1; i < r.order.size(); ++i)
  {
    ASSERT_LE(r.incident[r.order[i]].x, r.incident[r.order[i - 1]].x + 1e-7f) << i;
  }
  EXPECT_LT(r.incident[0].x, 0.01f); // under 1000 optical depths
}

TEST(ForwardScatteringHardCases, PaperModeStaysFinite)
{
  // The paper's linear form multiplies light at every particle for a forward-peaked phase
  // function; float shows the growth, the clamp keeps it finite.
  Particles ps;
  for (int i = 0; i < 200; ++i)
  {
    ps.push_back(particle({ 0, 0, float(i) }, 20.0f, 5.0f, 1.0f));
  }
  ForwardScatteringSettings s;
  s.mode = ScatteringMode::Paper;
  s.phase = PhaseFunction::henyeyGreenstein(0.99);
  const auto r = computeForwardScattering(ps, ZENITH, s);
  bool grew = false;
  for (const glm::vec3& v : r.incident)
  {
    EXPECT_TRUE(std::isfinite(v.x));
    EXPECT_LE(v.x, PAPER_MODE_LIMIT);
    grew = grew || v.x > 1.0f;
  }
  EXPECT_TRUE(grew);
  s.phase = PhaseFunction::rayleigh();
  expectBounded(computeForwardScattering(ps, ZENITH, s)); // Rayleigh: p(0) gamma/4pi is tiny
}

TEST(ForwardScatteringHardCases, NonFiniteInputsRejectedAtTheBoundary)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Particles good;
  good.push_back(particle({ 0, 0, 0 }));
  Particles bad;
  bad.push_back(particle({ 0, nan, 0 }));
  EXPECT_THROW(computeForwardScattering(bad, ZENITH), InputError);
  EXPECT_THROW(computeForwardScattering(good, { 0.0, 0.0, 0.0 }), InputError);
  EXPECT_THROW(computeForwardScattering(good, { nan, 0.0, 1.0 }), InputError);
  ForwardScatteringSettings s;
  s.gammaSr = 0.0;
  EXPECT_THROW(computeForwardScattering(good, ZENITH, s), InputError);
  s = {};
  s.rasterSize = 0;
  EXPECT_THROW(computeForwardScattering(good, ZENITH, s), InputError);
  s = {};
  s.sunlight = glm::vec3(1.0f, std::numeric_limits<float>::infinity(), 1.0f);
  EXPECT_THROW(computeForwardScattering(good, ZENITH, s), InputError);
  try
  {
    computeForwardScattering(bad, ZENITH);
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(e.what(), "error: particle 0: y: expected a finite number (metres), found nan");
  }
}
