#pragma once
// When a cloud's impostor must be captured again (SkyWorks, Harris 2002; DESIGN.md §2
// "Impostors"). An impostor is the cloud rendered into a texture from one eye and drawn on a quad
// facing that eye for many frames. At capture the pass remembers the eye and the near and far
// points of the cloud's bounding sphere along the view direction (the line eye -> centre): seen
// from the capture eye the two points lie on one line, so the angle between (eye -> near) and
// (eye -> far) is zero. Seen from a moved eye the angle grows: it measures how much parallax the
// flat impostor lacks. The impostor is regenerated when
//  - there is no capture yet,
//  - its shading changed (a re-shade, another exposure: the caller's shading version rose),
//  - the required resolution rose above the captured one (the cloud came nearer or the view
//    narrowed), or
//  - the angular error exceeds the tolerance (default 0.125 degrees, SkyWorks).
// A resolution that fell is no reason: the captured texture is sharper than needed.
//
// The near/far angle alone is blind to a move along the line of sight (the two points stay on
// one ray, so the error stays 0 while the cloud's front grows faster than its back: flying at a
// cloud, the impostor captured 80 m further out differed from the splats by 3.9 levels mean at
// the switch distance, gl_cloud_layer_test). So the angular error used for the decision is the
// larger of that angle and the parallax error: the largest angle, over points of the bounding
// sphere (near, far, and eight points at 45 degrees between the view axis and the quad's axes),
// between where the point is seen from the current eye and where the impostor shows it (the
// point's capture ray met with the quad's plane through the centre, facing the capture eye).
// Both are 0 at the capture eye.
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

namespace cloudlayer
{

/// SkyWorks' angular error tolerance (degrees).
inline constexpr double DEFAULT_IMPOSTOR_TOLERANCE_DEG = 0.125;

/// What is remembered of an impostor's capture.
struct ImpostorCapture
{
  glm::dvec3 eye{ 0.0 };       ///< the capture eye (metres)
  glm::dvec3 nearPoint{ 0.0 }; ///< the bounds' point nearest the eye along eye -> centre
  glm::dvec3 farPoint{ 0.0 };  ///< the bounds' point farthest along that line
  glm::dvec3 centre{ 0.0 };    ///< the bounding sphere's centre (the quad's centre)
  double radiusM = 0.0;        ///< the bounding sphere's radius
  int resolution = 0;          ///< texture side (texels)
  std::uint64_t shadingVersion = 0; ///< the cloud's shading version at capture
};

/// The capture record of a cloud whose bounding sphere has centre `centre` and radius `radiusM`
/// (> 0), seen from `eye`: near and far points at centre -/+ radius along eye -> centre (an eye
/// at the centre uses +z as that direction). Throws InputError for a radius <= 0, a resolution
/// < 1 or a non-finite input.
ImpostorCapture makeImpostorCapture(const glm::dvec3& eye, const glm::dvec3& centre,
  double radiusM, int resolution, std::uint64_t shadingVersion);

/// The angle (degrees, in [0, 180]) between (eye -> nearPoint) and (eye -> farPoint) seen from
/// `eye`: 0 at the capture eye (and anywhere on the capture line in front of the near point),
/// growing as the eye moves across it. An eye on one of the points gives 180 (the worst).
double impostorAngularErrorDeg(const ImpostorCapture& capture, const glm::dvec3& eye);

/// The parallax error (degrees, in [0, 180]) of the impostor seen from `eye`, as described
/// above: 0 at the capture eye, growing as the eye moves across the capture line or along it.
/// An eye inside the sphere, or one for which a point lies behind it, gives 180.
double impostorParallaxErrorDeg(const ImpostorCapture& capture, const glm::dvec3& eye);

/// The texture side a cloud needs: its projected diameter in pixels,
/// (2 R / d) (H / 2) / tan(fovy / 2), for a bounding radius R (m), a distance d from the eye to
/// its centre (m), a viewport H pixels high and a vertical field of view fovy (degrees, in
/// (0, 180)), rounded up to a power of two and clamped to [minResolution, maxResolution] (both
/// powers of two, 1 <= min <= max). An eye within the sphere (d <= R) needs maxResolution.
/// Throws InputError for invalid input.
int requiredImpostorResolution(double radiusM, double distanceM, int viewportHeightPx,
  double fovyDeg, int minResolution, int maxResolution);

/// The smallest power of two >= `value` (value >= 1, at most 2^30); throws InputError otherwise.
int nextPowerOfTwo(double value);

enum class ImpostorReason
{
  Valid,          ///< keep: none of the reasons below
  NoCapture,      ///< there is no impostor yet
  ShadingChanged, ///< the cloud's shading version differs from the capture's
  ResolutionRose, ///< the required resolution exceeds the captured one
  AngularError,   ///< the angular error exceeds the tolerance
};

/// "valid", "no_capture", "shading_changed", "resolution_rose", "angular_error".
std::string_view impostorReasonName(ImpostorReason reason);

struct ImpostorDecision
{
  bool regenerate = false;
  ImpostorReason reason = ImpostorReason::Valid; ///< the first reason that applies, in the order
                                                 ///< of the enum
  /// max(impostorAngularErrorDeg, impostorParallaxErrorDeg) of the capture from the eye (0
  /// without a capture): what is compared with the tolerance.
  double angularErrorDeg = 0.0;
  /// How far past its limits the impostor is, for the budget (ImpostorBudget.h): 0 when valid,
  /// else the largest of error / tolerance, required / captured resolution and (for a shading
  /// change) 1; +infinity without a capture.
  double urgency = 0.0;
};

/// The decision for a cloud with `capture` (empty: none), seen from `eye`, needing
/// `requiredResolution` texels, at shading version `shadingVersion`, with the angular tolerance
/// `toleranceDeg` (> 0). Throws InputError for a tolerance <= 0 or not finite.
ImpostorDecision decideImpostor(const std::optional<ImpostorCapture>& capture,
  const glm::dvec3& eye, int requiredResolution, std::uint64_t shadingVersion,
  double toleranceDeg = DEFAULT_IMPOSTOR_TOLERANCE_DEG);

} // namespace cloudlayer
