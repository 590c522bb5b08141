#pragma once
// Cloud streaming: the clouds of a scene chosen around the aircraft as it flies (issue #5 item
// 2), instead of once along the whole track. Each time the aircraft has moved far enough the
// scene asks which clouds it should hold now: cells whose cloud comes within the draw radius
// enter, clouds beyond the keep radius (a little larger, so that a cloud at the edge does not
// come and go with every step) leave, and the nearest budget.maxClouds of them are held. A
// cloud is its field's cell (CloudField.h: seeded per cell), so a cell that enters again gives
// the same cloud. Entering and leaving clouds fade in and out over DEFAULT_STREAM_FADE_FRAMES
// frames (nextStreamFade), so that the picture does not pop.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cloudlayer/CloudField.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/SceneClouds.h"

namespace cloudlayer
{

/// The keep radius over the draw radius (hysteresis): a cloud entered within the draw radius
/// leaves only beyond 1.25 times it.
inline constexpr double DEFAULT_KEEP_RADIUS_FACTOR = 1.25;
/// How far (metres) the aircraft moves between two streaming updates, by default: a tenth of
/// the default draw radius, so a cloud enters within 1.5 km of the radius.
inline constexpr double DEFAULT_STREAM_STEP_M = 1500.0;

/// Frames over which a streamed cloud fades in when it enters and out when it leaves (1 s at
/// 30 frames a second): a cloud that appears or vanishes at once is a pop the eye catches.
inline constexpr int DEFAULT_STREAM_FADE_FRAMES = 30;

/// The fade of a streamed cloud one frame later: up by 1 / fadeFrames while it is held, down
/// while it is leaving, clamped to [0, 1] (within 1e-9 of an end: that end, so that fadeFrames
/// steps reach it; a leaving cloud at 0 is removed). Throws InputError
/// for fadeFrames < 1 or a fade outside [0, 1].
double nextStreamFade(double fade, bool leaving, int fadeFrames = DEFAULT_STREAM_FADE_FRAMES);

/// A cloud's identity in a scene: its layer (index into the fields) and its cell.
struct CloudKey
{
  std::size_t layer = 0;
  std::int64_t cellId = 0;
  auto operator<=>(const CloudKey&) const = default;
};

CloudKey cloudKey(const SceneCloud& cloud);

/// What the scene should change.
struct CloudStreamUpdate
{
  std::vector<CloudKey> drop;  ///< held clouds that leave (in the order of `held`)
  std::vector<SceneCloud> add; ///< clouds that enter, nearest first (ties: layer, cell)
  std::size_t heldAfter = 0;   ///< how many the scene holds after the change
};

/// The change from `held` (the clouds the scene holds now, distinct keys) for an aircraft at
/// `aircraft`, at field time `timeS`: the candidates are the clouds within keepRadiusFactor *
/// budget.drawRadiusM of the aircraft (straight-line ECEF distance from the base centre,
/// selectSceneClouds with a one-point track); a held cloud among them stays, another enters when
/// within budget.drawRadiusM; of those the nearest budget.maxClouds are held (ties: layer, cell).
/// Deterministic: the same inputs give the same change. Throws InputError for a bad budget or a
/// keep factor not in [1, 4].
CloudStreamUpdate streamSceneClouds(const std::vector<CloudField>& fields,
  const GeodeticPosition& aircraft,
  double timeS,
  const SceneCloudBudget& budget,
  const std::vector<CloudKey>& held,
  double keepRadiusFactor = DEFAULT_KEEP_RADIUS_FACTOR);

} // namespace cloudlayer
