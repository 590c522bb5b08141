// Pass 2 (single scattering to the eye) on the CPU.
#include <algorithm>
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

// ---- Higher scattering orders (multipleScattering) ----

namespace
{
// Source toward the eye for one grey particle (colour 1) under sunlight 1, incident I, albedo w,
// sun at the zenith, eye along (sin t, 0, cos t).
double shaded(double incident, float albedo, double cosTheta, const EyeScatteringSettings& s)
{
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 10.0f, 2.0f, albedo, glm::vec3(1.0f) });
  const std::vector<glm::vec3> in{ glm::vec3(float(incident)) };
  // Sunlight travels along -z; cos(theta) = dot(travel, toEye) = -toEye.z.
  const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  return computeEyeScatteringForDirection(ps, in, { 0, 0, 1 }, { sinTheta, 0, -cosTheta }, s)[0].x;
}

EyeScatteringSettings withOctaves(MultipleScatteringOctaves o = {})
{
  EyeScatteringSettings s;
  s.multipleScattering = o;
  return s;
}
} // namespace

// Off (the default), the colour is the two passes' single-scattering term exactly; one octave is
// the same (octave 0 is what the passes already have).
TEST(EyeScattering, OctavesAddNothingWhenDisabled)
{
  const EyeScatteringSettings off;
  EXPECT_FALSE(off.multipleScattering.has_value());
  MultipleScatteringOctaves one;
  one.octaves = 1;
  for (double mu : { -1.0, 0.0, 0.8 })
    for (double incident : { 0.0, 0.1, 0.9 })
    {
      const double bare = shaded(incident, 0.9f, mu, off);
      EXPECT_FLOAT_EQ(float(bare), float(0.9 * off.phase(mu) / (4.0 * M_PI) * incident));
      EXPECT_EQ(shaded(incident, 0.9f, mu, withOctaves(one)), bare);
    }
}

// Albedo 0 scatters nothing, whatever the octaves; a zero sunlight channel gets none.
TEST(EyeScattering, OctavesAreZeroAtAlbedoZero)
{
  for (double incident : { 0.0, 0.3, 1.0 })
    EXPECT_EQ(shaded(incident, 0.0f, 0.2, withOctaves()), 0.0);
  Particles ps = oneParticle();
  EyeScatteringSettings s = withOctaves();
  s.sunlight = glm::vec3(1.0f, 0.0f, 1.0f);
  const std::vector<glm::vec3> in{ glm::vec3(0.2f, 0.0f, 0.2f) };
  const auto c = computeEyeScatteringForDirection(ps, in, { 0, 0, 1 }, { 1, 0, 0 }, s);
  EXPECT_EQ(c[0].y, 0.0f);
  EXPECT_GT(c[0].x, 0.0f);
}

// The bound: integrated over all directions, single plus higher orders scatter at most
// albedo * I_0 (a particle lit by the unattenuated sun), and the higher orders add at most
// albedo * (I_0 - I_k), the light removed on the way in. Midpoint rule in cos(theta), 4000
// nodes (the droplet forward peak is resolved to 1e-4, MultipleScatteringAmbientTest); the
// 2e-3 slack covers it and float rounding. Deep inside (I_k small) the octaves give far more
// light than single scattering (at I_k = 0, an infinite depth, both give none).
TEST(EyeScattering, OctavesAreBoundedByTheLightRemoved)
{
  MultipleScatteringOctaves half; // a = b = c = 0.5
  half.extinctionScale = 0.5;
  half.contributionScale = 0.5;
  half.eccentricityScale = 0.5;
  half.bound = OctaveBound::LightRemoved;
  MultipleScatteringOctaves strong = half; // b = a = 1: every octave as strong as octave 0
  strong.extinctionScale = 1.0;
  strong.contributionScale = 1.0;
  strong.octaves = 16;
  for (const MultipleScatteringOctaves& o : { half, strong, MultipleScatteringOctaves{} })
    for (float albedo : { 0.5f, 0.9f, 1.0f })
      for (double incident : { 1.0, 0.9, 0.5, 0.1, 1e-3, 0.0 })
      {
        const EyeScatteringSettings s = withOctaves(o);
        const EyeScatteringSettings off;
        const int n = 4000;
        double total = 0.0;
        double single = 0.0;
        for (int i = 0; i < n; ++i)
        {
          const double mu = -1.0 + (i + 0.5) * 2.0 / n;
          total += shaded(incident, albedo, mu, s);
          single += shaded(incident, albedo, mu, off);
        }
        total *= 2.0 / n * 2.0 * M_PI;
        single *= 2.0 / n * 2.0 * M_PI;
        EXPECT_LE(total, albedo * (1.0 + 2e-3)) << albedo << " " << incident;
        EXPECT_LE(total - single, albedo * (1.0 - incident) + 2e-3) << albedo << " " << incident;
        EXPECT_GE(total, single * (1.0 - 1e-6));
        if (incident == 1e-3 && o.extinctionScale == 0.5) // tau 6.9: octave 1 alone is 16 b I_k
        {
          EXPECT_GT(total, 5.0 * single);
        }
        if (incident == 1.0)
        {
          EXPECT_NEAR(total, single, 1e-6); // nothing removed: nothing to add
        }
      }
}

