#pragma once
// Far-field impostors (issue #7 item 5, DESIGN.md §2 "Scale"): clouds beyond a distance are
// merged into shared impostors, one per sector of a ring around the eye, as Flight Simulator
// 2004's ring of impostors did, so that 4/8 cumulus out to 50 km (thousands of clouds) costs a
// bounded number of draw items and regenerations.
//
// The layout: a ring anchored at a point near the eye (the anchor, re-anchored when the eye has
// moved more than reanchorFraction * farFieldDistanceM horizontally from it, so that membership
// does not change every frame). A cloud whose centre is horizontally within farFieldDistanceM
// of the anchor is a near-field cloud (the pass draws it alone: impostor or splats); the others
// go into sectors keyed by (group, ring, azimuth bin):
//   - ring j holds horizontal distances [D q^j, D q^(j+1)) (D = farFieldDistanceM, q =
//     ringRatio): deeper rings far away, where parallax is smaller;
//   - azimuth bin a holds azimuths (from north, clockwise, of the centre seen from the anchor)
//     [a, a + 1) * 360 / azimuthSectors degrees;
//   - group: the caller's key (the weather layer), so that layers at different heights (cirrus
//     above cumulus) never share an impostor (the elevation bands of a multi-layer sky).
// Each sector is one shared impostor: its members, a bounding sphere (centre = mean of member
// centres, radius holding every member's sphere) and its ring's distances. The number of
// far-field items is at most groups * rings * azimuthSectors, whatever the number of clouds.
//
// Hysteresis at re-anchoring: laid out again around a new anchor with the previous layout
// given, a cloud keeps its previous place (near, or its sector) while it lies within a margin
// m = hysteresisFraction * farFieldDistanceM of it: a near cloud stays near below D + m; a far
// cloud stays in its sector while its distance is within [inner - m, outer + m) (and >= D - m)
// and its azimuth within the bin widened by asin(m / D). A re-anchor moves the anchor by about
// reanchorFraction * D, which changes a cloud's distance by at most that and its azimuth by at
// most asin(that / D); with m at least that (default m = 2 * 5 % of D) one re-anchor moves no
// cloud out of its place, and clouds change sector only once they are a margin past their bin,
// instead of every sector changing membership at every re-anchor. Measured (FarFieldImpostors
// test, 4/8 cumulus to 50 km, 5,125 clouds, 48 sectors, 60 s at 80 m/s, 4 re-anchors): 75
// membership regenerations with the default margin against 192 (every sector, every re-anchor)
// without; about 1,000 sector regenerations in all (16.6 per second), which a budget of 2 per
// frame absorbs with no sector's error above 1.07 times the tolerance.
//
// When a sector's impostor is stale (decideSectorImpostor), in this order:
//   1. no capture yet;
//   2. membership changed (the sorted member ids differ from the capture's);
//   3. angular error: DESIGN.md's impostor rule applied to the sector: at capture remember the
//      near and far points of the members' bounds along the direction from the eye to the
//      sector's centre; the error is the angle between (eye -> near point) and (eye -> far
//      point) seen from the current eye (0 at capture); regenerate above toleranceDeg (default
//      0.125, SkyWorks). A lateral move x gives about x (1/near - 1/far) radians: 131 m for a
//      ring [20, 30] km at 0.125 degrees;
//   4. eye moved: the eye moved more than nearest * tol / halfWidth from the capture (nearest
//      the sector's nearest member distance, tol the tolerance and halfWidth half the sector's
//      azimuth width, radians). Rule 3 does not see a move straight toward the sector, which
//      scales it: moving x toward content at distance r scales it by x / r, so the sector's
//      edge (halfWidth from its centre) moves by (x / r) halfWidth; this keeps that within the
//      tolerance (222 m for 16 sectors at 20 km).
//
// So a far-field cloud is at least D - m - reanchorFraction D from the eye (17 km by default).
// Capturing a sector (rendering its members into one texture, as the pass renders one cloud's
// impostor) and its resolution (ImpostorRule's requiredImpostorResolution of the sector's
// bounding sphere) are the pass's.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace cloudlayer
{

/// Default distance (metres) beyond which clouds are far-field impostors: the effect plan's
/// farFieldDistanceM (EffectPlan.h, 20 km).
inline constexpr double DEFAULT_FAR_FIELD_DISTANCE_M = 20000.0;
/// Default sectors per ring: 22.5 degrees each.
inline constexpr int DEFAULT_FAR_FIELD_AZIMUTH_SECTORS = 16;
/// Default ratio of a ring's outer to inner distance: 1.5 (20-30-45-67.5 km).
inline constexpr double DEFAULT_FAR_FIELD_RING_RATIO = 1.5;
/// Default impostor tolerance (degrees): SkyWorks' 0.125.
inline constexpr double DEFAULT_FAR_FIELD_TOLERANCE_DEG = 0.125;
/// Default re-anchor fraction of farFieldDistanceM (1 km for 20 km): far-field clouds stay at
/// least 95 % of farFieldDistanceM from the eye.
inline constexpr double DEFAULT_FAR_FIELD_REANCHOR_FRACTION = 0.05;
/// Default membership margin as a fraction of farFieldDistanceM: twice the re-anchor fraction,
/// so that a re-anchor (plus a frame's overshoot) moves no cloud out of its place.
inline constexpr double DEFAULT_FAR_FIELD_HYSTERESIS_FRACTION = 0.1;

struct FarFieldSettings
{
  double farFieldDistanceM = DEFAULT_FAR_FIELD_DISTANCE_M; ///< metres, in [100, 1e6]
  int azimuthSectors = DEFAULT_FAR_FIELD_AZIMUTH_SECTORS;  ///< in [1, 360]
  double ringRatio = DEFAULT_FAR_FIELD_RING_RATIO;         ///< in [1.05, 100]
  int maxRings = 32;                                       ///< in [1, 1000]; farther -> last ring
  double toleranceDeg = DEFAULT_FAR_FIELD_TOLERANCE_DEG;   ///< in (0, 10]
  double reanchorFraction = DEFAULT_FAR_FIELD_REANCHOR_FRACTION;     ///< in (0, 0.5]
  double hysteresisFraction = DEFAULT_FAR_FIELD_HYSTERESIS_FRACTION; ///< in [0, 0.5]
};

/// Throws InputError naming the bad field (`error: far field: ringRatio: expected ...`).
void validateFarFieldSettings(const FarFieldSettings& settings);

/// A cloud as the far field sees it, in the render frame (x east, y north, z up; metres).
struct FarFieldCloud
{
  glm::dvec3 centreM{ 0.0 }; ///< its bounds' centre
  double radiusM = 0.0;      ///< its bounding radius (OrientedBox::boundingRadiusM), >= 0
  std::uint64_t id = 0;      ///< stable identity (e.g. the field's cell id), unique per group
  std::uint32_t group = 0;   ///< layer: clouds of different groups never share a sector
};

struct FarFieldSector
{
  std::uint32_t group = 0;
  int ring = 0;                         ///< 0 nearest
  int azimuth = 0;                      ///< azimuth bin, 0 from north clockwise
  std::vector<std::size_t> members;     ///< indices into the clouds, increasing
  std::vector<std::uint64_t> memberIds; ///< their ids, sorted
  glm::dvec3 centreM{ 0.0 };            ///< mean of the member centres
  double radiusM = 0.0;                 ///< bounding sphere around centreM
  double innerDistanceM = 0.0;          ///< the ring's inner horizontal distance
  double outerDistanceM = 0.0;          ///< the ring's outer one (infinity for the last ring)
  /// The smallest horizontal distance from the anchor of a member's sphere (metres, >= 1).
  double nearestDistanceM = 0.0;
};

/// Where a cloud was put: ring -1 (and azimuth 0) for a near cloud.
struct FarFieldPlace
{
  std::uint32_t group = 0;
  std::uint64_t id = 0;
  int ring = -1;
  int azimuth = 0;
};

struct FarFieldLayout
{
  glm::dvec3 anchorM{ 0.0 };
  std::vector<std::size_t> nearClouds; ///< drawn alone, increasing
  std::vector<FarFieldSector> sectors; ///< non-empty ones, by (group, ring, azimuth)
  std::vector<int> sectorOf;           ///< per cloud: index into sectors, -1 for near clouds
  std::vector<FarFieldPlace> places;   ///< per cloud: its place (what hysteresis reads)
  /// Draw items: near clouds plus sectors.
  std::size_t drawItems() const { return nearClouds.size() + sectors.size(); }
};

/// The layout of `clouds` around `anchorM` (render frame); with `previous` (the layout before
/// this re-anchor, clouds matched by (group, id)) the hysteresis above applies. Throws
/// InputError for bad settings, a non-finite anchor, or a cloud with a non-finite centre or a
/// negative radius.
FarFieldLayout layoutFarField(std::span<const FarFieldCloud> clouds,
  const glm::dvec3& anchorM,
  const FarFieldSettings& settings = {},
  const FarFieldLayout* previous = nullptr);

/// True when the eye is horizontally further than reanchorFraction * farFieldDistanceM from the
/// anchor (then lay the field out again around the eye).
bool needsFarFieldReanchor(const glm::dvec3& anchorM,
  const glm::dvec3& eyeM,
  const FarFieldSettings& settings = {});

/// What a sector impostor was captured with.
struct SectorCapture
{
  glm::dvec3 eyeM{ 0.0 };
  glm::dvec3 nearPointM{ 0.0 }; ///< nearest point of the members' bounds along the view
  glm::dvec3 farPointM{ 0.0 };  ///< farthest one
  std::vector<std::uint64_t> memberIds;
};

/// The capture of `sector` from `eyeM` (`clouds` as given to layoutFarField). The view is from
/// the eye to the sector's centre; near and far are the extremes of the members' spheres along
/// it.
SectorCapture captureSector(const FarFieldSector& sector,
  std::span<const FarFieldCloud> clouds,
  const glm::dvec3& eyeM);

enum class SectorVerdict
{
  Keep,
  NoCapture,
  MembershipChanged,
  AngularError,
  EyeMoved,
};

/// "keep", "no_capture", "membership_changed", "angular_error", "eye_moved".
std::string_view sectorVerdictName(SectorVerdict verdict);

struct SectorDecision
{
  SectorVerdict verdict = SectorVerdict::Keep;
  double angularErrorDeg = 0.0; ///< rule 3's angle now (0 without a capture)
  double movedM = 0.0;          ///< distance from the capture's eye
  double maxMoveM = 0.0;        ///< rule 4's limit for this sector
};

/// The decision for `sector` now, from its last capture (std::nullopt: none). Pure.
SectorDecision decideSectorImpostor(const std::optional<SectorCapture>& capture,
  const FarFieldSector& sector,
  const glm::dvec3& eyeM,
  const FarFieldSettings& settings = {});

} // namespace cloudlayer
