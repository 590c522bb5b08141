#pragma once
// Pass 1 of Harris & Lastra (2001, §2.1; DESIGN.md §2): multiple forward scattering, the
// shading preprocess run per sun direction, on the CPU in float.
//
// An orthographic light-space raster is fitted to the cloud; particles are ordered along the
// direction sunlight travels, upstream first. Each particle reads the average light over its
// footprint (weighted by its Gaussian profile): that is I_k, stored per particle times the
// sunlight colour. It is then splatted into the raster with the bounded recurrence
//
//   dst = a_k * colour_k * f_gamma * I_k * alpha(rho) + (1 - alpha(rho)) * dst,
//   alpha(rho) = 1 - exp(-tau_k * G(rho)),
//
// which equals I_{k+1} = T_k I_k + g_k, g_k = a_k (1 - T_k) f_gamma I_k at the centre. With
// f_gamma <= 1 and a_k <= 1 no pixel can exceed the sunlight or go negative, whatever the phase
// function or tau. `ScatteringMode::Paper` selects the paper's linear form instead
// (source a_k tau_k p(0) gamma / (4 pi) I_k G(rho), opacity (1 - exp(-tau_k)) G(rho)), which
// grows without bound for forward-peaked phase functions; its raster is clamped at
// PAPER_MODE_LIMIT so that it stays finite.
//
// The decisions (frame, raster fit, order, footprints, weights, write terms) are
// planForwardScattering & co (ForwardScatteringPlan.h), shared with the GPU read-back path.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/LightFrame.h"
#include "cloudlayer/PhaseFunction.h"

namespace cloudlayer
{

enum class ScatteringMode
{
  Bounded, ///< the bounded recurrences of DESIGN.md §2 (default)
  Paper,   ///< the paper's linear form (use with PhaseFunction::rayleigh() to reproduce it)
};

/// Largest value the paper mode's raster may hold (keeps inf and NaN out of it).
inline constexpr float PAPER_MODE_LIMIT = 1e30f;

struct ForwardScatteringSettings
{
  /// Pixels on each side of the square light-space raster, in [1, 4096]. Default 64: about
  /// 16 m pixels over a 1 km cumulus, a few pixels per particle footprint.
  int rasterSize = 64;
  /// Solid angle of the forward cone (steradians), in (0, 4 pi]. Default 0.09 sr (SkyWorks).
  double gammaSr = 0.09;
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  ScatteringMode mode = ScatteringMode::Bounded;
  /// Sunlight reaching the cloud's edge: I_0 times its colour, each component finite, >= 0.
  glm::vec3 sunlight{ 1.0f };
  /// false: attenuation only, no light passed on in the forward cone (single scattering only,
  /// the comparison case of the paper's Figures 8-9).
  bool forwardScattering = true;
};

struct ForwardScatteringResult
{
  /// I_k times the sunlight colour, per particle, in the input order.
  std::vector<glm::vec3> incident;
  /// Particle indices upstream first (the order they were shaded in).
  std::vector<std::uint32_t> order;
  LightFrame frame;
  double rasterOriginU = 0.0; ///< metres along frame.u of the raster's lower-left corner
  double rasterOriginV = 0.0;
  double pixelSizeM = 0.0;
  int rasterSize = 0;
  float forwardFraction = 0.0f; ///< f_gamma used (bounded mode)
};

/// Shades `particles` for sunlight arriving from `directionToSun` (any finite non-zero vector,
/// the direction from the cloud *to* the sun; CONTRACTS.md §9's --sun-dir). Deterministic.
/// Throws InputError for invalid particles (validateParticles) or settings (raster size, gamma,
/// sunlight, direction: NaN, inf, zero or out of range).
ForwardScatteringResult computeForwardScattering(const Particles& particles,
  const glm::dvec3& directionToSun, const ForwardScatteringSettings& settings = {});

} // namespace cloudlayer
