#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/MultipleScatteringAmbient.h"

namespace
{
using cloudlayer::MultipleScatteringOctaves;
using cloudlayer::PhaseFunction;

constexpr double FOUR_PI = 4.0 * std::numbers::pi;

// Integral of S over the sphere of directions (midpoint rule in cos theta, 4000 nodes: the
// droplet phase function's forward peak p(0) = 57 is resolved to 1e-4).
double sphereIntegral(double tau,
  double albedo,
  const PhaseFunction& phase,
  const MultipleScatteringOctaves& o)
{
  const int n = 4000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double mu = -1.0 + (i + 0.5) * 2.0 / n;
    sum += cloudlayer::multipleScatteringSource(tau, mu, albedo, phase, o);
  }
  return sum * 2.0 / n * 2.0 * std::numbers::pi;
}
} // namespace

// One octave is the eye pass's single-scattering term: albedo p(theta) exp(-tau) / (4 pi).
TEST(MultipleScatteringAmbient, OneOctaveIsSingleScattering)
{
  MultipleScatteringOctaves one;
  one.octaves = 1;
  const PhaseFunction phase = PhaseFunction::cloudDroplets();
  for (double tau : { 0.0, 0.5, 3.0, 20.0 })
    for (double mu : { -1.0, -0.3, 0.0, 0.7, 1.0 })
    {
      EXPECT_DOUBLE_EQ(cloudlayer::multipleScatteringSource(tau, mu, 0.9, phase, one),
        0.9 * phase(mu) * std::exp(-tau) / FOUR_PI);
      EXPECT_EQ(cloudlayer::higherOrderScatteringSource(tau, mu, 0.9, phase, one), 0.0);
    }
}

// Albedo 0 scatters nothing; the higher orders are the full sum minus octave 0.
TEST(MultipleScatteringAmbient, ZeroAtAlbedoZero)
{
  const PhaseFunction phase = PhaseFunction::henyeyGreenstein(0.85);
  for (double tau : { 0.0, 2.0, 10.0 })
  {
    EXPECT_EQ(cloudlayer::multipleScatteringSource(tau, 0.3, 0.0, phase), 0.0);
    EXPECT_EQ(cloudlayer::higherOrderScatteringSource(tau, 0.3, 0.0, phase), 0.0);
    const double all = cloudlayer::multipleScatteringSource(tau, 0.3, 1.0, phase);
    const double higher = cloudlayer::higherOrderScatteringSource(tau, 0.3, 1.0, phase);
    EXPECT_NEAR(all - higher, phase(0.3) * std::exp(-tau) / FOUR_PI, 1e-15);
  }
}

// Bounded by the energy available: integrated over all directions, the source is
// albedo * sum (albedo b)^i exp(-a^i tau) (each octave's phase function has mean 1), never above
// the geometric series albedo / (1 - albedo b); it falls with depth; more octaves add light in
// the interior (tau 20: single scattering leaves exp(-20), the octaves keep far more).
TEST(MultipleScatteringAmbient, BoundedByEnergy)
{
  MultipleScatteringOctaves o; // a = b = c = 0.5 (the defaults' b = 1 has no finite series bound)
  o.extinctionScale = 0.5;
  o.contributionScale = 0.5;
  o.eccentricityScale = 0.5;
  const PhaseFunction phase = PhaseFunction::cloudDroplets();
  for (double albedo : { 0.5, 0.9, 1.0 })
  {
    double previous = 1e300;
    for (double tau : { 0.0, 0.1, 1.0, 5.0, 20.0, 100.0 })
    {
      double expected = 0.0;
      double weight = 1.0;
      for (int i = 0; i < o.octaves; ++i)
      {
        expected += weight * std::exp(-std::pow(o.extinctionScale, i) * tau);
        weight *= albedo * o.contributionScale;
      }
      expected *= albedo;
      const double integral = sphereIntegral(tau, albedo, phase, o);
      EXPECT_NEAR(integral, expected, 1e-3 * expected) << albedo << " " << tau;
      EXPECT_LE(integral, albedo / (1.0 - albedo * o.contributionScale) * (1.0 + 1e-3));
      EXPECT_LT(integral, previous);
      previous = integral;
    }
  }
  MultipleScatteringOctaves one;
  one.octaves = 1;
  EXPECT_GT(cloudlayer::multipleScatteringSource(20.0, 0.0, 1.0, phase, o),
    1e4 * cloudlayer::multipleScatteringSource(20.0, 0.0, 1.0, phase, one));
}

// Later octaves are more isotropic: back-lit and side-lit views gain relatively more than the
// forward view.
TEST(MultipleScatteringAmbient, HigherOrdersAreMoreIsotropic)
{
  const PhaseFunction phase = PhaseFunction::henyeyGreenstein(0.85);
  const double tau = 5.0;
  const double forwardGain = cloudlayer::higherOrderScatteringSource(tau, 1.0, 1.0, phase) /
                             (phase(1.0) * std::exp(-tau) / FOUR_PI);
  const double backGain = cloudlayer::higherOrderScatteringSource(tau, -1.0, 1.0, phase) /
                          (phase(-1.0) * std::exp(-tau) / FOUR_PI);
  EXPECT_GT(backGain, 10.0 * forwardGain);
  EXPECT_EQ(cloudlayer::scaledEccentricity(phase, 0.0)(0.3), 1.0); // g 0: isotropic
}

