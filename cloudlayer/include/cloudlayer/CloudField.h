#pragma once
// A cloud field: the clouds of one weather layer, placed geographically. The layer covers a
// region (a latitude/longitude box, a circle around a centre, or everywhere around the
// observer); the field seeds at most one cloud per cell of a global grid of nearly fixed ground
// size (CubeSphereGrid.h: no collapse at the poles, no seam at the antimeridian), and the grid
// is fixed in a frame that drifts with the layer's wind (WindDrift.h). So a cloud's identity and
// place are a pure function of (layer, cell id, time): the same weather at the same time gives
// the same clouds at the same place in every run and on every display channel, whatever their
// origins.
//
// Per cell, from a generator seeded by (layer seed, cell id), always drawn in the same order so
// that changing one setting leaves the other draws as they were:
//   1. presence: the cell holds a cloud when u < coverage * cellArea / footprint, where
//      cellArea is the cell's exact area at the layer's base (solid angle times the product of
//      the ellipsoid's radii of curvature there, taken at the cell's latitude in the wind frame)
//      and footprint the type's mean footprint (cloudFootprintM2) times sizeScale^2. So the
//      expected covered fraction, sum of footprints over area, is the coverage everywhere, and a
//      higher coverage keeps every cloud of a lower one and adds some;
//   2. the cloud's place in the cell, uniform in the cell's two angles;
//   3. its yaw, uniform, about the local vertical, measured in the wind frame so that a
//      drifting cloud keeps its orientation relative to its neighbours;
//   4. its base: uniform over the lowest tenth of the layer (a condensation level is nearly
//      flat);
//   5. the seed for CloudBuilder, which varies each cloud's size and shape itself (its
//      dimensions by about +-15 to 20%); the layer's sizeScale applies to every cloud.
// Coverage is defined without overlap: two neighbouring footprints may overlap, so the sky
// actually covered is somewhat less than `coverage` when it is high. The default cell edge is
// the square root of the footprint, so that a coverage of 1 puts a cloud in every cell at a
// face centre (0.707 of cells at the middle of a face edge, where cells are smallest).
//
// A cloud's place is geodetic (on WGS84, heights above the ellipsoid taken as MSL; GeoFrame.h)
// and ECEF, so its position in any local frame (FieldCloud::enuM with a GeoFrame) honours the
// Earth's curvature exactly: 100 km away a cloud sits about 785 m lower than a flat Earth would
// put it. The region is fixed to the ground: clouds drift through it with the wind, leaving on
// the downwind side as new ones come in upwind.
//
// Determinism: the cell decisions use only integer hashing and the project's Random; the
// geometry uses libm's trigonometry, which may differ by an ulp between platforms (1e-9 m), so
// a cloud's presence could differ only where u falls within 1e-16 of its threshold.
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudType.h"
#include "cloudlayer/CubeSphereGrid.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/WindDrift.h"

namespace cloudlayer
{

/// A latitude/longitude box. It runs east from westDeg to eastDeg, so westDeg > eastDeg
/// crosses the antimeridian (e.g. 179 to -179 is 2 degrees wide); -180 to 180 is every
/// longitude. A box reaching latitude 90 holds the north pole.
struct LatLonBox
{
  double southDeg = 0.0; ///< in [-90, 90], <= northDeg
  double northDeg = 0.0; ///< in [-90, 90]
  double westDeg = 0.0;  ///< in [-180, 180]
  double eastDeg = 0.0;  ///< in [-180, 180], != westDeg
};

/// Everything within `radiusM` (geodesic distance on the ellipsoid) of a centre.
struct GeoCircle
{
  double centreLatDeg = 0.0; ///< in [-90, 90]
  double centreLonDeg = 0.0; ///< finite
  double radiusM = 0.0;      ///< in (0, 2000 km]
};

/// Everywhere within `radiusM` of the observer (the aircraft), wherever it is: the clouds
/// themselves stay fixed to the ground (and the wind); only the window moves.
struct AroundObserver
{
  double radiusM = 0.0; ///< in (0, 2000 km]
};

using CloudRegion = std::variant<LatLonBox, GeoCircle, AroundObserver>;

/// One weather layer's clouds, as plain data (a weather file's parser fills it).
struct CloudFieldLayer
{
  CloudType type = CloudType::CumulusMediocris;
  double coverage = 0.5;    ///< expected covered fraction of the sky, in [0, 1]
  double baseMslM = 1000.0; ///< metres above MSL (taken as ellipsoidal), in [-500, 20000]
  double topMslM = 2000.0;  ///< metres above MSL, > baseMslM, <= 25000
  CloudRegion region = AroundObserver{ 50000.0 };
  std::uint64_t seed = 1;
  double sizeScale = 1.0;         ///< CloudBuildOptions::sizeScale, in (0, 100]
  double densityScale = 1.0;      ///< CloudBuildOptions::densityScale, in (0, 100]
  double particleSizeScale = 1.0; ///< CloudBuildOptions::particleSizeScale, in (0, 100]
  FieldWind wind;
  /// Where `wind` blows, which fixes the wind frame (WindDrift.h). Optional for a box (its
  /// centre) or a circle (its centre); required for AroundObserver when the wind speed is not 0,
  /// since the observer moves and the field must not. Only latitude and longitude are used.
  std::optional<GeodeticPosition> windAnchor;
  /// The grid's nominal cell edge (metres); 0 means the default sqrt(footprint). Otherwise in
  /// [10, 1e6] and small enough that no cell needs more than one cloud (coverage * largest cell
  /// area <= footprint).
  double cellSizeM = 0.0;
};

/// The mean footprint (m^2) of a cloud of `type` from CloudBuilder at sizeScale 1: the mean of
/// pi * a * b over seeds, a and b the horizontal half extents of its bounds (fitBounds), i.e.
/// the ellipse inscribed in its horizontal bounding box. Scales as sizeScale^2.
double cloudFootprintM2(CloudType type);

/// One cloud of a field at one time.
struct FieldCloud
{
  std::int64_t cellId = 0;   ///< its identity within the field (the cell of CubeSphereGrid)
  CloudBuildOptions build;   ///< what CloudBuilder needs to make its particles
  GeodeticPosition position; ///< the centre of its base (longitude in [-180, 180))
  glm::dvec3 ecefM{ 0.0 };   ///< the same point in ECEF (metres)
  /// Its frame in ECEF: columns are the cloud's x, y and z (up: the ellipsoid's normal) axes,
  /// i.e. the cloud-frame axes of CloudBuilder's particles.
  glm::dmat3 cloudToEcef{ 1.0 };
  /// The angle (degrees, counterclockwise, in (-180, 180]) from local east to the cloud's x
  /// axis, in the cloud's own ENU frame (GeoFrame.h's convention at the poles).
  double yawDeg = 0.0;

