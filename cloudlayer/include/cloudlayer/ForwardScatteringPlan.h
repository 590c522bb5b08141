#pragma once
// The decisions of pass 1 (DESIGN.md §2) that do not depend on the light the raster holds: the
// light frame, the orthographic raster fitted to the cloud, the order (upstream first), each
// particle's footprint in raster pixels with its Gaussian weights, and the terms of its write.
//
// Shared by the CPU path (computeForwardScattering, a float raster in memory) and the GPU
// read-back path (integration's GpuForwardScattering, the paper's way: the raster is a GL
// framebuffer), so that both compute the same I_k for the same inputs and differ only in where
// the raster lives and in what precision it blends.
//
// The per-particle step, for a particle k in plan.result.order:
//   weightSum = footprintWeights(plan.footprints[k], weights)         (no pixel read yet)
//   sub       = isSubPixel(weightSum)
//   read      sub: the pixel (cx, cy); else sum of G * pixel over [x0, x1] x [y0, y1] (row by row)
//   I_k       = incidentLight(sum, weightSum, centrePixel, sub, plan.ceiling)
//   terms     = forwardSplatTerms(plan, particles, k, I_k, sub)
//   write     sub:     dst = terms.source + (1 - terms.alpha) dst                 at (cx, cy)
//             bounded: a = columnOpacity(terms.tau G); dst = terms.source a + (1 - a) dst
//             paper:   a = terms.paperOpacity G;      dst = min(terms.source G + (1 - a) dst, limit)
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/ForwardScattering.h"

namespace cloudlayer
{

/// One particle's footprint in the light raster.
struct LightFootprint
{
  double x = 0.0;           ///< centre in raster pixels (pixel centres at integer + 0.5)
  double y = 0.0;
  int cx = 0;               ///< the pixel under the centre, clamped to the raster
  int cy = 0;
  int x0 = 0;               ///< the pixels the quad covers, inclusive, clamped to the raster
  int x1 = 0;
  int y0 = 0;
  int y1 = 0;
  double reachPx = 0.0;     ///< the quad's half-size (splatHalfSize) in pixels
  float invTwoSigma2 = 0.0f; ///< pixel^2 / (2 sigma^2): G = exp(-dx^2 this) exp(-dy^2 this), dx in pixels

  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

struct ForwardScatteringPlan
{
  /// frame, raster origin and pixel size, order, raster size, f_gamma; `incident` holds the
  /// sunlight for every particle (what a particle keeps when there is nothing in front of it).
  ForwardScatteringResult result;
  std::vector<LightFootprint> footprints; ///< per particle, in the input order
  glm::vec3 clear{ 1.0f };       ///< the raster's initial value: the sunlight
  glm::vec3 ceiling{ 1.0f };     ///< the most a pixel may hold: the sunlight, or PAPER_MODE_LIMIT
  float fGamma = 0.0f;           ///< f_gamma, 0 without forward scattering (bounded mode)
  float paperGain = 0.0f;        ///< p(0) gamma / (4 pi), 0 without forward scattering (paper mode)
  bool paper = false;
  double pixelArea = 0.0;        ///< m^2
};

/// Validates the inputs (as computeForwardScattering) and makes every decision of pass 1 that
/// does not depend on the light in the raster. Deterministic. Throws InputError as
/// computeForwardScattering.
ForwardScatteringPlan planForwardScattering(
  const Particles& particles, const glm::dvec3& directionToSun, const ForwardScatteringSettings& settings);

/// The Gaussian weights G of the footprint's pixels, row by row from (x0, y0) (`weights` resized
/// to width * height), and their sum (in double). A footprint whose half-size is under half a
/// pixel gets no weights and the sum 0. `scratch` is reused storage.
double footprintWeights(const LightFootprint& footprint, std::vector<float>& weights,
  std::vector<float>& scratch);

/// A particle whose weights sum to (almost) nothing is smaller than a pixel: it reads and writes
/// the one pixel under its centre.
inline bool isSubPixel(double weightSum)
{
  return !(weightSum > 1e-12);
}

/// I_k from what was read: the weighted mean `weightedSum / weightSum`, or the centre pixel for
/// a sub-pixel particle; clamped to [0, ceiling] so that rounding in the mean never makes light.
glm::vec3 incidentLight(const glm::dvec3& weightedSum, double weightSum, const glm::vec3& centrePixel,
  bool subPixel, const glm::vec3& ceiling);

/// The terms of one particle's write (see the header comment for how each is used).
struct ForwardSplatTerms
{
  /// Bounded: a_k colour_k f_gamma I_k (times alpha(rho) per pixel). Paper: a_k colour_k tau_k
  /// p(0) gamma / (4 pi) I_k (times G(rho) per pixel), clamped at PAPER_MODE_LIMIT (so that a
  /// huge tau cannot make it inf, nor inf * G = NaN). Sub-pixel: the pixel's source colour.
  glm::vec3 source{ 0.0f };
  float tau = 0.0f;          ///< bounded: alpha(rho) = columnOpacity(tau G(rho))
  float paperOpacity = 0.0f; ///< paper: alpha(rho) = paperOpacity G(rho), 1 - exp(-tau)
  float alpha = 0.0f;        ///< sub-pixel: the pixel's opacity (the footprint's, spread over it)
};

/// The write terms of particle `k` lit by `incident`.
ForwardSplatTerms forwardSplatTerms(const ForwardScatteringPlan& plan, const Particles& particles,
  std::uint32_t k, const glm::vec3& incident, bool subPixel);

/// 1 - exp(-x) for x >= 0 in float: a series where 1 - exp(-x) would cancel (x < 0.01), else
/// expf; relative error below 1e-5. The bounded write's per-pixel opacity.
inline float columnOpacity(float x)
{
  if (x < 1e-2f)
  {
    return x * (1.0f - x * (0.5f - x * (1.0f / 6.0f)));
  }
  return 1.0f - std::exp(-x);
}

} // namespace cloudlayer
