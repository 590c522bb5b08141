#pragma once
// The floating origin: the render frame that positions are handed to OpenGL in (float), kept
// centred near the camera as the aircraft flies so that float coordinates stay small.
//
// World positions live in ECEF (double, metres, WGS84; GeoFrame.h). The render frame is the
// east-north-up frame (x east, y north, z up; metres, float) of a GeoFrame at the current
// origin. When the camera goes further than the re-centre distance from the origin, the origin
// moves to the camera's geodetic position (height included, so re-centring never repeats at
// once). A float has 24 bits, so a coordinate c carries a rounding error of up to
// |c| * 2^-24: with the default 2 km, content within 1 km of the camera has |c| < 3 km and an
// error under 0.12 mm per axis; 500 km from a fixed origin the error reaches 15.6 mm per axis.
//
// With a pinned origin height (a scene whose z = 0 is its ground) the origin moves to the
// camera's latitude and longitude at that height instead, and the distance compared is the one
// from the origin to that point under (or over) the camera: re-centring never repeats at once
// either, and z stays the height above the pinned surface near the camera.
//
// Rebasing moves nothing: world positions are ECEF in double and never change; only their
// float render coordinates do. RenderRebase carries old render coordinates into the new frame
// for whatever a caller keeps in render coordinates (a camera, a cached transform).
#include <cstdint>
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "cloudlayer/GeoFrame.h"

namespace cloudlayer
{

/// Default distance (metres) from the origin beyond which the render frame re-centres.
inline constexpr double DEFAULT_RECENTRE_DISTANCE_M = 2000.0;
/// Largest accepted re-centre distance (metres): float spacing there is about 8 mm.
inline constexpr double MAX_RECENTRE_DISTANCE_M = 100000.0;

/// Whether to re-centre, and where.
struct RecentreDecision
{
  bool recentre = false;
  /// The camera's geodetic position when `recentre`, else the current origin (longitude
  /// normalised to [-180, 180)).
  GeodeticPosition newOrigin;
};

/// The pure decision: re-centre when the camera at ECEF `cameraEcefM` (metres) is further than
/// `recentreDistanceM` (metres, in (0, MAX_RECENTRE_DISTANCE_M]) from `origin`, in straight-line
/// ECEF distance; exactly at the distance does not re-centre. Throws InputError when `origin`
/// is out of range (GeoFrame.h), the camera position is not finite or its height is out of
/// range, or the distance is out of its range or NaN.
RecentreDecision decideRecentre(const GeodeticPosition& origin,
  const glm::dvec3& cameraEcefM,
  double recentreDistanceM = DEFAULT_RECENTRE_DISTANCE_M);

/// decideRecentre for an origin pinned at `pinnedHeightM` (metres, in the geodetic height
/// range): the camera's point at that height (its latitude and longitude) is compared with the
/// origin, and becomes the new origin when further than `recentreDistanceM`. Throws as
/// decideRecentre, and InputError for a pinned height out of range.
RecentreDecision decideRecentreAtHeight(const GeodeticPosition& origin,
  const glm::dvec3& cameraEcefM,
  double recentreDistanceM,
  double pinnedHeightM);

/// Carries render coordinates of the old frame into the new one: new = rotation * old +
/// translationM (double; metres).
struct RenderRebase
{
  glm::dmat3 rotation{ 1.0 };
  glm::dvec3 translationM{ 0.0 };

  glm::dvec3 applyToPoint(const glm::dvec3& oldRenderM) const;
  glm::dvec3 applyToDirection(const glm::dvec3& oldRender) const;
};

/// The render frame and its re-centring. Copyable; not thread-safe for concurrent update().
class FloatingOrigin
{
public:
  /// Starts at `origin`, re-centring beyond `recentreDistanceM` (metres, in
  /// (0, MAX_RECENTRE_DISTANCE_M]). Throws InputError when either is out of range.
  explicit FloatingOrigin(const GeodeticPosition& origin,
    double recentreDistanceM = DEFAULT_RECENTRE_DISTANCE_M);
  /// The same with the origin's height pinned at `origin.heightM` (decideRecentreAtHeight).
  static FloatingOrigin pinnedHeight(const GeodeticPosition& origin, double recentreDistanceM);

  /// The height every re-centre keeps, when pinned.
  const std::optional<double>& pinnedHeightM() const { return mPinnedHeightM; }

  /// The current render frame (its ENU frame).
  const GeoFrame& frame() const { return mFrame; }
  double recentreDistanceM() const { return mRecentreDistanceM; }
  /// How many times the frame has re-centred: a cache of render coordinates made at another
  /// count is stale.
  std::uint64_t rebaseCount() const { return mRebaseCount; }

  /// Once per frame, with the camera's ECEF position (metres): re-centres when decideRecentre
  /// says so and returns the old-to-new render transform, else returns nothing. Throws as
  /// decideRecentre (a non-finite camera is a caller's bug caught before it reaches the GPU).
  std::optional<RenderRebase> update(const glm::dvec3& cameraEcefM);

  /// Render coordinates (float, metres) of ECEF point `ecefM`: the ENU offset from the origin
  /// computed in double, then rounded once. Does not throw; NaN gives NaN.
  glm::vec3 toRender(const glm::dvec3& ecefM) const;
  /// ECEF position (double, metres) of render point `renderM`, computed in double.
  glm::dvec3 fromRender(const glm::vec3& renderM) const;
  /// An ECEF direction in render axes (float).
  glm::vec3 toRenderDirection(const glm::dvec3& ecef) const;
  /// A render-axes direction in ECEF.
  glm::dvec3 fromRenderDirection(const glm::vec3& render) const;

private:
  GeoFrame mFrame;
  double mRecentreDistanceM = DEFAULT_RECENTRE_DISTANCE_M;
  std::uint64_t mRebaseCount = 0;
  std::optional<double> mPinnedHeightM;
};

} // namespace cloudlayer
