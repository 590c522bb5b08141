#pragma once
// Bit-for-bit comparison of particle sets, for determinism and file round-trip tests.
#include <cstring>
#include <vector>

#include "cloudlayer/Cloud.h"

namespace particle_comparison
{

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

inline bool identical(const cloudlayer::Particles& a, const cloudlayer::Particles& b)
{
  return sameBytes(a.centre, b.centre) && sameBytes(a.radiusM, b.radiusM) &&
    sameBytes(a.tau, b.tau) && sameBytes(a.albedo, b.albedo) && sameBytes(a.colour, b.colour);
}

} // namespace particle_comparison
