// Unit tests of cloudlayer/CloudSplit.h: the box overlap test (face and edge separations, and
// a sampled check), which clouds hold an object, the split of a cloud's particles, and the draw
// order for an object behind, in front of and inside a cloud.
#include "cloudlayer/CloudSplit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"

namespace
{
using namespace cloudlayer;

OrientedBox box(glm::dvec3 centre, glm::dvec3 half, glm::dmat3 axes = glm::dmat3(1.0))
{
  OrientedBox b;
  b.centre = centre;
  b.halfExtentsM = half;
  b.axes = axes;
  return b;
}

glm::dmat3 rotation(double angleRad, glm::dvec3 axis)
{
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), angleRad, glm::normalize(axis)));
}

// The kinds of the plan's order, as a string: C cloud, F far part, O object, N near part.
std::string kinds(const CloudSplitPlan& plan)
{
  std::string s;
  for (const SplitDrawItem& item : plan.order)
  {
    s += item.kind == SplitDrawKind::Cloud     ? 'C'
         : item.kind == SplitDrawKind::FarPart ? 'F'
         : item.kind == SplitDrawKind::Object  ? 'O'
                                               : 'N';
  }
  return s;
}

const glm::dvec3 EYE(0.0, 0.0, 1500.0);
const glm::dvec3 FORWARD(0.0, 1.0, 0.0);
const OrientedBox CLOUD = box({ 0.0, 5000.0, 1500.0 }, { 500.0, 500.0, 400.0 });
const glm::dvec3 AIRCRAFT_HALF(20.0, 18.0, 4.0);
} // namespace

// Face-axis separation, touching (counts as overlap), an edge-edge case that only a cross axis
// separates (two boxes turned 45 degrees about different axes: their face projections overlap
// but they are apart), and a box inside another.
TEST(CloudSplit, OrientedBoxOverlapCases)
{
  const OrientedBox a = box({ 0, 0, 0 }, { 1, 1, 1 });
  EXPECT_FALSE(orientedBoxesOverlap(a, box({ 2.5, 0, 0 }, { 1, 1, 1 })));
  EXPECT_TRUE(orientedBoxesOverlap(a, box({ 2.0, 0, 0 }, { 1, 1, 1 })));
  EXPECT_TRUE(orientedBoxesOverlap(a, box({ 0.2, 0.1, 0 }, { 0.1, 0.1, 0.1 })));
  // Edge-edge: e1 turned 45 deg about z has a vertical edge at (0, sqrt 2); e2 turned 45 deg
  // about x has an edge along x at (y, z) = (cy - sqrt 2, 0). With cy = 2 sqrt 2 + 0.1 the edges
  // are 0.1 apart along y = z x x, a cross axis; every face axis sees the projections overlap
  // (e.g. along (1, 1, 0)/sqrt 2: centre distance 2.07 < radii 1 + 1.707).
  const double s2 = std::sqrt(2.0);
  const OrientedBox e1 = box({ 0, 0, 0 }, { 1, 1, 1 }, rotation(M_PI / 4, { 0, 0, 1 }));
  const OrientedBox e2 = box({ 0, 2 * s2 + 0.1, 0 }, { 1, 1, 1 }, rotation(M_PI / 4, { 1, 0, 0 }));
  EXPECT_FALSE(orientedBoxesOverlap(e1, e2));
  EXPECT_TRUE(orientedBoxesOverlap(
    e1, box({ 0, 2 * s2 - 0.1, 0 }, { 1, 1, 1 }, rotation(M_PI / 4, { 1, 0, 0 }))));
}

// Sampled check: for 2,000 random pairs, whenever the test says apart, no point of a 9^3 grid
// over the first box lies in the second; whenever some grid point lies in both, the test says
// they overlap. (Sampling can prove overlap but not separation, so both directions are checked
// this way.)
TEST(CloudSplit, OrientedBoxOverlapAgreesWithSampling)
{
  Random rng(3);
  int apart = 0;
  int overlapping = 0;
  for (int pair = 0; pair < 2000; ++pair)
  {
    auto randomBox = [&]()
    {
      return box({ rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2) },
        { rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5) },
        rotation(rng.uniform(0, 2 * M_PI),
          { rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.1, 1) }));
    };
    const OrientedBox a = randomBox();
    const OrientedBox b = randomBox();
    const bool overlap = orientedBoxesOverlap(a, b);
    bool sharedPoint = false;
    for (int i = 0; i < 9 && !sharedPoint; ++i)
      for (int j = 0; j < 9 && !sharedPoint; ++j)
        for (int k = 0; k < 9 && !sharedPoint; ++k)
        {
          const glm::dvec3 u(i / 4.0 - 1.0, j / 4.0 - 1.0, k / 4.0 - 1.0);
          sharedPoint = b.contains(a.centre + a.axes * (u * a.halfExtentsM));
        }
    if (sharedPoint)
    {
      ASSERT_TRUE(overlap) << pair;
    }
    (overlap ? overlapping : apart)++;
  }
  EXPECT_GT(apart, 200);
  EXPECT_GT(overlapping, 200);
}

