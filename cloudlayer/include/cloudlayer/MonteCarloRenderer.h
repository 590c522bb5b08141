#pragma once
// The Monte Carlo reference (issue #4 item 3; DESIGN.md §3): a path tracer of full multiple
// scattering in the continuous density field of DESIGN.md §2 (DensityField.h), for measuring
// what the paper's two passes (forward scattering along the light, single scattering to the eye)
// leave out, above all for side- and back-lit views.
//
// The radiance it estimates, per channel c, for a sun of irradiance `sunlight` along
// l = -directionToSun (background and sky 0):
//   L(x, w) = integral T(x, x') beta_c(x') [ p(l . -w) / (4 pi) sunlight_c T_sun(x')
//             + integral p(w_i . -w) / (4 pi) L(x', -w_i) dw_i ] dt'
// (w the direction of the camera ray, p the phase function with mean 1, T transmittance,
//  beta_c = sigma abar_c the local density-weighted scattering coefficient).
//
// How:
//  - Camera rays through the pixel centres (the pixel mapping of compositeSplats and the
//    reference renderer: +x right, +y up, rows bottom to top, centres at +0.5).
//  - Free paths by delta (Woodcock) tracking against the DensityField's piecewise-constant
//    majorant (one per grid cell, walked with MajorantWalk); at a real collision the throughput
//    is multiplied by abar_c(x).
//  - The sun by next-event estimation at every collision: p(cos theta) / (4 pi) * sunlight *
//    T_sun, with T_sun estimated by ratio tracking toward the sun (unbiased; below a weight of
//    0.1 a shadow ray continues with probability 1/2 at double weight).
//  - The next direction sampled from the phase function exactly (weight 1; PhaseFunction::sample).
//  - Russian roulette after rouletteOrder collisions: continue with probability
//    min(1, max_c throughput_c) (at least 0.05) and divide by it.
//  - maxOrder caps the scattering orders: order 1 is single scattering only (the forward-model
//    ray marcher with forward scattering off computes the same integral).
// Deterministic: sample s of pixel p draws from Random::stream(seed, p * spp + s), whatever the
// thread count; samples are summed in a fixed order.
#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/DensityField.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/SplatImage.h"

namespace cloudlayer
{

struct MonteCarloSettings
{
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  /// Sunlight reaching the cloud (irradiance times colour), each component finite and >= 0.
  glm::vec3 sunlight{ 1.0f };
  /// Paths per pixel, in [1, 2^24].
  int samplesPerPixel = 16;
  /// Most scattering orders counted, in [1, 100000]; 1 = single scattering.
  int maxOrder = 1000;
  /// Collisions before Russian roulette may end a path, in [1, 100000].
  int rouletteOrder = 4;
  std::uint64_t seed = 1;
  DensityFieldSettings field;
};

/// A rendered estimate with its per-pixel standard error (sample standard deviation / sqrt(spp);
/// 0 with one sample) and counters.
struct MonteCarloImage
{
  LinearImage image;
  LinearImage standardError;
  std::uint64_t paths = 0;
  std::uint64_t collisions = 0;     ///< real scattering events
  std::uint64_t densityQueries = 0; ///< sigma evaluations (real and null collisions, shadow rays)
};

/// The field, built once for one sun direction: render from many cameras.
class MonteCarloRenderer
{
public:
  /// Throws InputError for invalid particles, a zero or non-finite sun direction, or settings
  /// out of range.
  MonteCarloRenderer(const Particles& particles,
    const glm::dvec3& directionToSun,
    const MonteCarloSettings& settings = {});

  /// Throws InputError for an invalid camera.
  MonteCarloImage render(const PinholeCamera& camera) const;

  /// The transmittance from `origin` along `direction` (unit) out of the field, estimated
  /// `samples` times both ways the renderer uses: ratio tracking (the shadow rays' estimator)
  /// and delta tracking (the fraction of free paths that escape). For tests.
  struct Transmittance
  {
    double ratioTracking = 0.0;
    double deltaTracking = 0.0;
  };
  Transmittance estimateTransmittance(const glm::dvec3& origin,
    const glm::dvec3& direction,
    int samples,
    std::uint64_t seed) const;

  const DensityField& field() const { return mField; }

private:
  MonteCarloSettings mSettings;
  glm::dvec3 mToSun{ 0.0, 0.0, 1.0 };
  DensityField mField;
};

/// MonteCarloRenderer(particles, directionToSun, settings).render(camera).image.
LinearImage renderMonteCarlo(const Particles& particles,
  const glm::dvec3& directionToSun,
  const PinholeCamera& camera,
  const MonteCarloSettings& settings = {});

} // namespace cloudlayer
