#include "cloudlayer/Random.h"

#include <cmath>

namespace cloudlayer
{

Random Random::stream(std::uint64_t seed, std::uint64_t stream)
{
  // Two rounds of mixing decorrelate neighbouring seeds and streams.
  return Random(mix(mix(seed) ^ (0xd1b54a32d192ed03ull * (stream + 1))));
}

std::uint64_t Random::mix(std::uint64_t x)
{
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t Random::below(std::uint64_t n)
{
  if (n == 0)
  {
    return 0;
  }
  // Reject the top partial block so that every residue is equally likely.
  const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
  std::uint64_t x = nextU64();
  while (x >= limit)
  {
    x = nextU64();
  }
  return x % n;
}

double Random::normal()
{
  // Sum of 4 uniforms: mean 2, variance 4/12; sqrt(3) rescales to variance 1. One draw per
  // statement: the operands of + are evaluated in an unspecified order.
  double sum = uniform();
  sum += uniform();
  sum += uniform();
  sum += uniform();
  return (sum - 2.0) * 1.7320508075688772;
}

void Random::unitBall(double& x, double& y, double& z)
{
  for (;;)
  {
    x = 2.0 * uniform() - 1.0;
    y = 2.0 * uniform() - 1.0;
    z = 2.0 * uniform() - 1.0;
    if (x * x + y * y + z * z <= 1.0)
    {
      return;
    }
  }
}

void Random::unitCircle(double& c, double& s)
{
  for (;;)
  {
    const double x = 2.0 * uniform() - 1.0;
    const double y = 2.0 * uniform() - 1.0;
    const double r2 = x * x + y * y;
    if (r2 > 1e-6 && r2 <= 1.0)
    {
      const double r = std::sqrt(r2);
      c = x / r;
      s = y / r;
      return;
    }
  }
}

} // namespace cloudlayer
