#pragma once
// Pass 2 of Harris & Lastra (2001, §2.1; DESIGN.md §2): single scattering toward the eye, per
// particle — the colour the run-time splats use. Bounded (default):
//
//   S_k = a_k * colour_k * p(theta_k) / (4 pi) * I_k        (per pixel times alpha(rho))
//
// with cos(theta_k) the dot product of the direction sunlight travels and the direction from
// the particle to the eye (looking into the sun is theta near 0). There is no gamma here: pass 1
// and pass 2 share I_k and each forms its own factor. `ScatteringMode::Paper` uses the paper's
// linear form a_k tau_k p(theta_k) / (4 pi) I_k (per pixel times the Gaussian G(rho)), clamped
// at PAPER_MODE_LIMIT per channel so that it stays finite for any finite tau.
// The splats composite back to front: E_k = S_k alpha + (1 - alpha) E_{k-1}.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/PhaseFunction.h"

namespace cloudlayer
{

struct EyeScatteringSettings
{
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  ScatteringMode mode = ScatteringMode::Bounded;
};

/// Per-particle splat colours for an eye at `eyePosition` (metres, cloud frame): each particle
/// sees the eye along its own direction. `incident` is pass 1's I_k (same order as the
/// particles); `directionToSun` as for computeForwardScattering. An eye exactly at a particle's
/// centre uses the sun's direction for that particle (theta = 0 is as good as any: the particle
/// surrounds the eye). Throws InputError on mismatched sizes or a non-finite input.
std::vector<glm::vec3> computeEyeScattering(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& eyePosition, const EyeScatteringSettings& settings = {});

/// The same for an orthographic view: every particle sees the eye along `directionToEye`
/// (finite, non-zero).
std::vector<glm::vec3> computeEyeScatteringForDirection(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& directionToEye, const EyeScatteringSettings& settings = {});

} // namespace cloudlayer
