#pragma once
// A cloud as a set of particles (Harris & Lastra 2001, §2; DESIGN.md §2): particle k has a
// centre c_k, a radius r_k, the optical depth tau_k through its centre, an albedo a_k and a
// colour. Its density is a Gaussian with standard deviation s_k = r_k / 2, scaled so that the
// optical depth along any line through the centre is tau_k:
//
//   sigma_k(x) = tau_k * exp(-|x - c_k|^2 / (2 s_k^2)) / (s_k * sqrt(2 pi))
//
// Particles are stored as structure of arrays (hundreds of thousands per cloud): 36 bytes each
// (PARTICLE_STATE_BYTES). Positions are metres in the cloud's local frame (x east, y north,
// z up, origin at the cloud's base centre by convention of the builders).
#include <cstddef>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace cloudlayer
{

/// The ratio s_k / r_k: the Gaussian's standard deviation is half the particle radius.
inline constexpr float SIGMA_PER_RADIUS = 0.5f;

/// One particle, for building and for files; the cloud stores them as arrays.
struct Particle
{
  glm::vec3 centre{ 0.0f }; ///< metres, cloud frame
  float radiusM = 1.0f;     ///< r_k (metres), > 0; s_k = r_k / 2
  float tau = 1.0f;         ///< optical depth through the centre, >= 0
  float albedo = 0.9f;      ///< single-scattering albedo, in [0, 1]
  glm::vec3 colour{ 1.0f }; ///< linear RGB tint of the albedo, each in [0, 1]
};

/// Particles as structure of arrays.
struct Particles
{
  std::vector<glm::vec3> centre;
  std::vector<float> radiusM;
  std::vector<float> tau;
  std::vector<float> albedo;
  std::vector<glm::vec3> colour;

  std::size_t size() const { return centre.size(); }
  bool empty() const { return centre.empty(); }
  void reserve(std::size_t n);
  void push_back(const Particle& p);
  Particle operator[](std::size_t i) const;
  /// Bytes actually held (capacity of every array).
  std::size_t bytes() const;
};

/// Bytes of state per particle in Particles (centre 12, radius 4, tau 4, albedo 4, colour 12).
inline constexpr std::size_t PARTICLE_STATE_BYTES = 36;

/// An oriented box: centre, three orthonormal axes (columns of `axes`), half extents along them.
struct OrientedBox
{
  glm::dvec3 centre{ 0.0 };
  glm::dmat3 axes{ 1.0 };       ///< columns: unit axes, right-handed
  glm::dvec3 halfExtentsM{ 0.0 }; ///< >= 0

  /// Signed distance (metres) from `point` to the box surface: negative inside, 0 on it.
  double signedDistance(const glm::dvec3& point) const;
  bool contains(const glm::dvec3& point) const { return signedDistance(point) <= 0.0; }
  /// Radius of the sphere around `centre` that holds the box.
  double boundingRadiusM() const;
};

/// The particle density of DESIGN.md §2 at `x`: sigma_k(x) (extinction per metre).
double particleDensity(const Particle& p, const glm::dvec3& x);

/// The cloud's density field at `x`: the sum over particles (extinction per metre). O(n): for
/// references and tests, not per frame.
double cloudDensity(const Particles& particles, const glm::dvec3& x);

/// Bounds of a cloud: a box with z vertical, turned about z to the principal horizontal axis of
/// the particle centres (a stratus sheet gets a flat box along its length), holding every
/// particle's sphere of radius r_k. An empty set gives a zero box at the origin.
OrientedBox fitBounds(const Particles& particles);

/// Checks every particle (finite centre, radius > 0 and finite, tau >= 0 and finite, albedo and
/// colour in [0, 1]); throws InputError naming the first bad particle and value:
/// `error: particle 12: radius: expected a finite number > 0, found nan`.
void validateParticles(const Particles& particles);

} // namespace cloudlayer
