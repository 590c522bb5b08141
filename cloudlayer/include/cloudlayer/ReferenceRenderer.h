#pragma once
// The reference renderer (issue #4 item 3; DESIGN.md §2): a CPU, offline ray marcher of the
// continuous density field sigma(x) = sum_k sigma_k(x), integrating the same physical model as
// the two passes of Harris & Lastra (2001), in linear RGB:
//
//   sunlight, travelling along l = -directionToSun, is attenuated with the forward-scattered
//   light gathered in the cone gamma:
//     dI_c/ds = -(sigma(x) - f_gamma * beta_c(x)) I_c,   I_c = sunlight_c on the sun's side,
//     beta_c(x) = sum_k a_k colour_kc sigma_k(x)       (the scattering coefficient per channel:
//                                                       sigma times the density-weighted albedo
//                                                       tint abar_c(x)),
//     f_gamma = phase.forwardConeFraction(gammaSr), 0 with forwardScattering off;
//   single scattering to the eye along each camera ray (background 0):
//     L_c = integral T(t) beta_c(x) p(cos theta) / (4 pi) I_c(x) dt,
//     T(t) = exp(-integral_0^t sigma),  cos theta = dot(l, -rayDirection).
// Since f_gamma <= 1 and a_k colour_k <= 1, I_c never exceeds the sunlight, and no pixel
// exceeds max_theta p / (4 pi) * sunlight_c (the bound the passes obey too).
//
// How it is computed, and what is approximated:
//  - The field is sampled at the nodes of a regular 3D grid whose axes are aligned with the
//    light (one axis along l), covering every particle's sphere of 4 s_k (the Gaussian is cut
//    there: it leaves out under 0.2% of a particle's mass). Node spacing h = stepFraction *
//    (the median s_k over particles with tau > 0); when that grid would hold more than
//    maxVoxels nodes, h grows until it fits (spacingM() says what was used).
//  - Sunlight: each grid column along l is integrated from the sun's side with the trapezoid
//    rule at step h, so I_c is exact up to O(h^2) on the nodes.
//  - Camera rays are clipped to the grid and marched with equal steps of at most h, sampling
//    sigma and beta_c * I_c at each step's midpoint by trilinear interpolation; within a step
//    the medium is taken as homogeneous (the exact exp(-sigma dt) is used, so thick media
//    stay bounded). A ray stops when its transmittance falls below 1e-6.
//  Trilinear interpolation flattens each Gaussian's peak by about 3 h^2 / (8 s^2) at worst
//  (a column off the grid's lines through a particle: 0.9% low at h = s / 4). Both errors are
//  O(h^2): halving stepFraction from the default 0.25 changes a 300-particle cumulus humilis
//  image by 0.23% relative RMSE and a 6000-particle cumulus mediocris (256x256) by 0.19%
//  (0.76% from 0.5 to 0.25); see ReferenceRendererTest.
//  The grid budget (maxVoxels, default 2^23 nodes = 128 MB) binds above about 50k particles.
//  Measured on a 100000-particle cumulus congestus (128x128, DISABLED_ReferenceHundredThousand-
//  Budget): 2^23 gives h = 0.66 median s (build 1.3 s), 2^25 0.41 s (21 s), 2^26 0.33 s (40 s,
//  1 GB); rel_rmse against 2^26: 0.91% (2^23) and 0.195% (2^25), which fits C h^2, so 2^23 is
//  about 1.2% from the converged image. The default stays 2^23 (a stated 1-2% at 100k); raise
//  maxVoxels for a finer reference. The exact field (DensityField.h) does not help here: the
//  sunlight is integrated column by column on the nodes, and their count is the cost.
// Deterministic: every value is summed in a fixed order; rays run in parallel, one per pixel.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/SplatImage.h"

namespace cloudlayer
{

struct ReferenceSettings
{
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  /// Solid angle of the forward cone (steradians), in [0, 4 pi]; used with forwardScattering.
  double gammaSr = 0.09;
  /// Gather forward-scattered light into the sunlight (pass 1); off: plain attenuation.
  bool forwardScattering = true;
  /// Sunlight reaching the cloud (I_0 times its colour), each component finite and >= 0.
  glm::vec3 sunlight{ 1.0f };
  /// Grid spacing and march step as a fraction of the median particle sigma s_k, in
  /// [0.01, 4]. Smaller is finer (the cost grows as its inverse cube).
  double stepFraction = 0.25;
  /// Most grid nodes (16 bytes each), in [1000, 2^28]; the spacing grows to fit.
  std::size_t maxVoxels = std::size_t(1) << 23;
};

/// The sampled field, lit for one sun direction: build once, render from many cameras.
class ReferenceVolume
{
public:
  /// Throws InputError for invalid particles (validateParticles), a zero or non-finite sun
  /// direction, or settings out of range.
  ReferenceVolume(const Particles& particles, const glm::dvec3& directionToSun,
    const ReferenceSettings& settings = {});

  /// Linear radiance for `camera` (the pixel mapping of compositeSplats: +x right, +y up,
  /// rows bottom to top, pixel centres at +0.5). Throws InputError for an invalid camera.
  LinearImage render(const PinholeCamera& camera) const;

  /// Optical depth integral of sigma along the ray from `origin` in `direction` (any length,
  /// not zero) to where it leaves the grid, marched as render() marches.
  double opticalDepth(const glm::dvec3& origin, const glm::dvec3& direction) const;

  /// Node spacing (metres) actually used; 0 for an empty cloud.
  double spacingM() const { return mSpacing; }
  /// Nodes along the grid's three axes (u, v, l).
  std::size_t nodes(int axis) const { return mDims[std::size_t(axis)]; }

private:
  struct Node
  {
    float sigma;
    float source[3]; // beta_c * I_c
  };
  bool sample(const glm::dvec3& gridPos, double& sigma, glm::dvec3& source) const;
  bool clip(const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) const;

  ReferenceSettings mSettings;
  glm::dvec3 mLight{ 0.0, 0.0, -1.0 }; // l: the direction sunlight travels
  glm::dvec3 mAxisU{ 1.0, 0.0, 0.0 };
  glm::dvec3 mAxisV{ 0.0, 1.0, 0.0 };
  glm::dvec3 mOrigin{ 0.0 };           // grid coordinates (u, v, l) of node (0, 0, 0), metres
  double mSpacing = 0.0;
  std::size_t mDims[3] = { 0, 0, 0 };
  std::vector<Node> mNodes;            // index ((i * ny) + j) * nz + k, k along l
};

/// ReferenceVolume(particles, directionToSun, settings).render(camera).
LinearImage renderReference(const Particles& particles, const glm::dvec3& directionToSun,
  const PinholeCamera& camera, const ReferenceSettings& settings = {});

} // namespace cloudlayer
