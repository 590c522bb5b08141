#pragma once
// Depth partitions (issue #7 item 6): how clouds 100 km away are ordered against terrain and
// against each other with a near plane of about 1 m.
//
// The depth buffer: a standard OpenGL perspective projection with near n and far f and
// glDepthRange(0, 1) stores, for a point at planar eye depth z (metres along the view axis),
//
//   w(z) = f (z - n) / ((f - n) z)          in [0, 1]                          (1)
//
// quantised to D = round(w (2^b - 1)) in a b-bit fixed-point buffer (b = 24 here: the usual
// depth attachment, and what VTK asks for). Inverting (1), the depth interval one step of D
// spans at z is
//
//   dz(z) = z^2 (f - n) / (f n (2^b - 1))  ~  z^2 / (n 2^b)  for f >> n        (2)
//
// (first order in the step: the exact spacing of the two representable depths around z differs
// from (2) by a factor within 1 +- 2 dz / z). With n = 1 m and f = 200 km, dz is 596 m at 100 km:
// a cloud at 100 km and terrain 200 m in front of it get the same depth, or differ by one step.
//
// The decision: split [near, far] into partitions [n_i, f_i], each drawn with its own clipping
// range (its own projection), farthest first, the depth buffer cleared between them (an item of
// a nearer partition is in front of everything of a farther one by construction). By (2) the
// relative resolution dz / z is largest at z = f_i, where it is (f_i - n_i) / (n_i (2^b - 1)),
// so a partition meets a relative tolerance eps everywhere in it when
//
//   f_i / n_i <= R = 1 + eps (2^b - 1)                                          (3)
//
// (eps = 0.1 %: R = 16,778). computeDepthPartitions takes the fewest partitions that (3)
// allows, k = ceil(ln(far / near) / ln R), with equal ratios (far / near)^(1/k), which makes the
// worst resolution as small as k partitions can: [1 m, 200 km] at 0.1 % needs 2 partitions,
// [1, 447 m] and [447 m, 200 km], and resolves at worst 2.7e-5 z (at each partition's far end:
// 5.3 m at 200 km; 1.3 m at 100 km, where a cloud and terrain 200 m nearer or farther are 150
// depth steps apart).
//
// Items (a cloud's bounds, a terrain tile) have a depth extent [nearM, farM] along the view:
//   - opaque items (terrain) go into every partition their extent overlaps and are drawn in
//     each, clipped by its planes (each piece is drawn once; the planes of neighbours coincide);
//   - translucent items (clouds: an impostor quad is drawn at one depth, a splat at its centre's
//     depth; cutting one at a clipping plane would show the cut) go into exactly one partition:
//     the one holding their reference depth (the impostor quad's depth, or the cloud's centre
//     depth). So that few clouds straddle a boundary, each boundary that cuts a translucent
//     item's extent moves to that item's near or far depth when (3) still holds for both
//     partitions beside it (the equal-ratio split leaves room: sqrt(2e5) = 447 << R). An item
//     still cut is reported `clipped` (its splats beyond the partition's planes are lost).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"

namespace cloudlayer
{

/// Depth buffer bits assumed by default (a 24-bit depth attachment).
inline constexpr int DEFAULT_DEPTH_BITS = 24;
/// Default relative depth tolerance: 0.1 % of the distance (100 m at 100 km).
inline constexpr double DEFAULT_DEPTH_RELATIVE_TOLERANCE = 1e-3;
/// Default near plane (metres): an aircraft's cockpit.
inline constexpr double DEFAULT_DEPTH_NEAR_M = 1.0;
/// Default far plane (metres): clouds and terrain to 200 km.
inline constexpr double DEFAULT_DEPTH_FAR_M = 200000.0;

/// Window depth (1) of planar eye depth `zM` for the clipping range [nearM, farM]
/// (0 < nearM < farM; z outside the range gives a w outside [0, 1]).
double windowDepth(double zM, double nearM, double farM);
/// The planar eye depth of window depth `w` (the inverse of windowDepth).
double depthFromWindow(double w, double nearM, double farM);
/// round(w (2^bits - 1)) for z in [near, far]; bits in [8, 32].
std::uint32_t quantizedDepth(double zM, double nearM, double farM, int bits = DEFAULT_DEPTH_BITS);
/// Formula (2): the depth interval (metres) of one step of a `bits`-bit buffer at `zM`.
double depthResolutionM(double zM, double nearM, double farM, int bits = DEFAULT_DEPTH_BITS);
/// Formula (3): the largest far / near ratio of one partition for a relative tolerance.
double maxPartitionRatio(double relativeTolerance, int bits = DEFAULT_DEPTH_BITS);

struct DepthPartitionSettings
{
  double nearM = DEFAULT_DEPTH_NEAR_M;                         ///< metres, > 0, finite
  double farM = DEFAULT_DEPTH_FAR_M;                           ///< metres, > nearM, finite
  double relativeTolerance = DEFAULT_DEPTH_RELATIVE_TOLERANCE; ///< in [1e-7, 1]
  int bits = DEFAULT_DEPTH_BITS;                               ///< in [8, 32]
  std::size_t maxPartitions = 8; ///< in [1, 64]; more needed -> InputError
};

/// Throws InputError naming the bad field (`error: depth partitions: nearM: expected ...`).
void validateDepthPartitionSettings(const DepthPartitionSettings& settings);

/// An item's depth extent along the view (planar depths, metres).
struct DepthItem
{
  double nearM = 0.0;
  double farM = 0.0;
  double referenceM = 0.0; ///< translucent: the depth it is drawn at (in [nearM, farM])
  bool translucent = false;
};

/// The depth item of a box (a cloud's bounds, a terrain tile's) seen from `eye` along unit
/// `forward`: its extent centre +- sum_i |axis_i . forward| h_i; the reference depth is the
/// centre's (where a cloud's impostor quad goes). A box around the eye has nearM < 0.
DepthItem depthItemForBox(const OrientedBox& box,
  const glm::dvec3& eye,
  const glm::dvec3& forward,
  bool translucent);

/// One partition: its clipping range.
struct DepthPartition
{
  double nearM = 0.0;
  double farM = 0.0;
};

/// Partitions of [settings.nearM, settings.farM], nearest first, adjacent (far_i = near_{i+1}),
/// each within (3), boundaries moved off the translucent items' extents where (3) allows (see
/// above). Items are those of the frame (others are ignored for the boundaries). Throws
/// InputError for bad settings or when more than maxPartitions would be needed.
std::vector<DepthPartition> computeDepthPartitions(const DepthPartitionSettings& settings,
  std::span<const DepthItem> items = {});

/// Where an item goes: partitions first..last (inclusive; first == last for a translucent
/// item), `clipped` when its extent is not wholly inside them (a translucent item crossing a
/// boundary, or any item beyond the outer planes). `visible` false when it lies wholly outside
/// [near, far] (then first and last are 0 and meaningless).
struct DepthAssignment
{
  std::size_t first = 0;
  std::size_t last = 0;
  bool clipped = false;
  bool visible = true;
};

/// The partitions for `item` (partitions as computeDepthPartitions makes them, non-empty).
DepthAssignment assignDepthItem(std::span<const DepthPartition> partitions, const DepthItem& item);

} // namespace cloudlayer
