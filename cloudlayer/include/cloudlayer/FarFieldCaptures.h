#pragma once
// Which far-field sector impostors (FarFieldImpostors.h) the cloud pass captures this frame, and
// how urgently (issue #7 item 5; DESIGN.md §2 "Scale").
//
// A sector's request, from decideSectorImpostor and what the pass knows besides (makeSectorRequest):
//  - mandatory: the sector has no capture, its membership changed, or its capture cannot be shown
//    at the pass's exposure any more (ImpostorExposure.h). Its old texture, if any, is wrong (a
//    cloud drawn twice or missing), and the only fallback, splatting its members into the frame,
//    costs about what capturing them does (the same particles through the same splat shader,
//    into a texture of about the sector's size on screen). So every mandatory request is served
//    this frame, whatever the budget: this is what removes the far field's first-frames storm
//    (hundreds of clouds splatted while their own first captures wait for the budget).
//  - stale (a capture that can still be drawn while it waits): its urgency is the largest of the
//    angular error / tolerance (rule 3), the move / its limit (rule 4), the required / captured
//    resolution (a sector grown on screen) and 1 for a shading change of a member (its shading
//    versions' sum differs from the capture's); 0 and no request when none applies.
// chooseSectorCaptures serves every mandatory request (in sector order), then the stale ones by
// decreasing urgency (ties by sector index) while their pixel cost (resolution^2, as
// ImpostorBudget.h) fits in what is left of the budget, stopping at the first that does not fit
// (no starving a large urgent capture behind small ones). When no mandatory request was served
// the first stale one is always served (progress, as ImpostorBudget.h). The pixels spent are
// returned so that the near clouds' captures share the frame's budget with what is left.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/FarFieldImpostors.h"

namespace cloudlayer
{

/// How a sector is framed from an eye: the view (forward to the sector's centre, right and up
/// from the caller's up hint) and the tangent bounds of its members' spheres in that view (an
/// asymmetric frustum: the members of a sector of a cloud layer fill a thin band of its bounding
/// sphere, so a frustum fitted to them spends the capture's texels, and the quad's fill in the
/// frame, on the clouds, not on the sphere's empty sky: about 25 x 3 degrees for a 22.5 degree
/// sector 10-15 km away seen from above the layer, against the sphere's 40 x 40).
/// A point at view tangents (tx, ty) lies on the quad at centre + distance (tx right + ty up).
struct SectorFraming
{
  glm::dvec3 forward{ 0.0, 1.0, 0.0 };
  glm::dvec3 right{ 1.0, 0.0, 0.0 };
  glm::dvec3 up{ 0.0, 0.0, 1.0 };
  double distanceM = 0.0; ///< eye to the sector's centre (the quad's plane)
  double minTanX = 0.0, maxTanX = 0.0, minTanY = 0.0, maxTanY = 0.0;
  double nearM = 0.0, farM = 0.0; ///< the members' extent along forward (near >= 1e-3 distance)
};

/// The framing of `sector` (members from `clouds`) from `eyeM` with `upHint` (a different one
/// is chosen when it is parallel to the view). Throws InputError when the eye is within 1.05
/// times the sector's radius of its centre (no frustum frames it) or a member sphere holds the
/// eye.
SectorFraming frameSector(const FarFieldSector& sector, std::span<const FarFieldCloud> clouds,
  const glm::dvec3& eyeM, const glm::dvec3& upHint);

/// The capture's texture side: the framing's larger extent on screen in pixels (a viewport of
/// `viewportHeightPx` at vertical field of view `fovyDeg`), rounded up to a power of two and
/// clamped to [minResolution, maxResolution].
int sectorResolution(const SectorFraming& framing, int viewportHeightPx, double fovyDeg,
  int minResolution, int maxResolution);

/// The capture's rendered size (texels): each side the framing's extent on screen along it,
/// rounded up to a power of two and clamped to [minResolution, maxResolution]. The capture
/// renders into the lower-left width x height corner of a square texture of side
/// max(width, height) (sectorResolution): a band of clouds 25 x 3 degrees needs a short, wide
/// rectangle, and rendering it stretched over the whole square would multiply every
/// particle's fill by the aspect ratio (measured: frame-1 captures 4x as slow as the same
/// clouds' own impostors before this).
struct SectorCaptureSize
{
  int width = 1;
  int height = 1;
};

/// As sectorResolution, per side. Throws as sectorResolution.
SectorCaptureSize sectorCaptureSize(const SectorFraming& framing, int viewportHeightPx,
  double fovyDeg, int minResolution, int maxResolution);

struct SectorRequest
{
  std::size_t sector = 0; ///< the caller's sector index
  int resolution = 0;     ///< texture side of the capture (>= 1)
  double urgency = 0.0;   ///< +infinity for a mandatory request
  bool mandatory = false; ///< served whatever the budget
};

/// What the pass knows about a sector besides decideSectorImpostor's verdict.
struct SectorState
{
  int capturedResolution = 0;          ///< 0: no capture
  int requiredResolution = 1;          ///< ImpostorRule.h's requiredImpostorResolution, >= 1
  bool shadingChanged = false;         ///< a member's shading changed since the capture
  bool drawableAtThisExposure = true;  ///< ImpostorExposure.h's impostorExposureScale had a value
};

/// The request for sector `sector` (std::nullopt: its capture is kept). Throws InputError for a
/// required resolution < 1 or a negative captured one.
std::optional<SectorRequest> makeSectorRequest(std::size_t sector, const SectorDecision& decision,
  const SectorState& state, const FarFieldSettings& settings);

struct SectorCaptureChoice
{
  std::vector<std::size_t> served; ///< indices into the requests, in capture order
  std::uint64_t pixels = 0;        ///< their pixel cost, resolution^2 summed
};

/// The requests served this frame (rules above). Throws InputError for a resolution < 1 or an
/// urgency that is negative or NaN.
SectorCaptureChoice chooseSectorCaptures(
  std::span<const SectorRequest> requests, std::uint64_t pixelBudget);

} // namespace cloudlayer
