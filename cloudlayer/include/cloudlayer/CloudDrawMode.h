#pragma once
// Fly-through (DESIGN.md §2): per cloud, draw an impostor or the particles directly (splats). An
// impostor is wrong when the camera is inside or near the cloud, so the choice is made from the
// signed distance from the camera to the cloud's own bounds (OrientedBox::signedDistance,
// negative inside; a stratus sheet is not a sphere), never from the near plane:
//  - an impostor cloud switches to splats when the distance falls below the switch distance
//    (default DEFAULT_SWITCH_DISTANCE_M = 200 m, FlightSegments.h);
//  - a splat cloud switches back only when the distance exceeds the switch distance plus the
//    hysteresis band, so a camera hovering about the switch distance does not flip-flop.
// The switch is cross-faded over a time (crossFadeWeight) so that it does not pop.
#include <string_view>

#include "cloudlayer/FlightSegments.h"

namespace cloudlayer
{

enum class CloudDrawMode
{
  Impostor,
  Splats,
};

/// "impostor", "splats".
std::string_view cloudDrawModeName(CloudDrawMode mode);

inline constexpr double DEFAULT_SWITCH_HYSTERESIS_M = 50.0;
/// Cross-fade time. Measured on a camera flying at a cloud (gl_cloud_layer_test, 80 m/s at 30
/// frames/s, llvmpipe; motion alone changes a frame by 0.59 levels mean as an impostor, 0.77 as
/// splats): the frame at the switch changes by 0.71 levels with an instant switch, by 0.41 with
/// this 0.5 s fade, which vtkCloudLayerPass blends linearly (w S + (1 - w) I in an offscreen
/// target). An earlier fade that scaled each splat's opacity by w (not a linear blend of the
/// cloud) measured worse than none (up to 1.24).
inline constexpr double DEFAULT_CROSS_FADE_SECONDS = 0.5;

struct DrawModeRule
{
  double switchDistanceM = DEFAULT_SWITCH_DISTANCE_M; ///< >= 0
  double hysteresisM = DEFAULT_SWITCH_HYSTERESIS_M;   ///< >= 0
};

/// The mode for a cloud at signed distance `signedDistanceM` (metres; <= 0 inside; +infinity
/// for no bounds) that was drawn as `previous` in the last frame: Splats when the distance is
/// below switchDistanceM, Impostor when it exceeds switchDistanceM + hysteresisM, `previous` in
/// between (and for NaN). Throws InputError for a negative or non-finite rule value.
CloudDrawMode chooseCloudDrawMode(
  double signedDistanceM, CloudDrawMode previous, const DrawModeRule& rule = {});

/// The weight of the new mode `secondsSinceSwitch` after a switch, over a cross-fade of
/// `fadeSeconds` (>= 0): a smoothstep from 0 to 1 (no sudden start or stop), 1 at and after the
/// end, 1 when fadeSeconds is 0 (no fade), 0 before the switch (negative time). The old mode is
/// drawn with 1 - weight. Throws InputError for a negative or non-finite fadeSeconds.
double crossFadeWeight(double secondsSinceSwitch, double fadeSeconds);

} // namespace cloudlayer
