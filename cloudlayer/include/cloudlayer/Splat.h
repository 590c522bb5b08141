#pragma once
// The footprint of one particle seen along a direction (DESIGN.md §2): the exact column opacity
// of its Gaussian, the half-size of the quad that draws it, and the opacity integrated over the
// footprint for particles smaller than a pixel. Shared by the CPU light raster and the GL splats.
#include <cmath>

namespace cloudlayer
{

/// Opacity below which a splat's edge is invisible in 8 bits: the quad reaches it.
inline constexpr double SPLAT_EDGE_ALPHA = 1.0 / 512.0;

/// The Gaussian profile G(rho) = exp(-rho^2 / (2 s^2)) at distance rho from the centre (s > 0).
inline double splatProfile(double rho, double sigma)
{
  return std::exp(-(rho * rho) / (2.0 * sigma * sigma));
}

/// The exact column opacity at screen offset rho: alpha = 1 - exp(-tau * G(rho)).
/// -expm1 keeps it accurate for tiny tau; tau huge gives 1, never NaN.
inline double splatAlpha(double tau, double rho, double sigma)
{
  return -std::expm1(-tau * splatProfile(rho, sigma));
}

/// Half-size of the quad at whose edge alpha falls to SPLAT_EDGE_ALPHA:
/// s * sqrt(2 ln(tau / ln(1/(1 - 1/512)))) ~ s * sqrt(2 ln(512 tau)); at least s.
double splatHalfSize(double sigma, double tau);

/// Ein(x) = integral from 0 to x of (1 - e^-y) / y dy, the entire exponential integral
/// (x >= 0; Ein(x) = x - x^2/4 + ... for small x, ln x + 0.5772... + E1(x) for large x).
double entireExponentialIntegral(double x);

/// The opacity of a particle integrated over the plane, in units of area:
/// integral of (1 - exp(-tau G(rho))) dA = 2 pi s^2 Ein(tau). A particle smaller than a pixel
/// of area A covers on average min(1, this / A) of it.
inline double splatOpacityArea(double tau, double sigma)
{
  return 2.0 * M_PI * sigma * sigma * entireExponentialIntegral(tau);
}

} // namespace cloudlayer
