// The splat footprint: exact opacity, quad half-size, the opacity integrated over the plane.
#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/Splat.h"

using namespace cloudlayer;

namespace
{
// Ein(x) = integral_0^x (1 - e^-y)/y dy by composite Simpson on a log-spaced grid (reference).
double einReference(double x)
{
  if (x <= 0.0)
  {
    return 0.0;
  }
  // Substitute y = x e^-t, t in [0, 60]: dy/y = -dt, integrand (1 - exp(-x e^-t)).
  const int n = 20000;
  const double tMax = 60.0;
  const double h = tMax / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i)
  {
    const double t = i * h;
    const double f = -std::expm1(-x * std::exp(-t));
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}
} // namespace

TEST(Splat, AlphaIsTheExactColumnOpacity)
{
  // At the centre alpha = 1 - exp(-tau); the paper's 1 - exp(-tau) * G understates the rims:
  // at tau 5 and G 0.1 the exact value is 0.39 (DESIGN.md §2).
  EXPECT_NEAR(splatAlpha(5.0, 0.0, 1.0), 1.0 - std::exp(-5.0), 1e-15);
  const double rhoForG01 = std::sqrt(-2.0 * std::log(0.1));
  EXPECT_NEAR(splatAlpha(5.0, rhoForG01, 1.0), 1.0 - std::exp(-0.5), 1e-12);
  EXPECT_NEAR(splatAlpha(5.0, rhoForG01, 1.0), 0.393, 1e-3);
  // Thin and thick particles stay finite and in [0, 1].
  EXPECT_NEAR(splatAlpha(1e-12, 0.0, 1.0), 1e-12, 1e-24);
  EXPECT_EQ(splatAlpha(1e30, 0.0, 1.0), 1.0);
  EXPECT_EQ(splatAlpha(0.0, 0.0, 1.0), 0.0);
}

TEST(Splat, HalfSizeReachesTheEdgeOpacity)
{
  for (double tau : { 0.01, 0.5, 1.0, 5.0, 50.0, 1e6 })
  {
    const double h = splatHalfSize(1.0, tau);
    EXPECT_GE(h, 1.0) << tau;
    if (1.0 - std::exp(-tau) > SPLAT_EDGE_ALPHA)
    {
      EXPECT_NEAR(splatAlpha(tau, h, 1.0), SPLAT_EDGE_ALPHA, 1e-9) << tau;
    }
  }
  // DESIGN.md §2: about 4 s for tau 5.
  EXPECT_NEAR(splatHalfSize(1.0, 5.0), 3.95, 0.05);
  // Scales with sigma.
  EXPECT_NEAR(splatHalfSize(20.0, 5.0), 20.0 * splatHalfSize(1.0, 5.0), 1e-9);
  // tau 0: no opacity anywhere; one sigma.
  EXPECT_EQ(splatHalfSize(2.0, 0.0), 2.0);
}

TEST(Splat, EntireExponentialIntegralMatchesQuadrature)
{
  // Reference by Simpson quadrature (rel. error < 1e-9 for these x); the series/continued
  // fraction switch at x = 2 must be seamless.
  for (double x : { 1e-10, 1e-3, 0.1, 1.0, 1.999999, 2.0, 2.000001, 5.0, 20.0, 100.0, 1e4 })
  {
    const double expected = einReference(x);
    EXPECT_NEAR(entireExponentialIntegral(x), expected, 1e-9 * std::max(1.0, expected)) << x;
  }
  EXPECT_EQ(entireExponentialIntegral(0.0), 0.0);
  EXPECT_EQ(entireExponentialIntegral(-1.0), 0.0);
  EXPECT_TRUE(std::isfinite(entireExponentialIntegral(1e300)));
}

TEST(Splat, OpacityAreaMatchesTwoDimensionalIntegral)
{
  // integral over the plane of alpha(rho) dA, by the midpoint rule in rho to 12 sigma.
  for (double tau : { 0.05, 1.0, 5.0, 40.0 })
  {
    const double sigma = 3.0;
    const int n = 200000;
    const double rhoMax = 12.0 * sigma;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
    {
      const double rho = (i + 0.5) * rhoMax / n;
      sum += splatAlpha(tau, rho, sigma) * 2.0 * M_PI * rho * (rhoMax / n);
    }
    EXPECT_NEAR(splatOpacityArea(tau, sigma), sum, 1e-6 * sum) << tau;
  }
}
