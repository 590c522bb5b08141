#pragma once
// The cloud's continuous density field (DESIGN.md §2), queried exactly at any point: an
// acceleration structure over the particles for the Monte Carlo reference (MonteCarloRenderer.h)
// and the tests that check the ray marcher (ReferenceRenderer.h).
//
//   sigma(x)  = sum_k sigma_k(x)
//   sigma_k(x) = tau_k exp(-|x - c_k|^2 / (2 s_k^2)) / (s_k sqrt(2 pi))
//   beta_c(x) = sum_k a_k colour_kc sigma_k(x)   (scattering coefficient per channel)
//   abar_c(x) = beta_c(x) / sigma(x)             (density-weighted albedo; 0 where sigma is 0)
//
// Truncation: particle k is cut at |x - c_k| = R_k = cutoffSigmas * s_k (default 5). What that
// leaves out, with c = cutoffSigmas:
//  - at any point, at most exp(-c^2/2) of the particle's peak density (3.7e-6 at c = 5);
//  - along any straight line, at most tau_k exp(-c^2/2) of optical depth per particle (a line at
//    distance b from c_k loses tau_k e^(-b^2/2s^2) erfc(sqrt(c^2 - b^2/s^2)/sqrt 2), and
//    erfc(z/sqrt 2) <= e^(-z^2/2), so the product is at most tau_k e^(-c^2/2));
//  - of the particle's mass (3D), erfc(c/sqrt 2) + sqrt(2/pi) c e^(-c^2/2) = 1.5e-5 at c = 5.
// Inside the cut the sum is the exact Gaussian sum, in double, over particles in index order.
//
// Structure: a uniform grid of cubic cells (edge h = cellFraction * the median s_k over particles
// with tau > 0, grown until the grid holds at most maxCells cells and maxEntries particle
// references) over the union of the cut spheres' boxes; each cell lists the particles whose cut
// sphere can reach it (box test), in index order. A query looks up one cell. Each cell also
// stores a majorant: the sum over its particles of sigma_k at the cell box's point nearest to
// c_k, so sigma(x) <= majorant(cell of x) everywhere in the cell (piecewise-constant, for delta
// tracking and ratio tracking; MajorantWalk steps a ray through the cells).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"

namespace cloudlayer
{

struct DensityFieldSettings
{
  /// Each Gaussian is cut at this many s_k, in [3, 8] (see the error bounds above).
  double cutoffSigmas = 5.0;
  /// Cell edge as a multiple of the median s_k, in [0.25, 64]. Smaller: tighter majorants and
  /// shorter lists per cell, more memory (about 850 references per particle at 1). Measured on
  /// cumulus humilis (2500 particles, Monte Carlo, 64x64): 1 is fastest; 2 takes about 3x as
  /// long per path (twice the null collisions, longer lists), 0.5 builds 7x as many references.
  double cellFraction = 1.0;
  /// Most cells (8 bytes each plus the majorant's 4), in [1, 2^28].
  std::size_t maxCells = std::size_t(1) << 24;
  /// Most particle references over all cells (4 bytes each), in [1, 2^31].
  std::size_t maxEntries = std::size_t(1) << 27;
};

/// sigma and beta at one point.
struct DensitySample
{
  double sigma = 0.0;           ///< extinction (1/m)
  glm::dvec3 scattering{ 0.0 }; ///< beta_c (1/m), <= sigma per channel

  /// abar_c = beta_c / sigma, 0 where sigma is 0.
  glm::dvec3 albedo() const { return sigma > 0.0 ? scattering / sigma : glm::dvec3(0.0); }
};

class DensityField
{
public:
  /// Throws InputError for invalid particles (validateParticles) or settings out of range.
  explicit DensityField(const Particles& particles, const DensityFieldSettings& settings = {});

  /// sigma(x) (1/m); 0 outside the grid.
  double sigma(const glm::dvec3& x) const;
  /// sigma(x) and beta_c(x).
  DensitySample sample(const glm::dvec3& x) const;
  /// The majorant of the cell holding x (>= sigma everywhere in that cell); 0 outside the grid.
  double majorant(const glm::dvec3& x) const;
  /// The largest cell majorant (a global majorant).
  double maxMajorant() const { return mMaxMajorant; }

  bool empty() const { return mParticles.empty(); }
  /// The grid's box (metres, cloud frame); lo == hi == 0 for an empty field.
  const glm::dvec3& lo() const { return mLo; }
  glm::dvec3 hi() const;
  double cellSizeM() const { return mCell; }
  std::size_t cells(int axis) const { return mDims[std::size_t(axis)]; }
  /// Particle references over all cells.
  std::size_t entries() const { return mEntries.size(); }

  /// Clips the ray o + t d (d any non-zero length) to the grid box: [t0, t1] with t0 >= 0.
  bool clip(const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) const;

private:
  friend class MajorantWalk;
  struct Packed
  {
    float cx, cy, cz;
    float cut2;       // R_k^2
    double inv2s2;    // 1 / (2 s_k^2)
    double amplitude; // tau_k / (s_k sqrt(2 pi))
    float tint[3];    // a_k colour_k
  };
  std::size_t cellIndex(const glm::dvec3& x, bool& inside) const;

  DensityFieldSettings mSettings;
  std::vector<Packed> mParticles;
  glm::dvec3 mLo{ 0.0 };
  double mCell = 0.0;
  std::size_t mDims[3] = { 0, 0, 0 };
  std::vector<std::uint32_t> mStart; // cell c's particles: mEntries[mStart[c] .. mStart[c + 1])
  std::vector<std::uint32_t> mEntries;
  std::vector<float> mMajorant; // per cell, rounded up
  double mMaxMajorant = 0.0;
};

/// Steps the ray o + t d (d a unit vector) through the grid's cells, in order, from t = 0 (or
/// where it enters the grid) to tMax (or where it leaves), giving each cell's span and majorant.
class MajorantWalk
{
public:
  MajorantWalk(const DensityField& field,
    const glm::dvec3& origin,
    const glm::dvec3& direction,
    double tMax = INFINITY);
  /// The next span [t0, t1] and its majorant; false when the ray has left the grid or passed tMax.
  bool next(double& t0, double& t1, double& majorant);

private:
  const DensityField* mField;
  bool mActive = false;
  double mT = 0.0;
  double mTEnd = 0.0;
  long long mCell[3] = { 0, 0, 0 };
  int mStep[3] = { 0, 0, 0 };
  double mTNext[3] = { 0.0, 0.0, 0.0 };
  double mTDelta[3] = { 0.0, 0.0, 0.0 };
};

} // namespace cloudlayer
