#pragma once
// What the GL splat renderer draws (pass 2, DESIGN.md §2): one camera-facing quad per particle,
// in back-to-front order. Each instance carries the particle's centre, the quad's half-size
// (splatHalfSize: the exact opacity falls below 1/512 at its edge), the Gaussian's sigma and tau
// for the per-pixel opacity alpha(rho) = 1 - exp(-tau exp(-rho^2 / (2 s^2))), and the eye-pass
// colour S_k (computeEyeScattering). The fragment shader draws premultiplied S_k alpha(rho) with
// blending ONE, ONE_MINUS_SRC_ALPHA, which is compositeSplats' E = S alpha + (1 - alpha) E.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"

namespace cloudlayer
{

/// One quad, laid out as the GL vertex buffer holds it (36 bytes, no padding).
struct SplatInstance
{
  glm::vec3 centre{ 0.0f }; ///< metres, world frame (cloud frame + origin)
  float halfSizeM = 0.0f;   ///< half the quad's side (metres)
  float sigmaM = 0.0f;      ///< s_k = r_k * SIGMA_PER_RADIUS (metres)
  float tau = 0.0f;         ///< optical depth through the centre
  glm::vec3 colour{ 0.0f }; ///< S_k, linear radiance for a sun of irradiance 1
};
static_assert(sizeof(SplatInstance) == 36, "SplatInstance is uploaded as is");

/// The instance of particle `k` of `particles` with colour `colour`, its centre moved by
/// `originM` (the cloud frame's origin in the world frame, metres).
SplatInstance makeSplatInstance(
  const Particles& particles, std::size_t k, const glm::vec3& colour, const glm::dvec3& originM);

/// Appends the instances of `particles` taken in `order` (indices into `particles`, each < size)
/// with `colours` (one per particle, in particle order) to `out`. Throws InputError for mismatched
/// sizes or an index out of range; particles are not validated here (the caller validated them
/// when they were added).
void appendSplatInstances(const Particles& particles, std::span<const glm::vec3> colours,
  std::span<const std::uint32_t> order, const glm::dvec3& originM,
  std::vector<SplatInstance>& out);

} // namespace cloudlayer