// OctaveBound::Series keeps only the series' bound: albedo / (1 - albedo b) I_0 in all, and
// adds light at the lit edge (I_k = I_0) where LightRemoved adds none.
TEST(EyeScattering, SeriesBoundIsTheGeometricSeries)
{
  const MultipleScatteringOctaves o = seriesFitOctaves();
  EXPECT_EQ(o.bound, OctaveBound::Series);
  const EyeScatteringSettings s = withOctaves(o);
  for (float albedo : { 0.5f, 1.0f })
    for (double incident : { 1.0, 0.3, 0.0 })
    {
      const int n = 4000;
      double total = 0.0;
      for (int i = 0; i < n; ++i)
        total += shaded(incident, albedo, -1.0 + (i + 0.5) * 2.0 / n, s);
      total *= 2.0 / n * 2.0 * M_PI;
      EXPECT_LE(total, albedo / (1.0 - albedo * o.contributionScale) * (1.0 + 2e-3));
      if (incident == 1.0)
      {
        EXPECT_GT(total, albedo * (1.0 + 0.5 * albedo * o.contributionScale));
      }
    }
}

// More albedo, more light, in every direction and depth.
TEST(EyeScattering, OctavesAreMonotoneInAlbedo)
{
  for (const EyeScatteringSettings& s : { withOctaves(), withOctaves(seriesFitOctaves()) })
  for (double incident : { 0.9, 0.3, 0.01, 0.0 })
    for (double mu : { -1.0, 0.0, 0.95 })
    {
      double previous = -1.0;
      for (float albedo : { 0.0f, 0.2f, 0.5f, 0.8f, 0.95f, 1.0f })
      {
        const double v = shaded(incident, albedo, mu, s);
        EXPECT_GE(v, previous) << incident << " " << mu << " " << albedo;
        previous = v;
      }
    }
}

TEST(EyeScattering, OctavesRejectBadSettings)
{
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> one{ glm::vec3(0.5f) };
  EyeScatteringSettings s = withOctaves();
  s.multipleScattering->extinctionScale = 0.5; // below contributionScale 1
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 1 }, { 1, 0, 0 }, s), InputError);
  s = withOctaves();
  s.sunlight = glm::vec3(1.0f, NAN, 1.0f);
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 1 }, { 1, 0, 0 }, s), InputError);
  s.sunlight = glm::vec3(-1.0f);
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 1 }, { 1, 0, 0 }, s), InputError);
}

// ---- Sky ambient (ambientRadiance) ----

namespace
{
EyeScatteringSettings withAmbient(glm::vec3 radiance)
{
  EyeScatteringSettings s;
  s.ambientRadiance = radiance;
  return s;
}
} // namespace