  /// The base centre in `frame`'s ENU coordinates (metres).
  glm::dvec3 enuM(const GeoFrame& frame) const { return frame.ecefToEnu(ecefM); }
  /// The rotation from the cloud's frame to `frame`'s ENU axes.
  glm::dmat3 cloudToEnu(const GeoFrame& frame) const;
};

/// A layer's field. Immutable once made: its queries are const and may run on several threads.
class CloudField
{
public:
  /// Most cells one query may visit (about 0.2 s of work); a larger query throws InputError.
  static constexpr std::int64_t MAX_QUERY_CELLS = 4000000;

  /// Validates `layer` and sets up its grid and wind frame. Throws InputError naming the bad
  /// field, its range and the value found (`error: cloud layer: coverage: expected a number in
  /// [0, 1], found 1.5`).
  explicit CloudField(const CloudFieldLayer& layer);

  const CloudFieldLayer& layer() const { return mLayer; }
  const CubeSphereGrid& grid() const { return mGrid; }
  const WindDrift& drift() const { return mDrift; }
  /// The nominal cell edge actually used (metres, at the layer's base).
  double cellSizeM() const { return mCellSizeM; }
  /// The footprint (m^2) the coverage is counted with: cloudFootprintM2 * sizeScale^2.
  double footprintM2() const { return mFootprintM2; }

  /// The cell's ground area at the layer's base (m^2).
  double cellAreaM2(const CubeSphereCell& cell) const;
  /// The probability that `cell` holds a cloud: coverage * cellArea / footprint (<= 1).
  double cloudProbability(const CubeSphereCell& cell) const;

  /// The cloud of cell `cellId` at `timeS` (seconds since the layer's epoch), if the cell has
  /// one; the region is not consulted. Throws InputError when the id is not one of the grid's
  /// or the time is not finite.
  std::optional<FieldCloud> cloudInCell(std::int64_t cellId, double timeS) const;

  /// Every cloud of the layer at `timeS` whose base centre lies in its region, by increasing
  /// cell id. `observer` is needed for an AroundObserver region (InputError without it).
  /// Throws InputError when the region spans more than MAX_QUERY_CELLS cells.
  std::vector<FieldCloud> cloudsInRegion(double timeS,
    const std::optional<GeodeticPosition>& observer = std::nullopt) const;

  /// The clouds of cloudsInRegion (with that observer) whose base centre is also within
  /// `radiusM` (geodesic distance on the ellipsoid, in (0, 2000 km]) of `observer`, by
  /// increasing cell id. Visits only the cells near the observer.
  std::vector<FieldCloud> cloudsNear(const GeodeticPosition& observer,
    double radiusM,
    double timeS) const;

  /// Whether the base centre `position` lies in the layer's region (`observer` for
  /// AroundObserver; false without it).
  bool regionContains(const GeodeticPosition& position,
    const std::optional<GeodeticPosition>& observer) const;

private:
  std::vector<FieldCloud> query(const SphericalCap& earthCap,
    double timeS,
    const std::optional<GeodeticPosition>& observer,
    const std::optional<std::pair<GeodeticPosition, double>>& near) const;
  SphericalCap regionCap(const std::optional<GeodeticPosition>& observer) const;
  /// The cloud of `cell` with the wind frame at `toEarth` (WindDrift::toEarth), or nothing;
  /// nothing too when `windCap` is given and the cloud lies outside it (wind-frame directions).
  std::optional<FieldCloud> place(const CubeSphereCell& cell,
    const glm::dmat3& toEarth,
    const SphericalCap* windCap) const;

  CloudFieldLayer mLayer;
  CubeSphereGrid mGrid{ 1 };
  WindDrift mDrift;
  double mCellSizeM = 0.0;
  double mFootprintM2 = 0.0;
};

} // namespace cloudlayer
