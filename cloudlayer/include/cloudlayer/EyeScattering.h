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
//
// Optionally (`multipleScattering`, off by default) the light scattered many times inside the
// cloud is added: Wrenninge's octaves from 1 on (MultipleScatteringAmbient.h), per colour channel
// c, for the optical depth toward the sun that pass 1 implies, tau_kc = -ln(T_kc) with
// T_kc = I_kc / sunlight_c clamped to [0, 1] (pass 1's forward-scattered light makes this an
// effective depth, below the true one):
//
//   S_k += colour_k * sunlight * s_k * H(tau_k, theta_k)     (times tau_k in the paper mode)
//
// H = higherOrderScatteringSource; s_k depends on the octaves' bound (OctaveBound):
//  - LightRemoved ("no light created" per particle; the default): integrated over all
//    directions, a particle's octaves 1.. add at most the light pass 1 removed on the way to it,
//    a_k (1 - T_k) I_0, so that single plus higher orders never scatter more than a particle
//    fully lit by the sun at the cloud's edge, a_k I_0: s_k = min(1, a_k (1 - T_k) / Hbar), Hbar
//    the octaves' integral over the sphere (their phase functions have mean 1).
//  - Series (s_k = 1): only the series' bound, a_k / (1 - a_k b) I_0 per particle in all; it
//    can create light (seriesFitOctaves()).
// Measured (cumulus_humilis, 48 px, Monte Carlo 1024 spp, sun elevation 20, fit on seed 1 and
// tested on seed 2; MultipleScatteringFitTest): rel_rmse against the Monte Carlo reference
// front / side / back-lit 0.27 / 0.40 / 0.55 with the default octaves, 0.76 / 0.88 / 0.69
// without. Cost: about 10x the bare eye pass (1.1-1.3 ms against 0.1 ms for 2500 particles,
// one core's share of the loaded 2-core machine), small beside the compositing.
//
// Optionally (`ambientRadiance`, zero by default) isotropic sky light scattered once toward the
// eye (DESIGN.md §2's ambient (a)), per channel c:
//
//   S_k += colour_k * a_k * (1 - T_kc) * L_c                  (times tau_k in the paper mode)
//
// L the sky's mean radiance (CloudLight.h: light.sky.meanRadiance) and T_kc as above (0 where
// sunlight_c is 0). Isotropic light of radiance L scattered once with a normalised phase function
// gives at most a_k L, so this never exceeds the sky's own radiance (no light created). (1 - T)
// stands in for how much the particle's own direct light is shadowed: the sky fills the cloud's
// dark side, and adds little where the sun already reaches a particle unattenuated. An
// approximation, not fitted against the Monte Carlo reference (which has no sky light).
// Optionally (`airTransmittance`, `airLight`; 1 and 0 by default, nothing) the air between the
// eye and the cloud (AerialPerspective.h), applied last, per particle and channel:
//
//   S_k' = T_air S_k + L_air
//
// This is exact for the premultiplied compositing of the splats: with per-splat opacities
// alpha_k and the cloud's total opacity A = 1 - prod (1 - alpha_k), the composite of the S_k' is
// T_air C + A L_air (C the composite of the S_k), which is the cloud seen through the air,
// T_air (C + (1 - A) B_far) + L_air, over the sky behind it seen from the eye,
// B = T_air B_far + L_air. A distant cloud tends to the air light where it is opaque and lets the
// sky through where it is not; no light beyond L_air is added.
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/MultipleScatteringAmbient.h"
#include "cloudlayer/PhaseFunction.h"

namespace cloudlayer
{

struct EyeScatteringSettings
{
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  ScatteringMode mode = ScatteringMode::Bounded;
  /// Higher scattering orders (the octaves above); none when empty. Default empty, the two
  /// passes of the paper alone, although the octaves measured closer to the Monte Carlo
  /// reference in every view: the repository's own comparisons (bench shading rows, shade's
  /// splats panels) are against the forward-model reference, which has no higher orders, and
  /// only one cloud type was fitted. Validated by validateOctaves.
  std::optional<MultipleScatteringOctaves> multipleScattering;
  /// The sunlight at the cloud's edge that pass 1 was run with (ForwardScatteringSettings::
  /// sunlight): turns I_k into a transmittance for the octaves. Finite, >= 0 per component; a
  /// zero component adds nothing to that channel. Unused without multipleScattering.
  glm::vec3 sunlight{ 1.0f };
  /// The sky's mean radiance for the ambient term above; zero (the default) adds nothing.
  /// Finite, >= 0 per component. Same units as sunlight.
  glm::vec3 ambientRadiance{ 0.0f };
  /// The air between the eye and the cloud (above): its transmittance, in [0, 1] per component,
  /// and its in-scattered light (same units as sunlight), finite and >= 0.
  glm::vec3 airTransmittance{ 1.0f };
  glm::vec3 airLight{ 0.0f };
};

/// Per-particle splat colours for an eye at `eyePosition` (metres, cloud frame): each particle
/// sees the eye along its own direction. `incident` is pass 1's I_k (same order as the
/// particles); `directionToSun` as for computeForwardScattering. An eye exactly at a particle's
/// centre uses the sun's direction for that particle (theta = 0 is as good as any: the particle
/// surrounds the eye). Throws InputError on mismatched sizes, a non-finite input or invalid
/// octaves / sunlight / air.
std::vector<glm::vec3> computeEyeScattering(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& eyePosition, const EyeScatteringSettings& settings = {});

/// The same for an orthographic view: every particle sees the eye along `directionToEye`
/// (finite, non-zero).
std::vector<glm::vec3> computeEyeScatteringForDirection(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& directionToEye, const EyeScatteringSettings& settings = {});

} // namespace cloudlayer
