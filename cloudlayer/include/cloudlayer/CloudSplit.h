#pragma once
// Objects in clouds (issue #7 item 4, DESIGN.md §2 "Objects in clouds", SkyWorks' split
// impostors): an aircraft inside a cloud's bounds splits that cloud at the object's distance
// along the view into a far part and a near part, drawn far part -> object -> near part. An
// impostor is one quad at one depth, so without the split an object inside a cloud is either
// wholly in front of the cloud or wholly behind it; splats cut hard edges where their quads go
// through the object's surface.
//
// The decisions, all in one frame (render coordinates: the clouds' bounds, their particles, the
// object's bounds and the eye):
//   1. which clouds hold the object: its box overlaps the cloud's box (separating axis test of
//      two oriented boxes: 15 axes; touching counts as overlapping) — `Inside` when all of the
//      object's corners are in the cloud's box, `Overlaps` otherwise. Both are split (an object
//      half in a cloud cuts through its particles just the same);
//   2. the split depth: the object's centre depth along the view direction (planar depth, as
//      the depth buffer measures it), with the object's depth extent [near, far] (its box
//      projected on the view direction) for the pass (e.g. to place each part's impostor quad);
//   3. the partition of one cloud's particles: particle k goes to the NEAR part when its centre
//      depth dot(c_k - eye, forward) < split depth, else to the FAR part. A particle straddling
//      the split (its quad reaching across it) goes by its centre: the split is then exact for
//      the particle's densest point, and each particle lands in exactly one part;
//   4. the draw order, back to front: every cloud (unsplit, keyed by its box centre's depth),
//      every split cloud's far part (keyed by the middle of [split, cloud's far depth]) and near
//      part (the middle of [cloud's near depth, split]), and the object (the split depth), by
//      decreasing key; ties: far part, then object, then near part, then cloud index. A far
//      part's key is >= the split depth and a near part's < it, so a split cloud is always drawn
//      far part -> object -> near part; a cloud in front of the object (not holding it) is drawn
//      after it and covers it (the object is hidden behind the cloud), one behind it before it.
//      With no object in any cloud nothing is split (the effect plan's "no split when no object
//      is in a cloud").
// One object per plan (the aircraft); several objects in one cloud would need more parts.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"

namespace cloudlayer
{

/// True when the two boxes share a point (separating axis theorem; touching counts).
bool orientedBoxesOverlap(const OrientedBox& a, const OrientedBox& b);

enum class ObjectInCloud
{
  Apart,    ///< the boxes do not meet
  Overlaps, ///< they meet, the object's box is not wholly in the cloud's
  Inside,   ///< every corner of the object's box is in the cloud's box
};

/// The relation of an object's box to a cloud's box.
ObjectInCloud objectInCloud(const OrientedBox& object, const OrientedBox& cloud);

/// Indices of the clouds whose boxes hold the object (Overlaps or Inside), increasing.
std::vector<std::size_t> cloudsHoldingObject(const OrientedBox& object,
  std::span<const OrientedBox> clouds);

/// A box's extent along a view: planar depths (metres) from the eye along a unit forward.
struct DepthExtent
{
  double nearM = 0.0;
  double centreM = 0.0;
  double farM = 0.0;
};

/// The box projected on the view direction: centre depth +- sum_i |axis_i . forward| h_i.
/// `forward` must be a unit vector.
DepthExtent depthExtent(const OrientedBox& box, const glm::dvec3& eye, const glm::dvec3& forward);

/// A cloud's particles split for an object: indices (increasing) into its Particles.
struct CloudSplitParts
{
  std::vector<std::uint32_t> far;  ///< centre depth >= split depth: drawn before the object
  std::vector<std::uint32_t> near; ///< centre depth < split depth: drawn after it
};

/// Partitions `particles` (render coordinates) at `splitDepthM` along unit `forward` from
/// `eye` (rule 3 above). Every particle lands in exactly one part.
CloudSplitParts splitCloudParticles(const Particles& particles,
  const glm::dvec3& eye,
  const glm::dvec3& forward,
  double splitDepthM);

enum class SplitDrawKind
{
  Cloud,    ///< a whole cloud (not split)
  FarPart,  ///< a split cloud's far part
  Object,   ///< the object
  NearPart, ///< a split cloud's near part
};

struct SplitDrawItem
{
  SplitDrawKind kind = SplitDrawKind::Cloud;
  std::size_t cloud = 0; ///< index into the clouds (unused for Object)
  double keyM = 0.0;     ///< the sort depth (rule 4)
};

struct CloudSplitPlan
{
  std::vector<std::size_t> splitClouds; ///< clouds holding the object, increasing
  double splitDepthM = 0.0;             ///< the object's centre depth
  DepthExtent object;                   ///< the object's depth extent
  std::vector<SplitDrawItem> order;     ///< back to front (rule 4)
};

/// The plan for one object among clouds seen from `eye` along `forward` (any non-zero length;
/// normalised here). Throws InputError for a zero or non-finite forward or eye.
CloudSplitPlan planCloudSplit(const OrientedBox& object,
  std::span<const OrientedBox> clouds,
  const glm::dvec3& eye,
  const glm::dvec3& forward);

} // namespace cloudlayer