// Which clouds hold an aircraft (a 40 m box): inside, overlapping one face, apart.
TEST(CloudSplit, CloudsHoldingTheObject)
{
  const OrientedBox second =
    box({ 3000.0, 5000.0, 1500.0 }, { 500.0, 500.0, 400.0 }, rotation(0.3, { 0, 0, 1 }));
  const std::vector<OrientedBox> clouds = { CLOUD, second };
  const OrientedBox inside = box(CLOUD.centre, AIRCRAFT_HALF);
  EXPECT_EQ(objectInCloud(inside, CLOUD), ObjectInCloud::Inside);
  EXPECT_EQ(cloudsHoldingObject(inside, clouds), std::vector<std::size_t>{ 0 });
  const OrientedBox straddling = box(CLOUD.centre + glm::dvec3(0.0, 0.0, 400.0), AIRCRAFT_HALF);
  EXPECT_EQ(objectInCloud(straddling, CLOUD), ObjectInCloud::Overlaps);
  const OrientedBox between = box({ 1500.0, 5000.0, 1500.0 }, AIRCRAFT_HALF);
  EXPECT_EQ(objectInCloud(between, CLOUD), ObjectInCloud::Apart);
  EXPECT_TRUE(cloudsHoldingObject(between, clouds).empty());
}