// Off (zero, the default) it adds nothing: the colour is the single-scattering term exactly.
TEST(EyeScattering, AmbientAddsNothingWhenOff)
{
  const EyeScatteringSettings off;
  EXPECT_EQ(off.ambientRadiance, glm::vec3(0.0f));
  for (double mu : { -1.0, 0.0, 0.8 })
    for (double incident : { 0.0, 0.1, 0.9 })
      EXPECT_FLOAT_EQ(float(shaded(incident, 0.9f, mu, off)),
        float(0.9 * off.phase(mu) / (4.0 * M_PI) * incident));
}

// The ambient is a (1 - T) L exactly on top of single scattering (T = I / sunlight), so it is
// bounded by a * L (no light created beyond the sky's radiance), zero at albedo 0 and zero for a
// particle the sun reaches unattenuated. Tolerance: float rounding (4 ulp, EXPECT_FLOAT_EQ).
TEST(EyeScattering, AmbientIsAlbedoTimesShadowTimesSky)
{
  const float sky = 0.3f;
  const EyeScatteringSettings off;
  const EyeScatteringSettings on = withAmbient(glm::vec3(sky));
  for (float albedo : { 0.0f, 0.5f, 1.0f })
    for (double incident : { 0.0, 0.25, 1.0 })
    {
      const double extra = shaded(incident, albedo, 0.3, on) - shaded(incident, albedo, 0.3, off);
      EXPECT_NEAR(extra, albedo * (1.0 - incident) * sky, 1e-6);
      EXPECT_LE(extra, albedo * sky + 1e-6);
      if (albedo == 0.0f)
      {
        EXPECT_EQ(shaded(incident, albedo, 0.3, on), 0.0);
      }
    }
  // Independent of the view direction (isotropic sky, normalised phase).
  EXPECT_FLOAT_EQ(float(shaded(0.2, 0.9f, -1.0, on) - shaded(0.2, 0.9f, -1.0, off)),
    float(shaded(0.2, 0.9f, 0.9, on) - shaded(0.2, 0.9f, 0.9, off)));
}

// Per channel, times the particle's colour; a zero sunlight channel counts as fully shadowed.
TEST(EyeScattering, AmbientIsPerChannel)
{
  const Particles ps = oneParticle(2.0f, 0.8f); // colour (1, 0.5, 0.25)
  EyeScatteringSettings s = withAmbient(glm::vec3(0.2f, 0.4f, 0.8f));
  s.sunlight = glm::vec3(1.0f, 0.0f, 1.0f);
  const std::vector<glm::vec3> in{ glm::vec3(1.0f, 0.0f, 0.5f) };
  EyeScatteringSettings bare = s;
  bare.ambientRadiance = glm::vec3(0.0f);
  const auto c = computeEyeScatteringForDirection(ps, in, { 0, 0, 1 }, { 1, 0, 0 }, s);
  const auto b = computeEyeScatteringForDirection(ps, in, { 0, 0, 1 }, { 1, 0, 0 }, bare);
  EXPECT_NEAR(c[0].x - b[0].x, 0.0, 1e-7);                         // T = 1
  EXPECT_NEAR(c[0].y - b[0].y, 0.8 * 0.5 * 1.0 * 0.4, 1e-6);       // T = 0 (no sunlight)
  EXPECT_NEAR(c[0].z - b[0].z, 0.8 * 0.25 * 0.5 * 0.8, 1e-6);      // T = 0.5
}

TEST(EyeScattering, AmbientRejectsBadRadiance)
{
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> one{ glm::vec3(0.5f) };
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 1 }, { 1, 0, 0 },
                 withAmbient(glm::vec3(0.1f, -0.1f, 0.1f))),
    InputError);
  EXPECT_THROW(computeEyeScatteringForDirection(ps, one, { 0, 0, 1 }, { 1, 0, 0 },
                 withAmbient(glm::vec3(INFINITY))),
    InputError);
}

// Aerial perspective on the splats (airTransmittance, airLight): S' = T S + L per particle.
TEST(EyeScattering, AirAtZeroDistanceChangesNothing)
{
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> incident{ glm::vec3(0.7f) };
  EyeScatteringSettings s;
  const auto plain = computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, { 1, 0, 0 }, s);
  s.airTransmittance = glm::vec3(1.0f); // what aerialPerspective gives at 0 m (AerialPerspectiveTest)
  s.airLight = glm::vec3(0.0f);
  EXPECT_EQ(computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, { 1, 0, 0 }, s)[0], plain[0]);
}

