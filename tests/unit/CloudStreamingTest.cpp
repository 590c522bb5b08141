// Cloud streaming (CloudStreaming.h): clouds chosen around the aircraft as it flies, bounded in
// number, the same cloud for the same cell when the aircraft comes back, and the hysteresis.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudStreaming.h"
#include "cloudlayer/Errors.h"

namespace
{
using namespace cloudlayer;

GeodeticPosition travel(const GeodeticPosition& from, double azimuthDeg, double distanceM)
{
  GeodeticPosition to = from;
  GeographicLib::Geodesic::WGS84().Direct(
    from.latitudeDeg, from.longitudeDeg, azimuthDeg, distanceM, to.latitudeDeg, to.longitudeDeg);
  return to;
}

// Scattered cumulus everywhere around the aircraft (the scenes' `Everywhere` layers).
std::vector<CloudField> everywhereCumulus()
{
  CloudFieldLayer layer;
  layer.type = CloudType::CumulusMediocris;
  layer.coverage = 3.5 / 8.0;
  layer.baseMslM = 1200.0;
  layer.topMslM = 2200.0;
  layer.region = AroundObserver{ EVERYWHERE_REGION_RADIUS_M };
  layer.seed = 17;
  return { CloudField(layer) };
}

// Applies a change to the held set, keyed, keeping the clouds.
void apply(std::map<CloudKey, SceneCloud>& held, const CloudStreamUpdate& change)
{
  for (const CloudKey& k : change.drop)
  {
    ASSERT_EQ(held.erase(k), 1u);
  }
  for (const SceneCloud& c : change.add)
  {
    ASSERT_TRUE(held.emplace(cloudKey(c), c).second) << "added twice";
  }
  ASSERT_EQ(held.size(), change.heldAfter);
}

std::vector<CloudKey> keys(const std::map<CloudKey, SceneCloud>& held)
{
  std::vector<CloudKey> out;
  for (const auto& [k, c] : held)
  {
    (void)c;
    out.push_back(k);
  }
  return out;
}
} // namespace

// A 500 km flight (1.5 km streaming steps, DEFAULT_STREAM_STEP_M) across the antimeridian at 60 N
// and over the north pole at 1,500 m: the held count never exceeds maxClouds (24) and is never 0
// after the start (scattered cumulus: hundreds of clouds within 15 km); every held cloud lies
// within the keep radius; clouds enter and leave all along (far more enter in total than can be
// held: the field goes all the way). Flying back over the first 30 km, the clouds met again are
// the same clouds: same cell, same base position (to 1 mm) and the same particles when built.
TEST(CloudStreaming, BoundedAlongA500KmFlightAndTheSameCellGivesTheSameCloud)
{
  const auto fields = everywhereCumulus();
  const SceneCloudBudget budget; // 15 km, 24 clouds
  for (const auto& [start, azimuth] :
    { std::pair{ GeodeticPosition{ 60.0, 178.5, 1500.0 }, 90.0 },
      std::pair{ GeodeticPosition{ 88.0, 10.0, 1500.0 }, 0.0 } })
  {
    SCOPED_TRACE(testing::Message() << "start " << start.latitudeDeg << " " << start.longitudeDeg);
    std::map<CloudKey, SceneCloud> held;
    std::map<CloudKey, SceneCloud> firstSeen;
    std::size_t added = 0;
    std::size_t dropped = 0;
    std::size_t peak = 0;
    const double step = DEFAULT_STREAM_STEP_M;
    const int steps = int(500000.0 / step);
    for (int i = 0; i <= steps; ++i)
    {
      const GeodeticPosition at = travel(start, azimuth, i * step);
      const CloudStreamUpdate change = streamSceneClouds(fields, at, 0.0, budget, keys(held));
      apply(held, change);
      added += change.add.size();
      dropped += change.drop.size();
      peak = std::max(peak, held.size());
      ASSERT_GE(held.size(), 1u) << "step " << i;
      ASSERT_LE(held.size(), budget.maxClouds) << "step " << i;
      const glm::dvec3 atEcef = geodeticToEcef(at);
      for (const auto& [k, c] : held)
      {
        ASSERT_LE(glm::length(c.cloud.ecefM - atEcef),
          budget.drawRadiusM * DEFAULT_KEEP_RADIUS_FACTOR + 1e-6);
        firstSeen.emplace(k, c);
      }
    }
    EXPECT_EQ(peak, budget.maxClouds);
    EXPECT_GT(added, 10 * budget.maxClouds); // clouds all along, not only near the start
    EXPECT_EQ(added - dropped, held.size());
    // Back over the start: the same cells give the same clouds.
    held.clear();
    std::size_t revisited = 0;
    for (int i = 20; i >= 0; --i)
    {
      const GeodeticPosition at = travel(start, azimuth, i * step);
      const CloudStreamUpdate change = streamSceneClouds(fields, at, 0.0, budget, keys(held));
      apply(held, change);
      for (const SceneCloud& c : change.add)
      {
        const auto it = firstSeen.find(cloudKey(c));
        if (it == firstSeen.end())
        {
          continue; // a cell the outbound flight did not hold (the count cut it)
        }
        ++revisited;
        EXPECT_LT(glm::length(c.cloud.ecefM - it->second.cloud.ecefM), 1e-3);
        EXPECT_EQ(c.cloud.build.seed, it->second.cloud.build.seed);
        EXPECT_DOUBLE_EQ(c.cloud.yawDeg, it->second.cloud.yawDeg);
        if (revisited <= 3)
        {
          CloudBuildOptions a = c.cloud.build;
          CloudBuildOptions b = it->second.cloud.build;
          a.particleCount = b.particleCount = 200;
          const Particles pa = buildCloud(a);
          const Particles pb = buildCloud(b);
          ASSERT_EQ(pa.size(), pb.size());
          for (std::size_t k = 0; k < pa.size(); ++k)
          {
            ASSERT_EQ(pa.centre[k], pb.centre[k]);
            ASSERT_EQ(pa.radiusM[k], pb.radiusM[k]);
          }
        }
      }
    }
    EXPECT_GE(revisited, budget.maxClouds);
    std::printf("500 km from %.1f %.1f: peak %zu held, %zu entered, %zu left, %zu met again\n",
      start.latitudeDeg, start.longitudeDeg, peak, added, dropped, revisited);
  }
}

