#pragma once
// Split impostors (issue #7 item 4, DESIGN.md §2 "Objects in clouds"): a cloud drawn as an
// impostor that holds an object (CloudSplit.h: objectInCloud / cloudsHoldingObject) is drawn as
// two impostors instead of one, each captured from its own particles (splitCloudParticles) from
// the same eye with the same frustum as the whole cloud's impostor (ImpostorRule.h):
//  - the split plane: perpendicular to the capture axis (capture eye -> the cloud's bounding
//    sphere centre), through the object's centre; the far part holds the particles whose centre
//    depth along that axis is >= the plane's, the near part the others;
//  - the quads: both in planes perpendicular to the capture axis, so from the capture eye each
//    shows its texture exactly as the whole cloud's quad would (a plane at distance t cut by the
//    capture frustum, half size t tan(half angle)); the far part's quad lies just behind the
//    object's box (its depth extent along the axis plus a margin), the near part's just in front
//    of it. The opaque object is in the depth buffer before the clouds are drawn, so the depth
//    test hides the far part where the object is and the near part veils it. The distances are
//    recomputed every frame from the object's current box (no capture needed to follow it);
//    a box entirely on the eye's side of a plane is, seen from any eye on that side, in front
//    of the plane along every ray (the half space is convex), and likewise behind it.
//  - staleness: as for the whole cloud (decideImpostor: no capture, shading, resolution,
//    angular error), and also when the object's centre has moved more than the split tolerance
//    off the captured split plane (particles near the plane would be in the wrong part).
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudSplit.h"
#include "cloudlayer/ImpostorRule.h"

namespace cloudlayer
{

/// How far (metres) the object's centre may move off the captured split plane before the parts
/// are captured again. 5 m: a particle of the builders' cumulus is tens of metres across (the
/// 1,500-particle cumulus humilis of gl_split_impostors_test: radius median 48 m, min 12.5 m),
/// so a particle centre that crossed the plane by less than this lies mostly on the side it
/// was put on; an aircraft at
/// 80 m/s moves 2.7 m a frame at 30 Hz, so a recapture at most every second frame when it flies
/// straight along the view through a still cloud.
inline constexpr double DEFAULT_SPLIT_TOLERANCE_M = 5.0;

/// The axis-aligned box [lo, hi] (e.g. a VTK prop's world bounds) as an OrientedBox. Throws
/// InputError for a non-finite corner or hi < lo on an axis.
OrientedBox axisAlignedBox(const glm::dvec3& lo, const glm::dvec3& hi);

/// The split plane of a cloud for an object, seen from `eye`: the unit capture axis (eye ->
/// `cloudCentre`), the object's centre depth along it and the object's depth extent along it.
struct SplitPlane
{
  glm::dvec3 axis{ 0.0, 0.0, 1.0 };
  double depthM = 0.0;
  DepthExtent object;
};

/// Throws InputError for a non-finite input or an eye at the cloud's centre.
SplitPlane splitPlaneFor(const glm::dvec3& eye,
  const glm::dvec3& cloudCentre,
  const OrientedBox& object);

/// What is remembered of a split capture: the whole cloud's capture record (eye, sphere,
/// resolution, shading version) and the split plane it was cut at.
struct SplitImpostorCapture
{
  ImpostorCapture capture;
  glm::dvec3 axis{ 0.0, 0.0, 1.0 }; ///< unit, capture eye -> centre
  double splitDepthM = 0.0;         ///< the plane's depth along axis from the capture eye
};

/// The distance (metres, >= 0) of the object's centre from the captured split plane.
double splitPlaneOffsetM(const SplitImpostorCapture& capture, const OrientedBox& object);

enum class SplitReason
{
  Valid,      ///< keep
  Impostor,   ///< the whole-cloud rule says regenerate (see `impostor.reason`)
  SplitMoved, ///< the object moved more than the tolerance off the split plane
};

struct SplitImpostorDecision
{
  bool regenerate = false;
  SplitReason reason = SplitReason::Valid; ///< the first that applies, in the enum's order
  ImpostorDecision impostor;               ///< decideImpostor on the capture record
  double splitOffsetM = 0.0;               ///< splitPlaneOffsetM (0 without a capture)
};

/// Whether the split parts of a cloud must be captured again: decideImpostor's reasons on
/// `capture->capture` (with `requiredResolution`, `shadingVersion`, `toleranceDeg`), then the
/// split plane offset against `splitToleranceM` (>= 0; an offset equal to it keeps). Throws
/// InputError for a bad tolerance.
SplitImpostorDecision decideSplitImpostor(const std::optional<SplitImpostorCapture>& capture,
  const glm::dvec3& eye,
  int requiredResolution,
  std::uint64_t shadingVersion,
  double toleranceDeg,
  const OrientedBox& object,
  double splitToleranceM);

/// Where the two quads lie, as distances along the capture axis from the capture eye (metres).
struct SplitQuadDistances
{
  double farM = 0.0;  ///< the far part's quad: behind the object's box
  double nearM = 0.0; ///< the near part's quad: in front of it (or `minAheadM` ahead of the eye)
  bool nearClamped = false; ///< the box reaches closer than minAheadM to the eye: the near
                            ///< quad could not be put in front of all of it
};

/// The quads' distances for the object's current box seen from the current `eye`: far = the
/// box's far depth along the axis + margin, near = its near depth - margin, with margin = 1e-3
/// of the box's far depth (at least 1 mm; above the depth buffer's resolution there for the
/// near planes the pass is used with), near at least `minAheadM` (> 0, e.g. the camera's near
/// clipping distance) ahead of the eye along the axis, far at least near + margin.
SplitQuadDistances splitQuadDistances(const SplitImpostorCapture& capture,
  const OrientedBox& object,
  const glm::dvec3& eye,
  double minAheadM);

} // namespace cloudlayer
