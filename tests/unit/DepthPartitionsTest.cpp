// Unit tests of cloudlayer/DepthPartitions.h: the depth resolution formula against the spacing
// of adjacent representable depths, the partitions of [1 m, 200 km] and their tolerance, the
// boundaries moved off clouds, the assignment of clouds and terrain, and a cloud at 100 km
// ordered against terrain at 100 km +- 200 m.
#include "cloudlayer/DepthPartitions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace
{
using namespace cloudlayer;

// The spacing (metres) of the two representable depths around z: the depth of quantised value
// D(z) + 1/2 and D(z) - 1/2 (the bin z falls in) computed directly from the inverse mapping.
double directStepM(double z, double n, double f, int bits)
{
  const double s = std::ldexp(1.0, bits) - 1.0;
  const double d = double(quantizedDepth(z, n, f, bits));
  return depthFromWindow((d + 0.5) / s, n, f) - depthFromWindow((d - 0.5) / s, n, f);
}
} // namespace

// (1) and its inverse agree (1e-12 relative), and the ends map to 0 and 1.
TEST(DepthPartitions, WindowDepthAndItsInverse)
{
  for (double z : { 1.0, 3.7, 100.0, 5e3, 1e5, 2e5 })
  {
    const double w = windowDepth(z, 1.0, 2e5);
    EXPECT_NEAR(depthFromWindow(w, 1.0, 2e5), z, 1e-9 * z);
  }
  EXPECT_DOUBLE_EQ(windowDepth(1.0, 1.0, 2e5), 0.0);
  EXPECT_DOUBLE_EQ(windowDepth(2e5, 1.0, 2e5), 1.0);
  EXPECT_EQ(quantizedDepth(2e5, 1.0, 2e5), (1u << 24) - 1u);
}

// Formula (2) against the direct spacing of adjacent representable depths, over a table of
// clipping ranges, depths and bit counts. Tolerance: the step's size changes across one step by
// a factor (1 + dz/z)^2, so (2) at z agrees with the direct spacing within 2 dz/z relative, plus
// 1e-6 for the double arithmetic of w near 1 (w's rounding 1e-16 against a step of 6e-8 at 24
// bits; 1e-6 covers 32 bits too). Also the figure of the issue: about 600 m at 100 km for a near
// plane of 1 m (596 m, within 1 m).
TEST(DepthPartitions, ResolutionFormulaMatchesAdjacentDepths)
{
  struct Range
  {
    double n;
    double f;
  };
  for (const Range r :
    { Range{ 1.0, 2e5 }, Range{ 0.1, 1e3 }, Range{ 447.0, 2e5 }, Range{ 10.0, 50.0 } })
  {
    int checked = 0;
    for (int bits : { 16, 24, 32 })
    {
      for (double t : { 0.01, 0.1, 0.3, 0.5, 0.9, 0.999 })
      {
        const double z = r.n + t * (r.f - r.n);
        const double formula = depthResolutionM(z, r.n, r.f, bits);
        if (formula > 0.01 * z)
        {
          continue; // a step coarser than 1 % of z: first order means nothing there
        }
        ++checked;
        const double direct = directStepM(z, r.n, r.f, bits);
        const double tol = 2.0 * formula / z + 1e-6;
        EXPECT_NEAR(direct / formula, 1.0, tol) << r.n << " " << r.f << " " << bits << " z " << z;
      }
    }
    EXPECT_GE(checked, 8) << r.n << " " << r.f;
  }
  EXPECT_NEAR(depthResolutionM(1e5, 1.0, 2e5), 596.0, 1.0);
  EXPECT_NEAR(directStepM(1e5, 1.0, 2e5, 24), 596.0, 1.5);
}

