#pragma once
// The order splats are drawn in (pass 2, DESIGN.md §2): back to front from the eye, and when
// that order must be recomputed. Sorting is by distance from the eye, the order compositeSplats
// uses, so the GL splats and the CPU reference composite the same sequence. Re-sorting every frame
// is wasted work for a slowly moving eye, so the order is kept until the view turns or the eye
// moves enough (SkyWorks, Harris 2002: cos < 0.8 or 10 units). A distance order does not change
// when the eye only turns; the turn trigger is kept as SkyWorks has it (its key was the depth along
// the view) and costs one sort per large turn.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace cloudlayer
{

/// Particle indices ordered back to front: decreasing distance from `eye` (metres, the frame of
/// `centres`), ties by increasing index, so that the order is deterministic.
std::vector<std::uint32_t> backToFrontOrder(
  std::span<const glm::vec3> centres, const glm::dvec3& eye);

/// Where the eye was, and where it looked, when the particles were last sorted.
struct SortViewpoint
{
  glm::dvec3 eye{ 0.0 };           ///< metres
  glm::dvec3 viewDirection{ 0.0, 1.0, 0.0 }; ///< any finite non-zero vector (normalised here)
};

/// When a kept order goes stale.
struct ResortRule
{
  /// Re-sort when the cosine between the view direction at the last sort and now falls below
  /// this, in [-1, 1]. Default 0.8 (about 37 degrees; SkyWorks).
  double minViewCosine = 0.8;
  /// Re-sort when the eye has moved more than this (metres), >= 0. Default 10 m (SkyWorks: 10
  /// units).
  double maxEyeMoveM = 10.0;
};

/// True when particles sorted at `last` must be sorted again for the viewpoint `now`: there was
/// no sort yet (`last` empty), the view turned past the rule's cosine, the eye moved more than the
/// rule's distance, or a view direction is zero or not finite (sorting is never wrong, so invalid
/// input asks for it). Pure; the caller keeps `last`.
bool needsResort(const std::optional<SortViewpoint>& last, const SortViewpoint& now,
  const ResortRule& rule = {});

} // namespace cloudlayer
