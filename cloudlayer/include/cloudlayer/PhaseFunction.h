#pragma once
// Phase functions for scattering in clouds (DESIGN.md §2, "Phase function convention").
// theta is the angle between the direction light travels before scattering and after it;
// forward scattering is theta = 0. Every phase function has mean 1 over the sphere
// (integral of p over the sphere = 4 pi), so Rayleigh is 3/4 (1 + cos^2 theta) exactly as in
// the paper, and isotropic is 1.
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace cloudlayer
{

class Random;

enum class PhaseKind
{
  Isotropic,
  Rayleigh,          ///< 3/4 (1 + cos^2), the paper's
  HenyeyGreenstein,  ///< (1 - g^2) / (1 + g^2 - 2 g cos)^(3/2)
  CornetteShanks,    ///< Cornette & Shanks (1992), parameter g (its mean cosine is 3g(4+g^2)/(5(2+g^2)))
  TwoLobeHG,         ///< w HG(g1) + (1 - w) HG(g2): cloud droplets (forward peak and back lobe)
};

/// A phase function value type: cheap to copy, evaluate per particle.
class PhaseFunction
{
public:
  static PhaseFunction isotropic();
  static PhaseFunction rayleigh();
  /// g in (-1, 1); throws std::invalid_argument otherwise (NaN included).
  static PhaseFunction henyeyGreenstein(double g);
  /// g in (-1, 1).
  static PhaseFunction cornetteShanks(double g);
  /// w in [0, 1], g1 and g2 in (-1, 1).
  static PhaseFunction twoLobe(double g1, double g2, double w);
  /// The default for cloud droplets (a two-lobe HG; the parameters and their source are
  /// documented in the implementation).
  static PhaseFunction cloudDroplets();

  /// Parses "isotropic", "rayleigh", "hg:G", "cs:G", "twolobe" (cloudDroplets) or
  /// "twolobe:G1:G2:W". Throws cloudlayer::InputError with the expected forms on anything else.
  static PhaseFunction parse(std::string_view text);

  PhaseKind kind() const { return mKind; }
  double g() const { return mG1; }
  double g2() const { return mG2; }
  double weight() const { return mWeight; }
  /// The spelling parse() accepts, e.g. "hg:0.85".
  std::string name() const;

  /// p(theta) for cos(theta) in [-1, 1] (clamped; NaN gives NaN); mean 1 over the sphere.
  double operator()(double cosTheta) const;

  /// f_gamma: the fraction of scattered light that stays in the forward cone of solid angle
  /// `gammaSr` (steradians, in [0, 4 pi]) around theta = 0:
  /// (1 / 4 pi) * integral over the cone of p dw. In [0, 1]; 0 for gamma 0, 1 for 4 pi.
  /// Throws std::invalid_argument for gamma outside [0, 4 pi] or NaN.
  double forwardConeFraction(double gammaSr) const;

  /// A cos(theta) drawn with density p(mu) / 2 on [-1, 1] (importance sampling, exact for every
  /// kind): isotropic 1 - 2u; Rayleigh by the closed-form inverse of its cubic CDF; HG by its
  /// inverse CDF; two-lobe HG picks a lobe with probability w; Cornette-Shanks by rejection from
  /// HG(g), accepting with probability (1 + mu^2) / 2 (at least 2/3 of draws are kept).
  double sampleCosTheta(Random& rng) const;

  /// A unit direction d' with dot(direction, d') drawn by sampleCosTheta and a uniform azimuth:
  /// its density over the sphere is p / (4 pi). `direction` must be a unit vector.
  glm::dvec3 sample(const glm::dvec3& direction, Random& rng) const;

private:
  PhaseKind mKind = PhaseKind::Isotropic;
  double mG1 = 0.0;
  double mG2 = 0.0;
  double mWeight = 1.0;
};

} // namespace cloudlayer