TEST(MultipleScatteringAmbient, RejectsInvalidOctaves)
{
  const PhaseFunction phase = PhaseFunction::isotropic();
  MultipleScatteringOctaves o;
  o.octaves = 0;
  EXPECT_THROW(
    cloudlayer::multipleScatteringSource(1.0, 0.0, 1.0, phase, o), cloudlayer::InputError);
  o = {};
  o.contributionScale = o.extinctionScale + 0.1; // would grow with every octave
  EXPECT_THROW(cloudlayer::validateOctaves(o), cloudlayer::InputError);
  o = {};
  o.extinctionScale = std::nan("");
  EXPECT_THROW(cloudlayer::validateOctaves(o), cloudlayer::InputError);
  o = {};
  o.eccentricityScale = 1.5;
  EXPECT_THROW(cloudlayer::validateOctaves(o), cloudlayer::InputError);
}

TEST(MultipleScatteringAmbient, ParsesAndNamesOctaves)
{
  const MultipleScatteringOctaves d = cloudlayer::parseOctaves("octaves");
  EXPECT_EQ(d.octaves, MultipleScatteringOctaves{}.octaves);
  EXPECT_EQ(d.extinctionScale, MultipleScatteringOctaves{}.extinctionScale);
  EXPECT_EQ(d.bound, cloudlayer::OctaveBound::LightRemoved);
  const MultipleScatteringOctaves o = cloudlayer::parseOctaves("octaves:0.8:0.65:0.25:4");
  EXPECT_EQ(o.extinctionScale, 0.8);
  EXPECT_EQ(o.contributionScale, 0.65);
  EXPECT_EQ(o.eccentricityScale, 0.25);
  EXPECT_EQ(o.octaves, 4);
  EXPECT_EQ(cloudlayer::octavesName(o), "octaves:0.8:0.65:0.25:4");
  EXPECT_EQ(o.bound, cloudlayer::OctaveBound::LightRemoved);
  const MultipleScatteringOctaves fit = cloudlayer::parseOctaves("octaves_series");
  EXPECT_EQ(fit.bound, cloudlayer::OctaveBound::Series);
  EXPECT_EQ(cloudlayer::octavesName(fit), cloudlayer::octavesName(cloudlayer::seriesFitOctaves()));
  const MultipleScatteringOctaves s = cloudlayer::parseOctaves("octaves_series:1:0.9:0:16");
  EXPECT_EQ(s.bound, cloudlayer::OctaveBound::Series);
  EXPECT_EQ(cloudlayer::octavesName(s), "octaves_series:1:0.9:0:16");
  for (const char* bad : { "", "octave", "octaves:", "octaves:0.5:0.5:0.5", "octaves:0.5:0.5:0.5:8:1",
         "octaves:0.5:0.6:0.5:8", "octaves:0.5:0.5:0.5:0", "octaves:0.5:0.5:0.5:33",
         "octaves:nan:0.5:0.5:8", "octaves: 0.5:0.5:0.5:8", "octaves:0.5:0.5:0.5:8x", "octaves_serie", "octaves_series:", "octavesx" })
    EXPECT_THROW(cloudlayer::parseOctaves(bad), cloudlayer::InputError) << bad;
}

// The prepared form matches higherOrderScatteringSource, and its integral the sphere integral.
TEST(MultipleScatteringAmbient, FromPhasesMatchesTheDirectForm)
{
  const PhaseFunction phase = PhaseFunction::cloudDroplets();
  MultipleScatteringOctaves o;
  o.extinctionScale = 0.8;
  o.contributionScale = 0.65;
  o.eccentricityScale = 0.75;
  for (double mu : { -1.0, 0.1, 0.99 })
    for (double tau : { 0.0, 1.5, 12.0 })
      for (double albedo : { 0.3, 1.0 })
      {
        std::vector<double> phases;
        double c = 1.0;
        for (int i = 0; i < o.octaves; ++i, c *= o.eccentricityScale)
          phases.push_back(cloudlayer::scaledEccentricity(phase, c)(mu) / FOUR_PI);
        double integral = 0.0;
        const double h = cloudlayer::higherOrderSourceFromPhases(tau, albedo, phases, o, integral);
        EXPECT_NEAR(h, cloudlayer::higherOrderScatteringSource(tau, mu, albedo, phase, o), 1e-12 * (1 + h));
        const double iso = FOUR_PI * cloudlayer::higherOrderScatteringSource(
          tau, 0.0, albedo, PhaseFunction::isotropic(), o);
        EXPECT_NEAR(integral, iso, 1e-12);
      }
}
