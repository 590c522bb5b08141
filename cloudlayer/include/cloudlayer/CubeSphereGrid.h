#pragma once
// A global grid of cells of nearly fixed ground size with stable integer ids: the equal-angle
// cube-sphere. Cloud fields (CloudField.h) seed one candidate cloud per cell, so the grid must
// work everywhere, the poles and the antimeridian included; a latitude/longitude grid does not
// (its cells collapse to slivers at the poles, and its seam sits on the antimeridian).
//
// Directions are unit vectors in Earth-centred axes (x through lat 0 lon 0, z through the north
// pole); CloudField uses the ellipsoid's normal, so latitude here is geodetic latitude. The
// sphere is split into the six faces of the circumscribed cube; on each face the angles
//   alpha = atan2(p.u, p.n), beta = atan2(p.v, p.n), both in [-pi/4, pi/4),
// are cut into `cellsPerEdge` equal steps, so a cell is a (face, i, j) with i along alpha and
// j along beta. Faces: 0 +x (lon 0), 1 +y (lon 90E), 2 -x (lon 180), 3 -y (lon 90W), 4 +z
// (north pole), 5 -z (south pole); each (u, v, n) is right-handed. The poles and the
// antimeridian are face centres, where cells are at their best; the face edges and corners are
// where they are smallest.
//
// Cell size: the nominal edge is R * (pi/2) / cellsPerEdge (R the sphere's radius). With
// X = tan alpha, Y = tan beta, a cell's edge along alpha is nominal * sec^2 alpha *
// sqrt(1 + Y^2) / (1 + X^2 + Y^2), and the same with the roles swapped along beta: 1 and 1 at a
// face centre, 1 and 1/sqrt 2 (0.707) at the middle of a face edge, 0.943 and 0.943 at a
// corner (where cells are rhombi with angles of 60 and 120 degrees). So edges are 0.707 to 1
// times nominal, and cell areas 0.707 (edge middle) to 1 (face centre) times nominal^2 (0.770 at
// a corner). cellSolidAngle gives each cell's exact area, which a cloud field uses to keep the
// number of clouds per square kilometre the same everywhere.
#include <array>
#include <cstdint>
#include <functional>

#include <glm/vec3.hpp>

namespace cloudlayer
{

/// A cell of a CubeSphereGrid. `id()` packs it into one integer, stable for a given
/// cellsPerEdge: (face * cellsPerEdge + j) * cellsPerEdge + i.
struct CubeSphereCell
{
  int face = 0;       ///< in [0, 6)
  std::int64_t i = 0; ///< along alpha, in [0, cellsPerEdge)
  std::int64_t j = 0; ///< along beta, in [0, cellsPerEdge)
};

/// A spherical cap: the directions within `radiusRad` of the unit vector `centre`.
struct SphericalCap
{
  glm::dvec3 centre{ 0.0, 0.0, 1.0 }; ///< unit vector
  double radiusRad = 0.0;             ///< in [0, pi]
};

class CubeSphereGrid
{
public:
  /// Largest cellsPerEdge: 2^26 cells per face edge (about 15 cm on the Earth), so that ids fit
  /// in 56 bits.
  static constexpr std::int64_t MAX_CELLS_PER_EDGE = std::int64_t(1) << 26;

  /// A grid of 6 * cellsPerEdge^2 cells. Throws InputError unless cellsPerEdge is in
  /// [1, MAX_CELLS_PER_EDGE].
  explicit CubeSphereGrid(std::int64_t cellsPerEdge);

  /// The grid whose nominal cell edge on a sphere of radius `sphereRadiusM` (metres, > 0) is
  /// closest to `cellSizeM` (metres, > 0): cellsPerEdge = max(1, round(R (pi/2) / cellSizeM)).
  /// Throws InputError when an argument is out of range or the grid would be too fine.
  static CubeSphereGrid withCellSize(double cellSizeM, double sphereRadiusM);

  std::int64_t cellsPerEdge() const { return mCellsPerEdge; }
  /// The angular step of alpha and beta (radians): (pi/2) / cellsPerEdge.
  double stepRad() const { return mStepRad; }
  /// 6 * cellsPerEdge^2.
  std::int64_t cellCount() const { return 6 * mCellsPerEdge * mCellsPerEdge; }

  std::int64_t id(const CubeSphereCell& cell) const
  {
    return (std::int64_t(cell.face) * mCellsPerEdge + cell.j) * mCellsPerEdge + cell.i;
  }
  /// The cell of `id`; ids outside [0, cellCount()) give an unspecified cell (no throw).
  CubeSphereCell cell(std::int64_t id) const;

  /// The cell holding direction `direction` (any length > 0). Points on a boundary go to the
  /// cell with the larger index; on a face edge the face of x wins over y, y over z.
  CubeSphereCell cellOf(const glm::dvec3& direction) const;

  /// The unit direction at cell coordinates (a, b) of `cell`, each in [0, 1] (0.5, 0.5 the
  /// cell's centre in alpha and beta).
  glm::dvec3 direction(const CubeSphereCell& cell, double a, double b) const;

  /// The exact solid angle (steradians) of `cell`; the six faces sum to 4 pi.
  double cellSolidAngle(const CubeSphereCell& cell) const;

  /// The face's outward normal n and its axes u, v (unit vectors, u x v = n).
  static const std::array<glm::dvec3, 3>& faceAxes(int face);

  /// How many cells forEachCellNear would visit for `cap` (a bounding box per face, so a
  /// superset of the cells the cap touches). For checking a query's cost before running it.
  std::int64_t countCellsNear(const SphericalCap& cap) const;

  /// Calls `visit` once for every cell that may intersect `cap`: on each face, every cell in
  /// the (alpha, beta) bounding box of the cap, which is exact for the cap's extent in each
  /// angle (the cap's range of azimuth about the face's v axis, and about its u axis). Never
  /// misses a cell the cap touches; visits some it does not.
  void forEachCellNear(const SphericalCap& cap,
    const std::function<void(const CubeSphereCell&)>& visit) const;

private:
  struct FaceRange
  {
    std::int64_t i0 = 0, i1 = -1, j0 = 0, j1 = -1; ///< inclusive; empty when i1 < i0
  };
  FaceRange faceRange(int face, const SphericalCap& cap) const;

  std::int64_t mCellsPerEdge = 1;
  double mStepRad = 0.0;
};

} // namespace cloudlayer
