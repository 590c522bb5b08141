// The cloud model: particle storage, the Gaussian density, oriented bounds, validation.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/Errors.h"

using namespace cloudlayer;

TEST(Particles, StoresThirtySixBytesEach)
{
  Particles p;
  p.reserve(1000);
  for (int i = 0; i < 1000; ++i)
  {
    p.push_back({ glm::vec3(float(i), 0.0f, 0.0f), 2.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  }
  EXPECT_EQ(p.size(), 1000u);
  EXPECT_EQ(p.bytes(), 1000u * PARTICLE_STATE_BYTES);
  EXPECT_EQ(p[7].centre.x, 7.0f);
}

TEST(ParticleDensity, OpticalDepthThroughTheCentreIsTau)
{
  // Integrate sigma along a line through the centre: tau (DESIGN.md §2), and along a line at
  // offset rho: tau * G(rho).
  const Particle p{ glm::vec3(1.0f, 2.0f, 3.0f), 10.0f, 2.5f, 1.0f, glm::vec3(1.0f) };
  for (double rho : { 0.0, 2.0, 5.0 })
  {
    const int n = 20000;
    const double range = 60.0;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
      const double t = -range + (i + 0.5) * 2.0 * range / n;
      sum += particleDensity(p, glm::dvec3(1.0 + t, 2.0 + rho, 3.0)) * (2.0 * range / n);
    }
    const double s = 5.0;
    EXPECT_NEAR(sum, 2.5 * std::exp(-rho * rho / (2 * s * s)), 1e-9) << rho;
  }
}

TEST(ParticleDensity, CloudDensityIsTheSum)
{
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 4.0f, 1.0f, 1.0f, glm::vec3(1.0f) });
  ps.push_back({ glm::vec3(3.0f, 0.0f, 0.0f), 2.0f, 3.0f, 1.0f, glm::vec3(1.0f) });
  const glm::dvec3 x(1.0, 0.5, -0.2);
  EXPECT_DOUBLE_EQ(cloudDensity(ps, x), particleDensity(ps[0], x) + particleDensity(ps[1], x));
}

