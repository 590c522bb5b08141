// Pass 2 (single scattering to the eye) on the CPU.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/EyeScattering.h"

using namespace cloudlayer;

namespace
{
Particles oneParticle(float tau = 2.0f, float albedo = 0.8f)
{
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 10.0f, tau, albedo, glm::vec3(1.0f, 0.5f, 0.25f) });
  return ps;
}
} // namespace

TEST(EyeScattering, BoundedFormIsAlbedoPhaseIncident)
{
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> incident{ glm::vec3(0.5f) };
  EyeScatteringSettings s;
  s.phase = PhaseFunction::rayleigh();
  // Sun at the zenith, eye to the east: theta = 90 degrees, p = 3/4.
  const auto c = computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, { 1, 0, 0 }, s);
  const double expected = 0.8 * 0.75 / (4.0 * M_PI) * 0.5;
  EXPECT_NEAR(c[0].x, expected, 1e-7);
  EXPECT_NEAR(c[0].y, expected * 0.5, 1e-7);
  EXPECT_NEAR(c[0].z, expected * 0.25, 1e-7);
}

TEST(EyeScattering, LookingIntoTheSunIsTheSilverLining)
{
  // theta = 0 when the eye looks toward the sun: the sunlight travels from the sun through the
  // particle to the eye. With HG g = 0.85 that is far brighter than the back-lit view.
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> incident{ glm::vec3(1.0f) };
  EyeScatteringSettings s;
  s.phase = PhaseFunction::henyeyGreenstein(0.85);
  const glm::dvec3 sun(0, 0, 1);
  const auto intoSun = computeEyeScatteringForDirection(ps, incident, sun, { 0, 0, -1 }, s);
  const auto sunBehind = computeEyeScatteringForDirection(ps, incident, sun, { 0, 0, 1 }, s);
  EXPECT_NEAR(intoSun[0].x, 0.8 * s.phase(1.0) / (4 * M_PI), 1e-5);
  EXPECT_NEAR(sunBehind[0].x, 0.8 * s.phase(-1.0) / (4 * M_PI), 1e-6);
  EXPECT_GT(intoSun[0].x, 100.0f * sunBehind[0].x);
}

TEST(EyeScattering, PaperModeCarriesTau)
{
  const Particles ps = oneParticle(3.0f);
  const std::vector<glm::vec3> incident{ glm::vec3(1.0f) };
  EyeScatteringSettings s;
  s.phase = PhaseFunction::rayleigh();
  s.mode = ScatteringMode::Paper;
  const auto c = computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, { 1, 0, 0 }, s);
  EXPECT_NEAR(c[0].x, 3.0 * 0.8 * 0.75 / (4 * M_PI), 1e-6);
}

TEST(EyeScattering, PerspectiveEyeUsesEachParticlesDirection)
{
  Particles ps;
  ps.push_back({ glm::vec3(0, 0, 0), 5.0f, 1.0f, 1.0f, glm::vec3(1.0f) });
  ps.push_back({ glm::vec3(0, 0, 100), 5.0f, 1.0f, 1.0f, glm::vec3(1.0f) });
  const std::vector<glm::vec3> incident(2, glm::vec3(1.0f));
  EyeScatteringSettings s;
  s.phase = PhaseFunction::henyeyGreenstein(0.5);
  // Eye between them, sun at the zenith: the lower particle is seen looking down (sunlight
  // continues downward past it? no: the eye is above it, theta = 180), the upper one from below
  // (theta = 0, into the sun).
  const auto c = computeEyeScattering(ps, incident, { 0, 0, 1 }, { 0, 0, 50 }, s);
  EXPECT_NEAR(c[0].x, s.phase(-1.0) / (4 * M_PI), 1e-6);
  EXPECT_NEAR(c[1].x, s.phase(1.0) / (4 * M_PI), 1e-6);
  // An eye exactly at a particle's centre: finite.
  const auto atCentre = computeEyeScattering(ps, incident, { 0, 0, 1 }, { 0, 0, 0 }, s);
  EXPECT_TRUE(std::isfinite(atCentre[0].x));
}

TEST(EyeScattering, BadInputsRejected)
{
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> none;
  const std::vector<glm::vec3> one{ glm::vec3(1.0f) };
  EXPECT_THROW(computeEyeScatteringForDirection(ps, none, { 0, 0, 1 }, { 1, 0, 0 }), InputError);
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 0 }, { 1, 0, 0 }), InputError);
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 1 }, { 0, 0, 0 }), InputError);
  EXPECT_THROW(computeEyeScattering(ps, one, { 0, 0, 1 }, { NAN, 0, 0 }), InputError);
}

TEST(EyeScattering, ManyParticlesInParallelMatchOneByOne)
{
  Particles ps;
  for (int i = 0; i < 40000; ++i)
  {
    ps.push_back({ glm::vec3(float(i % 200), float(i / 200), float(i % 17)), 3.0f, 1.0f, 0.9f,
      glm::vec3(1.0f) });
  }
  const std::vector<glm::vec3> incident(ps.size(), glm::vec3(0.7f));
  const glm::dvec3 eye(50, -300, 40);
  const auto all = computeEyeScattering(ps, incident, { 0.3, 0.2, 0.9 }, eye);
  Particles single;
  single.push_back(ps[31234]);
  const auto one =
    computeEyeScattering(single, std::vector<glm::vec3>{ glm::vec3(0.7f) }, { 0.3, 0.2, 0.9 }, eye);
  EXPECT_EQ(all[31234], one[0]);
}
