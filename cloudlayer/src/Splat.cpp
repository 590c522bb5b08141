#include "cloudlayer/Splat.h"

#include <algorithm>
#include <limits>

namespace cloudlayer
{

double splatHalfSize(double sigma, double tau)
{
  // alpha(rho) = 1 - exp(-tau G) = a  <=>  G = -ln(1 - a) / tau.
  const double gEdge = -std::log1p(-SPLAT_EDGE_ALPHA) / std::max(tau, 1e-300);
  if (!(gEdge < 1.0))
  {
    return sigma; // so thin that no offset reaches the edge opacity: one sigma is plenty
  }
  return std::max(sigma, sigma * std::sqrt(-2.0 * std::log(gEdge)));
}

double entireExponentialIntegral(double x)
{
  if (!(x > 0.0))
  {
    return 0.0;
  }
  if (x < 2.0)
  {
    // Ein(x) = sum_{k>=1} (-1)^(k+1) x^k / (k k!); terms fall fast for x < 2.
    double term = x; // (-1)^(k+1) x^k / k!
    double sum = 0.0;
    for (int k = 1; k < 60; ++k)
    {
      sum += term / k;
      term *= -x / (k + 1);
      if (std::abs(term) < 1e-18 * std::abs(sum))
      {
        break;
      }
    }
    return sum;
  }
  // Ein(x) = ln x + gamma_E + E1(x); E1 by its continued fraction (modified Lentz).
  constexpr double EULER_GAMMA = 0.57721566490153286061;
  double e1 = 0.0;
  if (x < 700.0)
  {
    double b = x + 1.0;
    double c = 1.0 / std::numeric_limits<double>::min();
    double d = 1.0 / b;
    double h = d;
    for (int i = 1; i < 200; ++i)
    {
      const double a = -double(i) * double(i);
      b += 2.0;
      d = 1.0 / (a * d + b);
      c = b + a / c;
      const double delta = c * d;
      h *= delta;
      if (std::abs(delta - 1.0) < 1e-16)
      {
        break;
      }
    }
    e1 = h * std::exp(-x);
  }
  return std::log(x) + EULER_GAMMA + e1;
}

} // namespace cloudlayer
