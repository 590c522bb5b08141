#pragma once
// Soft depth (issue #7 item 2, "soft depth against terrain"; soft particles): a cloud fragment
// close in front of the opaque scene fades out over a distance instead of cutting a hard line
// where an impostor quad or a splat quad meets terrain or a mountain.
//
// With z_f the fragment's planar eye depth (metres along the view axis) and z_s the opaque
// scene's at the same pixel (the depth buffer, linearised: DepthPartitions.h depthFromWindow),
// the fragment's colour and alpha are multiplied by
//
//   w = clamp((z_s - z_f) / D, 0, 1)                                              (1)
//
// with D the fade distance: 0 where the cloud touches the surface, 1 at D or more in front of it
// (and where nothing opaque is behind: the cleared depth is the far plane). Fragments behind the
// surface are removed by the depth test anyway (w = 0 there too). Linear, so that the image
// changes across the contact line by at most (contribution of the cloud) / (pixels spanning D):
// the hard edge of D = 0 becomes a ramp. D = 0 turns the fade off (w = 1 in front, the hard
// edge). The shaders of integration/glsl/ evaluate (1) per fragment with the same depths.
//
// Resolution: z_s comes from the depth buffer, so it is no better than one depth step there
// (DepthPartitions.h (2): ~600 m at 100 km for [1 m, 200 km], ~1.3 m with partitions); D should
// be several steps of the partition the cloud is drawn in, else the ramp is quantised.

namespace cloudlayer
{

/// Default fade distance (metres): about the radius of a cumulus' particles near its base, a
/// few pixels of terrain at a few kilometres.
inline constexpr double DEFAULT_SOFT_DEPTH_DISTANCE_M = 100.0;
/// Largest fade distance accepted (metres).
inline constexpr double MAX_SOFT_DEPTH_DISTANCE_M = 1.0e4;

struct SoftDepthSettings
{
  double fadeDistanceM = DEFAULT_SOFT_DEPTH_DISTANCE_M; ///< D in (1), [0, 1e4]; 0 = off
};

/// Throws InputError (`error: soft depth: fadeDistanceM: expected ..., found ...`).
void validateSoftDepthSettings(const SoftDepthSettings& settings);

/// Weight (1) of a fragment at planar eye depth `fragmentDepthM` over an opaque scene at
/// `sceneDepthM` (both metres, finite). D = 0: 1 in front of or at the surface, 0 behind.
double softDepthWeight(double sceneDepthM, double fragmentDepthM, const SoftDepthSettings& settings);

} // namespace cloudlayer