// [1 m, 200 km] at 0.1 %: 2 partitions (R = 16,778 < 2e5 <= R^2), equal ratios (447 each),
// adjacent, covering the range; in each, the direct spacing at 200 sampled depths stays within
// the tolerance (times 1 + 1e-3 for the first-order formula, by the test above). Tighter
// tolerances need more partitions, by (3): 1e-4 (R = 1,679) -> 2, 1e-5 (R = 169) -> 3, 1e-6
// (R = 17.8) -> 5; a tolerance of 1 (R = 1.7e7) -> 1.
TEST(DepthPartitions, PartitionsMeetTheTolerance)
{
  EXPECT_NEAR(maxPartitionRatio(1e-3), 16778.215, 1e-3);
  for (const auto& [tol, count] : std::vector<std::pair<double, std::size_t>>{
         { 1e-3, 2 }, { 1e-4, 2 }, { 1e-5, 3 }, { 1e-6, 5 }, { 1.0, 1 } })
  {
    DepthPartitionSettings s;
    s.relativeTolerance = tol;
    const std::vector<DepthPartition> parts = computeDepthPartitions(s);
    ASSERT_EQ(parts.size(), count) << tol;
    EXPECT_DOUBLE_EQ(parts.front().nearM, 1.0);
    EXPECT_DOUBLE_EQ(parts.back().farM, 2e5);
    for (std::size_t i = 0; i < parts.size(); ++i)
    {
      if (i > 0)
      {
        EXPECT_EQ(parts[i].nearM, parts[i - 1].farM);
      }
      EXPECT_NEAR(parts[i].farM / parts[i].nearM,
        std::pow(2e5, 1.0 / double(count)),
        1e-9 * parts[i].farM / parts[i].nearM);
      for (int j = 1; j <= 200; ++j)
      {
        const double z = parts[i].nearM + (parts[i].farM - parts[i].nearM) * j / 200.0;
        ASSERT_LE(depthResolutionM(z, parts[i].nearM, parts[i].farM) / z, tol * (1.0 + 1e-12));
        ASSERT_LE(directStepM(z, parts[i].nearM, parts[i].farM, 24) / z, tol * (1.0 + 1e-3)) << z;
      }
    }
  }
  const std::vector<DepthPartition> two = computeDepthPartitions({});
  EXPECT_NEAR(two[0].farM, std::sqrt(2e5), 1e-6);
}

// The test: a cloud at 100 km (its impostor quad there) and terrain at 100 km - 200 m
// and + 200 m. In one clipping range [1 m, 200 km] the three are at most one depth step apart,
// so the order is left to rounding; with the partitions, cloud and terrain go into the same
// partition and their quantised depths are strictly ordered, at least 100 steps apart each way
// (the formula says 150: 200 m / 1.33 m).
TEST(DepthPartitions, CloudAt100KmOrderedAgainstTerrain)
{
  const double cloud = 1e5;
  const double terrainNear = cloud - 200.0;
  const double terrainFar = cloud + 200.0;
  const auto single = [&](double z) { return std::int64_t(quantizedDepth(z, 1.0, 2e5)); };
  EXPECT_LE(single(cloud) - single(terrainNear), 1);
  EXPECT_LE(single(terrainFar) - single(cloud), 1);

  const std::vector<DepthItem> items = { { cloud - 600.0, cloud + 600.0, cloud, true } };
  const std::vector<DepthPartition> parts = computeDepthPartitions({}, items);
  const DepthAssignment c = assignDepthItem(parts, items[0]);
  const DepthAssignment t =
    assignDepthItem(parts, { terrainNear - 5000.0, terrainFar + 5000.0, 0.0, false });
  ASSERT_TRUE(c.visible);
  EXPECT_FALSE(c.clipped);
  EXPECT_EQ(c.first, c.last);
  EXPECT_GE(c.first, t.first);
  EXPECT_LE(c.first, t.last);
  const DepthPartition& p = parts[c.first];
  const auto q = [&](double z) { return std::int64_t(quantizedDepth(z, p.nearM, p.farM)); };
  EXPECT_GE(q(cloud) - q(terrainNear), 100);
  EXPECT_GE(q(terrainFar) - q(cloud), 100);
}

// Opaque items go into every partition they overlap (a terrain tile from 300 m to 2 km crosses
// the boundary at 447 m: both), translucent ones into one (the holder of their reference depth),
// flagged clipped when they still cross a boundary; items beyond the range are not visible.
TEST(DepthPartitions, AssignsOpaqueToEveryOverlappedPartitionTranslucentToOne)
{
  const std::vector<DepthPartition> parts = computeDepthPartitions({});
  ASSERT_EQ(parts.size(), 2u);
  const DepthAssignment terrain = assignDepthItem(parts, { 300.0, 2000.0, 0.0, false });
  EXPECT_EQ(terrain.first, 0u);
  EXPECT_EQ(terrain.last, 1u);
  EXPECT_FALSE(terrain.clipped);
  const DepthAssignment tile = assignDepthItem(parts, { 5000.0, 6000.0, 0.0, false });
  EXPECT_EQ(tile.first, 1u);
  EXPECT_EQ(tile.last, 1u);
  const DepthAssignment cloud = assignDepthItem(parts, { 300.0, 2000.0, 1150.0, true });
  EXPECT_EQ(cloud.first, 1u);
  EXPECT_EQ(cloud.last, 1u);
  EXPECT_TRUE(cloud.clipped);
  EXPECT_FALSE(assignDepthItem(parts, { 3e5, 3.1e5, 3.05e5, true }).visible);
  EXPECT_TRUE(assignDepthItem(parts, { 1.9e5, 2.1e5, 1.95e5, false }).clipped);
}