TEST(OrientedBox, SignedDistance)
{
  OrientedBox box;
  box.centre = glm::dvec3(10.0, 0.0, 0.0);
  box.halfExtentsM = glm::dvec3(2.0, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(box.signedDistance({ 10.0, 0.0, 0.0 }), -0.5);
  EXPECT_DOUBLE_EQ(box.signedDistance({ 15.0, 0.0, 0.0 }), 3.0);
  EXPECT_DOUBLE_EQ(box.signedDistance({ 12.0, 1.0, 0.5 }), 0.0);
  EXPECT_NEAR(box.signedDistance({ 15.0, 5.0, 0.0 }), 5.0, 1e-12);
  EXPECT_TRUE(box.contains({ 11.0, 0.5, 0.0 }));
  EXPECT_FALSE(box.contains({ 13.0, 0.0, 0.0 }));
}

TEST(FitBounds, SheetGetsAFlatBoxAlongItsPlane)
{
  // A sheet 2 km x 1 km x 40 m, rotated 30 degrees about z: the box follows it.
  Particles ps;
  const double angle = M_PI / 6.0;
  for (int i = 0; i < 41; ++i)
  {
    for (int j = 0; j < 21; ++j)
    {
      const double a = -1000.0 + 50.0 * i;
      const double b = -500.0 + 50.0 * j;
      const double zz = ((i * 7 + j * 3) % 5) * 10.0 - 20.0;
      ps.push_back({ glm::vec3(float(a * std::cos(angle) - b * std::sin(angle)),
                       float(a * std::sin(angle) + b * std::cos(angle)), float(500.0 + zz)),
        10.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
    }
  }
  const OrientedBox box = fitBounds(ps);
  // Sorted half extents ~ (1010, 510, 30).
  glm::dvec3 h = box.halfExtentsM;
  std::sort(&h[0], &h[0] + 3);
  EXPECT_NEAR(h[2], 1010.0, 5.0);
  EXPECT_NEAR(h[1], 510.0, 5.0);
  EXPECT_NEAR(h[0], 30.0, 5.0);
  EXPECT_NEAR(box.centre.z, 500.0, 5.0);
  // Axes orthonormal and right-handed.
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(glm::length(box.axes[a]), 1.0, 1e-9);
    for (int b = a + 1; b < 3; ++b)
    {
      EXPECT_NEAR(glm::dot(box.axes[a], box.axes[b]), 0.0, 1e-9);
    }
  }
  EXPECT_NEAR(glm::dot(glm::cross(box.axes[0], box.axes[1]), box.axes[2]), 1.0, 1e-9);
  // Every particle's sphere is inside.
  for (std::size_t i = 0; i < ps.size(); ++i)
  {
    EXPECT_LE(box.signedDistance(glm::dvec3(ps.centre[i])), -ps.radiusM[i] + 1e-6);
  }
}

TEST(FitBounds, DegenerateSets)
{
  EXPECT_EQ(fitBounds(Particles{}).halfExtentsM, glm::dvec3(0.0));
  Particles one;
  one.push_back({ glm::vec3(5.0f, 6.0f, 7.0f), 3.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  const OrientedBox b1 = fitBounds(one);
  EXPECT_NEAR(b1.centre.x, 5.0, 1e-6);
  EXPECT_NEAR(b1.halfExtentsM.x, 3.0, 1e-6);
  Particles same; // many at the same position
  for (int i = 0; i < 100; ++i)
  {
    same.push_back({ glm::vec3(1.0f), 2.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  }
  const OrientedBox b2 = fitBounds(same);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_TRUE(std::isfinite(b2.halfExtentsM[a]));
    EXPECT_NEAR(b2.halfExtentsM[a], 2.0, 1e-5);
  }
}

TEST(ValidateParticles, RejectsBadValuesWithTheParticleAndField)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  struct Case
  {
    Particle p;
    const char* message;
  };
  const Case cases[] = {
    { { glm::vec3(nan, 0, 0), 1, 1, 0.9f, glm::vec3(1) }, "error: particle 1: x: expected a finite number (metres), found nan" },
    { { glm::vec3(0, 0, inf), 1, 1, 0.9f, glm::vec3(1) }, "error: particle 1: z: expected a finite number (metres), found inf" },
    { { glm::vec3(0), 0, 1, 0.9f, glm::vec3(1) }, "error: particle 1: radius: expected a finite number > 0 (metres), found 0" },
    { { glm::vec3(0), inf, 1, 0.9f, glm::vec3(1) }, "error: particle 1: radius: expected a finite number > 0 (metres), found inf" },
    { { glm::vec3(0), 1, -1, 0.9f, glm::vec3(1) }, "error: particle 1: tau: expected a finite number >= 0, found -1" },
    { { glm::vec3(0), 1, nan, 0.9f, glm::vec3(1) }, "error: particle 1: tau: expected a finite number >= 0, found nan" },
    { { glm::vec3(0), 1, 1, 1.5f, glm::vec3(1) }, "error: particle 1: albedo: expected a number in [0, 1], found 1.5" },
    { { glm::vec3(0), 1, 1, 0.9f, glm::vec3(1, nan, 1) }, "error: particle 1: colour: expected components in [0, 1], found nan" },
  };
  for (const Case& c : cases)
  {
    Particles ps;
    ps.push_back({ glm::vec3(0), 1, 1, 0.9f, glm::vec3(1) });
    ps.push_back(c.p);
    try
    {
      validateParticles(ps);
      ADD_FAILURE() << "accepted: " << c.message;
    }
    catch (const InputError& e)
    {
      EXPECT_STREQ(e.what(), c.message);
    }
  }
}