// The depth extent of a turned box: centre depth +- sum |a_i . f| h_i, checked against the
// extreme corners (1e-9 m).
TEST(CloudSplit, DepthExtentIsTheBoxProjection)
{
  const OrientedBox b =
    box({ 10.0, 2000.0, -30.0 }, { 40.0, 10.0, 5.0 }, rotation(0.7, { 0.2, 0.3, 1.0 }));
  const glm::dvec3 eye(5.0, -10.0, 3.0);
  const glm::dvec3 f = glm::normalize(glm::dvec3(0.1, 1.0, -0.05));
  const DepthExtent e = depthExtent(b, eye, f);
  double lo = HUGE_VAL;
  double hi = -HUGE_VAL;
  for (int c = 0; c < 8; ++c)
  {
    const glm::dvec3 s((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
    const double d = glm::dot(b.centre + b.axes * (s * b.halfExtentsM) - eye, f);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_NEAR(e.nearM, lo, 1e-9);
  EXPECT_NEAR(e.farM, hi, 1e-9);
  EXPECT_NEAR(e.centreM, glm::dot(b.centre - eye, f), 1e-9);
}

// Behind the cloud: no split; the object is drawn first and the cloud over it (hidden). In
// front: no split; the cloud first, the object over it. Inside: split, far part -> object ->
// near part, at the object's depth.
TEST(CloudSplit, BehindInFrontAndInside)
{
  const std::vector<OrientedBox> clouds = { CLOUD };
  const CloudSplitPlan behind =
    planCloudSplit(box({ 0.0, 6500.0, 1500.0 }, AIRCRAFT_HALF), clouds, EYE, FORWARD);
  EXPECT_TRUE(behind.splitClouds.empty());
  EXPECT_EQ(kinds(behind), "OC");
  const CloudSplitPlan front =
    planCloudSplit(box({ 0.0, 3000.0, 1500.0 }, AIRCRAFT_HALF), clouds, EYE, FORWARD);
  EXPECT_TRUE(front.splitClouds.empty());
  EXPECT_EQ(kinds(front), "CO");
  const CloudSplitPlan inside =
    planCloudSplit(box({ 100.0, 5200.0, 1450.0 }, AIRCRAFT_HALF), clouds, EYE, FORWARD * 3.0);
  EXPECT_EQ(inside.splitClouds, std::vector<std::size_t>{ 0 });
  EXPECT_EQ(kinds(inside), "FON");
  EXPECT_NEAR(inside.splitDepthM, 5200.0, 1e-9);
  EXPECT_NEAR(inside.object.nearM, 5182.0, 1e-9);
  EXPECT_NEAR(inside.object.farM, 5218.0, 1e-9);
}

// Several clouds, the object in the middle one: the clouds behind come first, then the middle
// cloud's far part, the object, its near part, then the clouds in front; an object straddling
// the cloud's near face still gets far -> object -> near.
TEST(CloudSplit, OrderWithSeveralClouds)
{
  const std::vector<OrientedBox> clouds = {
    box({ 0.0, 2000.0, 1500.0 }, { 300.0, 300.0, 300.0 }),   // in front
    CLOUD,                                                   // holds the object
    box({ 200.0, 9000.0, 1500.0 }, { 500.0, 500.0, 400.0 }), // behind
  };
  const CloudSplitPlan plan =
    planCloudSplit(box(CLOUD.centre, AIRCRAFT_HALF), clouds, EYE, FORWARD);
  EXPECT_EQ(kinds(plan), "CFONC");
  EXPECT_EQ(plan.order.front().cloud, 2u);
  EXPECT_EQ(plan.order.back().cloud, 0u);
  for (std::size_t i = 1; i < plan.order.size(); ++i)
  {
    EXPECT_GE(plan.order[i - 1].keyM, plan.order[i].keyM);
  }
  const CloudSplitPlan face =
    planCloudSplit(box({ 0.0, 4500.0, 1500.0 }, AIRCRAFT_HALF), clouds, EYE, FORWARD);
  EXPECT_EQ(kinds(face), "CFONC");
}

// No object in any cloud: nothing split, whatever the object's place (30 places between and
// around the clouds, none inside).
TEST(CloudSplit, NoSplitWhenNoObjectIsInACloud)
{
  const std::vector<OrientedBox> clouds = { CLOUD,
    box({ 3000.0, 5000.0, 1500.0 }, { 500.0, 500.0, 400.0 }) };
  for (int i = 0; i < 30; ++i)
  {
    const glm::dvec3 p(
      -1000.0 + 200.0 * i, 5000.0 + (i % 3 - 1) * 2000.0, 1500.0 + (i % 2) * 1000.0);
    const OrientedBox object = box(p, AIRCRAFT_HALF);
    bool inAny = false;
    for (const OrientedBox& c : clouds)
    {
      inAny = inAny || c.signedDistance(p) < 50.0;
    }
    if (inAny)
    {
      continue;
    }
    const CloudSplitPlan plan = planCloudSplit(object, clouds, EYE, FORWARD);
    EXPECT_TRUE(plan.splitClouds.empty()) << i;
    for (const SplitDrawItem& item : plan.order)
    {
      EXPECT_TRUE(item.kind == SplitDrawKind::Cloud || item.kind == SplitDrawKind::Object);
    }
  }
}

// The particles of a real cumulus (2,000) placed at the cloud, split at the aircraft inside:
// every particle in exactly one part, near ones in front of the split, far ones at or behind;
// a split in front of the whole cloud puts everything in the far part.
TEST(CloudSplit, ParticlesPartitionExactly)
{
  CloudBuildOptions o;
  o.particleCount = 2000;
  Particles p = buildCloud(o);
  const OrientedBox b = fitBounds(p);
  for (glm::vec3& c : p.centre)
  {
    c += glm::vec3(0.0f, 5000.0f, 1000.0f);
  }
  const double split = 5000.0 + b.centre.y;
  const CloudSplitParts parts = splitCloudParticles(p, EYE, FORWARD, split);
  ASSERT_EQ(parts.far.size() + parts.near.size(), p.size());
  std::vector<int> seen(p.size(), 0);
  for (std::uint32_t i : parts.near)
  {
    ++seen[i];
    EXPECT_LT(double(p.centre[i].y), split);
  }
  for (std::uint32_t i : parts.far)
  {
    ++seen[i];
    EXPECT_GE(double(p.centre[i].y), split);
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  EXPECT_GT(parts.near.size(), 200u); // a split through the middle has both parts
  EXPECT_GT(parts.far.size(), 200u);
  EXPECT_TRUE(std::is_sorted(parts.near.begin(), parts.near.end()));
  EXPECT_EQ(splitCloudParticles(p, EYE, FORWARD, 100.0).far.size(), p.size());
}

TEST(CloudSplit, BadViewThrows)
{
  const std::vector<OrientedBox> clouds = { CLOUD };
  EXPECT_THROW(
    planCloudSplit(box(CLOUD.centre, AIRCRAFT_HALF), clouds, EYE, glm::dvec3(0.0)), InputError);
  EXPECT_THROW(
    planCloudSplit(box(CLOUD.centre, AIRCRAFT_HALF), clouds, glm::dvec3(NAN), FORWARD), InputError);
}
