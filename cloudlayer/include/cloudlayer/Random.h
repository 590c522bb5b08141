#pragma once
// A small deterministic pseudo-random generator (SplitMix64, S. Vigna 2015) with its own uniform
// and normal transforms. std:: distributions give different numbers on different standard
// libraries; this gives the same bits on every platform, because it uses only integer
// arithmetic and IEEE-754 +, -, *, / and sqrt (all correctly rounded), never exp, log or sin.
// Used by the cloud builders (CloudBuilder.h) so that a seed names one cloud everywhere.
#include <cstdint>

namespace cloudlayer
{

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : mState(seed)
  {
  }

  /// A generator for an independent stream `stream` of `seed` (e.g. one for a cloud's shape,
  /// one for its particles), so that drawing more numbers from one stream leaves the others as
  /// they were.
  static Random stream(std::uint64_t seed, std::uint64_t stream);

  /// The SplitMix64 finaliser: a bijective mix of 64 bits.
  static std::uint64_t mix(std::uint64_t x);

  /// The next 64 random bits. For seed 0 the first three are 0xe220a8397b1dcdaf,
  /// 0x6e789e6aa1b965f4, 0x06c45d188009454f (the reference sequence).
  std::uint64_t nextU64()
  {
    mState += 0x9e3779b97f4a7c15ull;
    return mix(mState);
  }

  /// Uniform in [0, 1): the top 53 bits as a double (every value a multiple of 2^-53).
  double uniform() { return double(nextU64() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n), unbiased (rejection); 0 when n is 0.
  std::uint64_t below(std::uint64_t n);

  /// Approximately standard normal: the Irwin-Hall sum of four uniforms, scaled to mean 0 and
  /// variance 1. Bounded to [-2 sqrt 3, 2 sqrt 3] (about +-3.46), which suits shape jitter
  /// better than a true normal's rare outliers, and needs no log or cos.
  double normal();

  /// A point uniform in the unit ball (rejection from the cube).
  void unitBall(double& x, double& y, double& z);

  /// A point uniform on the unit circle, as (cos, sin) of a uniform angle (rejection from the
  /// square, then normalised: no trigonometric functions).
  void unitCircle(double& c, double& s);

private:
  std::uint64_t mState;
};

} // namespace cloudlayer