// Composited back to front with premultiplied alpha, E = S a + (1 - a) E, splats whose colours
// went through the air give exactly what the air does to the composited cloud: T C + A L, C the
// cloud's composite and A its opacity. Over a sky seen through the same air (B = T B_far + L)
// that is the cloud and what lies behind it seen through the air: no light is added beyond L,
// and as T goes to 0 an opaque cloud becomes the air light. Tolerance: float rounding.
TEST(EyeScattering, AirIsExactForPremultipliedCompositing)
{
  Particles ps;
  const float alphas[4] = { 0.3f, 0.8f, 0.05f, 0.6f };
  for (int k = 0; k < 4; ++k)
    ps.push_back({ glm::vec3(float(k), 0.0f, 0.0f), 10.0f, 1.0f, 0.9f, glm::vec3(1.0f, 0.8f, 0.6f) });
  const std::vector<glm::vec3> incident(4, glm::vec3(0.9f, 0.6f, 0.3f));
  EyeScatteringSettings s;
  const glm::dvec3 toEye(1, 0, 0);
  const auto plain = computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, toEye, s);
  const glm::vec3 t(0.7f, 0.5f, 0.3f);
  const glm::vec3 l(0.02f, 0.03f, 0.05f);
  s.airTransmittance = t;
  s.airLight = l;
  const auto hazed = computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, toEye, s);
  const glm::dvec3 farSky(0.04, 0.06, 0.1);
  const glm::dvec3 sky = glm::dvec3(t) * farSky + glm::dvec3(l); // the sky behind, from the eye
  glm::dvec3 c(0.0);           // the cloud alone (premultiplied), then over the sky
  glm::dvec3 e = sky;          // hazed splats over the sky as seen from the eye
  double transparency = 1.0;
  for (int k = 0; k < 4; ++k)  // back to front
  {
    const double a = alphas[k];
    c = glm::dvec3(plain[std::size_t(k)]) * a + (1.0 - a) * c;
    e = glm::dvec3(hazed[std::size_t(k)]) * a + (1.0 - a) * e;
    transparency *= 1.0 - a;
  }
  // The truth: the cloud over the far sky, all of it seen through the air.
  const glm::dvec3 truth = glm::dvec3(t) * (c + transparency * farSky) + glm::dvec3(l);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_NEAR(e[ch], truth[ch], 1e-6) << ch;
    EXPECT_NEAR(hazed[0][ch], t[ch] * plain[0][ch] + l[ch], 1e-7) << ch;
  }
  // No transmittance left: every splat is the air light.
  s.airTransmittance = glm::vec3(0.0f);
  for (const glm::vec3& v : computeEyeScatteringForDirection(ps, incident, { 0, 0, 1 }, toEye, s))
    EXPECT_EQ(v, l);
}

TEST(EyeScattering, AirRejectsBadValues)
{
  const Particles ps = oneParticle();
  const std::vector<glm::vec3> incident{ glm::vec3(1.0f) };
  EyeScatteringSettings s;
  s.airTransmittance = glm::vec3(1.0f, 1.5f, 1.0f);
  EXPECT_THROW(computeEyeScattering(ps, incident, { 0, 0, 1 }, { 5, 0, 0 }, s), InputError);
  s.airTransmittance = glm::vec3(1.0f, std::nanf(""), 1.0f);
  EXPECT_THROW(computeEyeScattering(ps, incident, { 0, 0, 1 }, { 5, 0, 0 }, s), InputError);
  s.airTransmittance = glm::vec3(1.0f);
  s.airLight = glm::vec3(-0.1f, 0.0f, 0.0f);
  EXPECT_THROW(computeEyeScattering(ps, incident, { 0, 0, 1 }, { 5, 0, 0 }, s), InputError);
  s.airLight = glm::vec3(INFINITY, 0.0f, 0.0f);
  EXPECT_THROW(computeEyeScattering(ps, incident, { 0, 0, 1 }, { 5, 0, 0 }, s), InputError);
}