// Hysteresis: a held cloud between the draw radius and the keep radius stays; the same cloud
// not held does not enter. Beyond the keep radius it leaves.
TEST(CloudStreaming, HeldCloudsStayUpToTheKeepRadiusNewOnesEnterWithinTheDrawRadius)
{
  const auto fields = everywhereCumulus();
  SceneCloudBudget budget;
  budget.maxClouds = 100000;
  const GeodeticPosition at{ 47.0, 8.0, 1500.0 };
  const CloudStreamUpdate first = streamSceneClouds(fields, at, 0.0, budget, {});
  ASSERT_FALSE(first.add.empty());
  // The farthest cloud of the first set, and a point that puts it between 1 and 1.25 radii.
  const SceneCloud far = first.add.back();
  ASSERT_LE(far.trackDistanceM, budget.drawRadiusM);
  double azimuth = 0.0;
  double a2 = 0.0;
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(far.cloud.position.latitudeDeg,
    far.cloud.position.longitudeDeg, at.latitudeDeg, at.longitudeDeg, s12, azimuth, a2);
  const GeodeticPosition away = travel(at, a2, 1.15 * budget.drawRadiusM - s12);
  const double distance = glm::length(geodeticToEcef(away) - far.cloud.ecefM);
  ASSERT_GT(distance, budget.drawRadiusM);
  ASSERT_LT(distance, DEFAULT_KEEP_RADIUS_FACTOR * budget.drawRadiusM);
  const CloudKey key = cloudKey(far);
  const CloudStreamUpdate keep = streamSceneClouds(fields, away, 0.0, budget, { key });
  EXPECT_TRUE(keep.drop.empty());
  for (const SceneCloud& c : keep.add)
  {
    EXPECT_FALSE(cloudKey(c) == key);
    EXPECT_LE(c.trackDistanceM, budget.drawRadiusM);
  }
  const CloudStreamUpdate fresh = streamSceneClouds(fields, away, 0.0, budget, {});
  for (const SceneCloud& c : fresh.add)
  {
    EXPECT_FALSE(cloudKey(c) == key);
  }
  const GeodeticPosition gone = travel(at, a2, 1.35 * budget.drawRadiusM - s12);
  const CloudStreamUpdate leave = streamSceneClouds(fields, gone, 0.0, budget, { key });
  ASSERT_EQ(leave.drop.size(), 1u);
  EXPECT_TRUE(leave.drop.front() == key);
  // Deterministic: the same inputs, the same change.
  const CloudStreamUpdate again = streamSceneClouds(fields, away, 0.0, budget, { key });
  ASSERT_EQ(again.add.size(), keep.add.size());
  for (std::size_t i = 0; i < again.add.size(); ++i)
  {
    EXPECT_TRUE(cloudKey(again.add[i]) == cloudKey(keep.add[i]));
  }
}

TEST(CloudStreaming, BadKeepFactorOrBudgetIsRefused)
{
  const auto fields = everywhereCumulus();
  const GeodeticPosition at{ 47.0, 8.0, 1500.0 };
  EXPECT_THROW(streamSceneClouds(fields, at, 0.0, SceneCloudBudget{}, {}, 0.9), InputError);
  EXPECT_THROW(streamSceneClouds(fields, at, 0.0, SceneCloudBudget{}, {}, std::nan("")), InputError);
  SceneCloudBudget none;
  none.maxClouds = 0;
  EXPECT_THROW(streamSceneClouds(fields, at, 0.0, none, {}), InputError);
}

// Fades: 30 frames from 0 to 1 while held, 30 back to 0 while leaving, clamped at both ends.
TEST(CloudStreaming, FadesRampOverTheFadeFramesAndClamp)
{
  double fade = 0.0;
  int frames = 0;
  while (fade < 1.0)
  {
    fade = nextStreamFade(fade, false);
    ++frames;
    ASSERT_LE(frames, 100);
  }
  EXPECT_EQ(frames, DEFAULT_STREAM_FADE_FRAMES);
  EXPECT_EQ(nextStreamFade(1.0, false), 1.0);
  EXPECT_NEAR(nextStreamFade(1.0, true), 1.0 - 1.0 / DEFAULT_STREAM_FADE_FRAMES, 1e-15);
  EXPECT_EQ(nextStreamFade(0.01, true), 0.0);
  EXPECT_EQ(nextStreamFade(0.5, false, 1), 1.0);
  EXPECT_THROW(nextStreamFade(0.5, false, 0), InputError);
  EXPECT_THROW(nextStreamFade(1.5, false), InputError);
  EXPECT_THROW(nextStreamFade(std::nan(""), false), InputError);
}
