#include "cloudlayer/CloudStreaming.h"

#include <algorithm>
#include <limits>
#include <set>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

double nextStreamFade(double fade, bool leaving, int fadeFrames)
{
  if (fadeFrames < 1)
  {
    throw InputError("cloud streaming: fade frames: expected at least 1, found " +
      std::to_string(fadeFrames));
  }
  if (!(fade >= 0.0 && fade <= 1.0))
  {
    throw InputError(
      "cloud streaming: fade: expected a value in [0, 1], found " + std::to_string(fade));
  }
  const double step = 1.0 / double(fadeFrames);
  const double next = leaving ? fade - step : fade + step;
  // Snapped at the ends so that fadeFrames steps reach them despite the rounding of the sum.
  constexpr double SNAP = 1e-9;
  return next >= 1.0 - SNAP ? 1.0 : next <= SNAP ? 0.0 : next;
}

CloudKey cloudKey(const SceneCloud& cloud)
{
  return CloudKey{ cloud.layer, cloud.cloud.cellId };
}

CloudStreamUpdate streamSceneClouds(const std::vector<CloudField>& fields,
  const GeodeticPosition& aircraft,
  double timeS,
  const SceneCloudBudget& budget,
  const std::vector<CloudKey>& held,
  double keepRadiusFactor)
{
  validateSceneCloudBudget(budget);
  if (!(keepRadiusFactor >= 1.0 && keepRadiusFactor <= 4.0))
  {
    throw InputError("cloud streaming: keep radius factor: expected a value in [1, 4], found " +
      std::to_string(keepRadiusFactor));
  }
  SceneCloudBudget wide = budget;
  wide.drawRadiusM = budget.drawRadiusM * keepRadiusFactor;
  wide.maxClouds = std::numeric_limits<std::size_t>::max();
  // Sorted by distance, ties by (layer, cell).
  std::vector<SceneCloud> candidates = selectSceneClouds(fields, { aircraft }, timeS, wide);
  const std::set<CloudKey> heldSet(held.begin(), held.end());
  std::set<CloudKey> chosen;
  CloudStreamUpdate update;
  for (SceneCloud& c : candidates)
  {
    if (chosen.size() >= budget.maxClouds)
    {
      break;
    }
    const CloudKey key = cloudKey(c);
    const bool isHeld = heldSet.count(key) != 0;
    if (!isHeld && !(c.trackDistanceM <= budget.drawRadiusM))
    {
      continue;
    }
    chosen.insert(key);
    if (!isHeld)
    {
      update.add.push_back(std::move(c));
    }
  }
  for (const CloudKey& key : held)
  {
    if (chosen.count(key) == 0)
    {
      update.drop.push_back(key);
    }
  }
  update.heldAfter = chosen.size();
  return update;
}

} // namespace cloudlayer