// A cloud whose extent the equal-ratio boundary (447 m) cuts moves the boundary to its near
// depth (or far), so it is not clipped, and both partitions still meet (3); with many clouds
// each boundary ends off every cloud it could avoid. A cloud too deep to fit (1 m to 30 km at
// 0.1 %: 30,000 > R) stays clipped.
TEST(DepthPartitions, BoundariesMoveOffClouds)
{
  const std::vector<DepthItem> one = { { 300.0, 1300.0, 800.0, true } };
  const std::vector<DepthPartition> parts = computeDepthPartitions({}, one);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_FALSE(assignDepthItem(parts, one[0]).clipped);
  EXPECT_TRUE(parts[0].farM == 300.0 || parts[0].farM == 1300.0) << parts[0].farM;
  const double r = maxPartitionRatio(DEFAULT_DEPTH_RELATIVE_TOLERANCE);
  for (const DepthPartition& p : parts)
  {
    EXPECT_LE(p.farM / p.nearM, r);
  }
  std::vector<DepthItem> many;
  for (int i = 0; i < 40; ++i)
  {
    const double c = 100.0 * std::pow(1.15, i); // 100 m to 23 km, each 20% deep
    many.push_back({ 0.9 * c, 1.1 * c, c, true });
  }
  const std::vector<DepthPartition> p2 = computeDepthPartitions({}, many);
  int clipped = 0;
  for (const DepthItem& item : many)
  {
    clipped += assignDepthItem(p2, item).clipped ? 1 : 0;
  }
  EXPECT_EQ(clipped, 0);
  const DepthItem huge = { 1.0, 30000.0, 15000.0, true };
  const std::vector<DepthItem> hugeItems = { huge };
  EXPECT_TRUE(assignDepthItem(computeDepthPartitions({}, hugeItems), huge).clipped);
}

// A box's depth item: a terrain tile 2 km square seen edge-on along a diagonal reaches
// sqrt(2) km each way of its centre depth (1e-9 m); a cloud box turned 30 degrees, the sum of
// its projected half extents; translucent kept.
TEST(DepthPartitions, DepthItemOfABox)
{
  OrientedBox tile;
  tile.centre = glm::dvec3(0.0, 100000.0, 0.0);
  tile.halfExtentsM = glm::dvec3(1000.0, 1000.0, 0.0);
  const glm::dvec3 eye(0.0, 0.0, 1500.0);
  const glm::dvec3 f = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  const DepthItem t = depthItemForBox(tile, eye, f, false);
  EXPECT_NEAR(t.referenceM, 100000.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(t.farM - t.referenceM, std::sqrt(2.0) * 1000.0, 1e-9);
  EXPECT_NEAR(t.referenceM - t.nearM, std::sqrt(2.0) * 1000.0, 1e-9);
  EXPECT_FALSE(t.translucent);
  OrientedBox cloud;
  cloud.centre = glm::dvec3(0.0, 5000.0, 1500.0);
  cloud.halfExtentsM = glm::dvec3(600.0, 300.0, 400.0);
  const double a = 30.0 * M_PI / 180.0;
  cloud.axes[0] = glm::dvec3(std::cos(a), std::sin(a), 0.0);
  cloud.axes[1] = glm::dvec3(-std::sin(a), std::cos(a), 0.0);
  const DepthItem c = depthItemForBox(cloud, eye, glm::dvec3(0.0, 1.0, 0.0), true);
  EXPECT_NEAR(c.farM - c.referenceM, 600.0 * 0.5 + 300.0 * std::cos(a), 1e-9);
  EXPECT_TRUE(c.translucent);
}

TEST(DepthPartitions, BadSettingsThrowOneClearLine)
{
  DepthPartitionSettings s;
  s.nearM = 0.0;
  try
  {
    computeDepthPartitions(s);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(
      e.what(), "error: depth partitions: nearM: expected a finite number of metres > 0, found 0");
  }
  s = {};
  s.farM = 0.5;
  EXPECT_THROW(computeDepthPartitions(s), InputError);
  s = {};
  s.relativeTolerance = 1e-7;
  s.maxPartitions = 4;
  EXPECT_THROW(computeDepthPartitions(s), InputError); // needs 13
  s = {};
  s.bits = 40;
  EXPECT_THROW(computeDepthPartitions(s), InputError);
}
