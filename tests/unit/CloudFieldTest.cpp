#include <cmath>
#include <map>
#include <set>
#include <string>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudField.h"
#include "cloudlayer/Errors.h"

namespace
{
using namespace cloudlayer;
constexpr double PI = 3.14159265358979323846;

CloudFieldLayer cumulusLayer(CloudRegion region, double coverage = 0.5)
{
  CloudFieldLayer layer;
  layer.type = CloudType::CumulusMediocris;
  layer.coverage = coverage;
  layer.baseMslM = 1200.0;
  layer.topMslM = 2400.0;
  layer.region = region;
  layer.seed = 42;
  return layer;
}

double distanceM(const GeodeticPosition& a, const GeodeticPosition& b)
{
  double s = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(
    a.latitudeDeg, a.longitudeDeg, b.latitudeDeg, b.longitudeDeg, s);
  return s;
}

GeodeticPosition direct(const GeodeticPosition& from, double azimuthDeg, double distance)
{
  GeodeticPosition to = from;
  GeographicLib::Geodesic::WGS84().Direct(
    from.latitudeDeg, from.longitudeDeg, azimuthDeg, distance, to.latitudeDeg, to.longitudeDeg);
  return to;
}

std::string message(const CloudFieldLayer& layer)
{
  try
  {
    CloudField field(layer);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "(no error)";
}
} // namespace

// Two runs and two display channels with different origins (20 km apart, each querying 30 km
// around itself) give the same clouds at the same geodetic places: identical ids, bit-identical
// positions, and ENU positions that map back to the same ECEF point to 1e-6 m.
TEST(CloudField, SameWeatherGivesSameCloudsOnEveryChannel)
{
  CloudFieldLayer layer = cumulusLayer(AroundObserver{ 60000.0 });
  layer.wind = { 250.0, 12.0 };
  layer.windAnchor = GeodeticPosition{ 47.0, 8.0, 0.0 };
  const CloudField run1(layer);
  const CloudField run2(layer);
  const double t = 1234.5;
  const GeodeticPosition left{ 47.0, 8.0, 2000.0 };
  const GeodeticPosition right = direct(left, 90.0, 20000.0);
  const auto a = run1.cloudsNear(left, 30000.0, t);
  const auto b = run2.cloudsNear(right, 30000.0, t);
  const auto again = run2.cloudsNear(left, 30000.0, t);
  ASSERT_EQ(a.size(), again.size());
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    EXPECT_EQ(a[k].cellId, again[k].cellId);
    EXPECT_EQ(a[k].build.seed, again[k].build.seed);
    EXPECT_EQ(a[k].ecefM, again[k].ecefM);
  }
  std::map<std::int64_t, FieldCloud> byId;
  for (const FieldCloud& c : b)
  {
    byId[c.cellId] = c;
  }
  const GeoFrame frameLeft(left);
  const GeoFrame frameRight(right);
  int shared = 0;
  for (const FieldCloud& c : a)
  {
    const bool inBoth = distanceM(c.position, right) <= 30000.0;
    ASSERT_EQ(byId.count(c.cellId) == 1, inBoth);
    if (!inBoth)
    {
      continue;
    }
    ++shared;
    const FieldCloud& other = byId[c.cellId];
    EXPECT_EQ(c.position.latitudeDeg, other.position.latitudeDeg);
    EXPECT_EQ(c.position.longitudeDeg, other.position.longitudeDeg);
    EXPECT_EQ(c.position.heightM, other.position.heightM);
    EXPECT_EQ(c.build.seed, other.build.seed);
    const glm::dvec3 viaLeft = frameLeft.enuToEcef(c.enuM(frameLeft));
    const glm::dvec3 viaRight = frameRight.enuToEcef(other.enuM(frameRight));
    EXPECT_LT(glm::length(viaLeft - viaRight), 1e-6);
    // The cloud's axes agree too, seen from either frame.
    const glm::dmat3 axesLeft = frameLeft.enuToEcefRotation() * c.cloudToEnu(frameLeft);
    const glm::dmat3 axesRight = frameRight.enuToEcefRotation() * other.cloudToEnu(frameRight);
    for (int col = 0; col < 3; ++col)
    {
      EXPECT_LT(glm::length(axesLeft[col] - axesRight[col]), 1e-12);
    }
  }
  // 0.5 coverage of mediocris (0.754 km^2) over the lens the two 30 km circles share (about
  // 1,600 km^2): roughly a thousand clouds.
  EXPECT_GT(shared, 500);
}

// After time t every cloud has moved by wind * t and kept its id, cell and builder seed.
// Tolerances (WindDrift.h): within 30 km of the anchor the speed is right to 1e-5 and the
// direction follows the great circle through the anchor, whose heading turns by
// dlon * sin(lat) = 0.27 degrees over 30 km at 45N; so 0.1% in distance, 0.4 degrees in
// direction. The anchor itself moves exactly downwind (WindDriftTest).
TEST(CloudField, CloudsMoveWithTheWindAndKeepTheirIds)
{
  const GeodeticPosition anchor{ 45.0, 7.0, 0.0 };
  CloudFieldLayer layer = cumulusLayer(GeoCircle{ 45.0, 7.0, 30000.0 });
  layer.wind = { 300.0, 20.0 }; // from the west-north-west
  const CloudField field(layer);
  const double t0 = 0.0;
  const double t1 = 600.0;
  const auto before = field.cloudsInRegion(t0);
  ASSERT_GT(before.size(), 1000u);
  const double towards = (300.0 + 180.0) * PI / 180.0;
  const glm::dvec2 expected = 20.0 * (t1 - t0) * glm::dvec2(std::sin(towards), std::cos(towards));
  for (const FieldCloud& c : before)
  {
    const auto later = field.cloudInCell(c.cellId, t1);
    ASSERT_TRUE(later.has_value());
    EXPECT_EQ(later->build.seed, c.build.seed);
    EXPECT_EQ(later->position.heightM, c.position.heightM);
    const GeoFrame here(c.position);
    const glm::dvec3 d = later->enuM(here);
    const glm::dvec2 moved(d.x, d.y);
    ASSERT_NEAR(glm::length(moved), glm::length(expected), 1e-3 * glm::length(expected));
    const double angle = std::acos(
      std::min(1.0, glm::dot(moved, expected) / (glm::length(moved) * glm::length(expected))));
    ASSERT_LT(angle * 180.0 / PI, 0.4);
    // A cloud keeps its orientation relative to the ground (to the turn of the great circle).
    ASSERT_NEAR(std::remainder(later->yawDeg - c.yawDeg, 360.0), 0.0, 0.4);
  }
  // The region does not move with the wind: what drifted out is gone, new clouds drifted in.
  const auto after = field.cloudsInRegion(t1);
  std::set<std::int64_t> ids;
  for (const FieldCloud& c : before)
  {
    ids.insert(c.cellId);
  }
  int kept = 0;
  for (const FieldCloud& c : after)
  {
    EXPECT_LE(distanceM(c.position, anchor), 30000.0);
    kept += int(ids.count(c.cellId));
  }
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, int(after.size()));
}

// Curvature: a cloud about 100 km north of the origin, seen in the origin's ENU frame at the
// cloud's own height, sits d^2 / (2 R) lower than a flat Earth would put it (785 m at
// d = 100 km, R = 6.37e6 m; the exact drop on the ellipsoid differs by a few metres, hence
// [770, 800]). And the ENU coordinates are GeographicLib::LocalCartesian's to 1e-6 m.
TEST(CloudField, CurvatureIsHonoured)
{
  const GeodeticPosition origin{ 45.0, 7.0, 0.0 };
  const GeodeticPosition north = direct(origin, 0.0, 100000.0);
  CloudFieldLayer layer = cumulusLayer(GeoCircle{ north.latitudeDeg, north.longitudeDeg, 3000.0 });
  const CloudField field(layer);
  const auto clouds = field.cloudsInRegion(0.0);
  ASSERT_GT(clouds.size(), 5u);
  for (const FieldCloud& c : clouds)
  {
    const GeodeticPosition at{ origin.latitudeDeg, origin.longitudeDeg, c.position.heightM };
    const GeoFrame frame(at);
    const glm::dvec3 enu = c.enuM(frame);
    const GeographicLib::LocalCartesian reference(at.latitudeDeg, at.longitudeDeg, at.heightM);
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    reference.Forward(c.position.latitudeDeg, c.position.longitudeDeg, c.position.heightM, x, y, z);
    EXPECT_NEAR(enu.x, x, 1e-6);
    EXPECT_NEAR(enu.y, y, 1e-6);
    EXPECT_NEAR(enu.z, z, 1e-6);
    const double d = std::hypot(enu.x, enu.y);
    const double drop = -enu.z * (100000.0 / d) * (100000.0 / d); // scaled to d = 100 km
    EXPECT_GT(drop, 770.0);
    EXPECT_LT(drop, 800.0);
  }
}

// A box across the antimeridian (lon 179 to -179) has clouds on both sides and none outside;
// and it holds exactly the clouds of a larger box (same layer otherwise) that fall inside it,
// so no cell near its edges is missed.
TEST(CloudField, BoxAcrossTheAntimeridian)
{
  const LatLonBox inner{ -0.5, 0.5, 179.0, -179.0 };
  const CloudField field(cumulusLayer(inner));
  const auto clouds = field.cloudsInRegion(0.0);
  int west = 0;
  int east = 0;
  for (const FieldCloud& c : clouds)
  {
    EXPECT_GE(c.position.latitudeDeg, -0.5);
    EXPECT_LE(c.position.latitudeDeg, 0.5);
    const double lon = c.position.longitudeDeg;
    EXPECT_TRUE(lon >= 179.0 || lon <= -179.0) << lon;
    west += lon >= 179.0 ? 1 : 0;
    east += lon <= -179.0 ? 1 : 0;
  }
  EXPECT_GT(west, 1000);
  EXPECT_GT(east, 1000);
  const CloudField outer(cumulusLayer(LatLonBox{ -1.0, 1.0, 178.0, -178.0 }));
  std::set<std::int64_t> expected;
  for (const FieldCloud& c : outer.cloudsInRegion(0.0))
  {
    if (field.regionContains(c.position, std::nullopt))
    {
      expected.insert(c.cellId);
    }
  }
  std::set<std::int64_t> got;
  for (const FieldCloud& c : clouds)
  {
    got.insert(c.cellId);
  }
  EXPECT_EQ(got, expected);
}

// Density per km^2 (clouds per area) within 4 standard deviations (binomial counts: sd at most
// sqrt(expected)) of coverage / footprint: over the north pole, the south pole, the equator on
// the antimeridian, a cube corner and a face edge's middle, for a 50 km circle; and over the
// pole, all around it: 8 sectors of 45 degrees, each within 4 sd of an eighth.
TEST(CloudField, DensityIsTheSameEverywhereIncludingThePoles)
{
  const double radius = 50000.0;
  const double area = PI * radius * radius; // the geodesic circle's area differs by 5e-6
  for (const GeodeticPosition& centre : { GeodeticPosition{ 90.0, 0.0, 0.0 },
         GeodeticPosition{ -90.0, 0.0, 0.0 },
         GeodeticPosition{ 0.0, 180.0, 0.0 },
         GeodeticPosition{ 35.264, 45.0, 0.0 },
         GeodeticPosition{ 0.0, 45.0, 0.0 },
         GeodeticPosition{ 80.0, -30.0, 0.0 } })
  {
    const CloudField field(
      cumulusLayer(GeoCircle{ centre.latitudeDeg, centre.longitudeDeg, radius }));
    const auto clouds = field.cloudsInRegion(0.0);
    const double expected = 0.5 * area / field.footprintM2();
    EXPECT_NEAR(double(clouds.size()), expected, 4.0 * std::sqrt(expected))
      << "centre " << centre.latitudeDeg << " " << centre.longitudeDeg;
    if (std::abs(centre.latitudeDeg) == 90.0)
    {
      int sectors[8] = {};
      for (const FieldCloud& c : clouds)
      {
        const double lon = c.position.longitudeDeg + 180.0; // [0, 360)
        sectors[std::min(7, int(lon / 45.0))] += 1;
      }
      for (int s = 0; s < 8; ++s)
      {
        EXPECT_NEAR(double(sectors[s]), expected / 8.0, 4.0 * std::sqrt(expected / 8.0))
          << "sector " << s;
      }
    }
  }
}

// Boxes at the poles: the polar cap north of 89.5 (every longitude), a 20 degree slice of the
// south polar cap across the antimeridian, and half of a northern cap across it (lon 90 to -90).
// Each cloud lies in its box, and each count is within 4 sd of coverage * area / footprint. The
// area of a cap of half-angle t around a pole is 2 pi R^2 (1 - cos t) with R the polar radius
// of curvature (6399.6 km; the ellipsoid's radii differ from it by 1e-7 within 1 degree of a pole)
// plus the layer's base height.
TEST(CloudField, BoxesOverThePoles)
{
  const double r = 6399593.6 + 1200.0;
  const auto capArea = [&](double halfAngleDeg)
  { return 2.0 * PI * r * r * (1.0 - std::cos(halfAngleDeg * PI / 180.0)); };
  struct Case
  {
    LatLonBox box;
    double area;
  };
  for (const Case& c : { Case{ { 89.5, 90.0, -180.0, 180.0 }, capArea(0.5) },
         Case{ { -90.0, -89.0, 170.0, -170.0 }, capArea(1.0) * 20.0 / 360.0 },
         Case{ { 89.0, 90.0, 90.0, -90.0 }, capArea(1.0) * 0.5 } })
  {
    const CloudField field(cumulusLayer(c.box));
    const auto clouds = field.cloudsInRegion(0.0);
    const double expected = 0.5 * c.area / field.footprintM2();
    EXPECT_NEAR(double(clouds.size()), expected, 4.0 * std::sqrt(expected))
      << c.box.southDeg << " " << c.box.westDeg;
    for (const FieldCloud& cloud : clouds)
    {
      EXPECT_GE(cloud.position.latitudeDeg, c.box.southDeg);
      EXPECT_LE(cloud.position.latitudeDeg, c.box.northDeg);
      const double lon = cloud.position.longitudeDeg;
      if (c.box.westDeg > c.box.eastDeg)
      {
        EXPECT_TRUE(lon >= c.box.westDeg || lon <= c.box.eastDeg) << lon;
      }
    }
    // Nothing missed: a circle of 120 km around the pole holds every box above; its clouds
    // inside the box are exactly the box's.
    const double pole = c.box.northDeg == 90.0 ? 90.0 : -90.0;
    const CloudField around(cumulusLayer(GeoCircle{ pole, 0.0, 120000.0 }));
    std::set<std::int64_t> expectedIds;
    for (const FieldCloud& cloud : around.cloudsInRegion(0.0))
    {
      if (field.regionContains(cloud.position, std::nullopt))
      {
        expectedIds.insert(cloud.cellId);
      }
    }
    std::set<std::int64_t> got;
    for (const FieldCloud& cloud : clouds)
    {
      got.insert(cloud.cellId);
    }
    EXPECT_EQ(got, expectedIds);
  }
}

// Cells at the equator, at 80N and at the pole are nearly the nominal size (0.97 to 1 of it:
// the nominal edge is on the largest sphere of curvature, the polar one; at the equator the
// meridional radius is 0.99 of it); at the middle of a face edge (lat 0, lon 45) one edge is
// 1/sqrt(2) of the other (CubeSphereGrid.h). Edges measured as the geodesic distance between
// the centres of neighbouring cells.
TEST(CloudField, CellSizeAtTheEquatorAt80NAndAtThePole)
{
  const CloudField field(cumulusLayer(AroundObserver{ 10000.0 }));
  const CubeSphereGrid& grid = field.grid();
  const double nominal = field.cellSizeM();
  EXPECT_NEAR(nominal, std::sqrt(field.footprintM2()), 1.0);
  const auto edges = [&](double lat, double lon, double& alongI, double& alongJ)
  {
    const CubeSphereCell c = grid.cellOf(geodeticNormal(lat, lon));
    const auto at = [&](std::int64_t di, std::int64_t dj) {
      return normalToGeodetic(grid.direction({ c.face, c.i + di, c.j + dj }, 0.5, 0.5));
    };
    alongI = distanceM(at(0, 0), at(1, 0)) * (6378137.0 + 1200.0) / 6378137.0;
    alongJ = distanceM(at(0, 0), at(0, 1)) * (6378137.0 + 1200.0) / 6378137.0;
  };
  for (const auto& [lat, lon] : { std::pair{ 0.0, 0.0 },
         std::pair{ 80.0, 20.0 },
         std::pair{ 89.999, 0.0 },
         std::pair{ 0.5, 179.5 } })
  {
    double i = 0.0;
    double j = 0.0;
    edges(lat, lon, i, j);
    EXPECT_GT(i, 0.97 * nominal) << lat;
    EXPECT_LT(i, 1.001 * nominal) << lat;
    EXPECT_GT(j, 0.97 * nominal) << lat;
    EXPECT_LT(j, 1.001 * nominal) << lat;
  }
  double i = 0.0;
  double j = 0.0;
  edges(0.5, 44.99, i, j);
  EXPECT_NEAR(std::min(i, j) / std::max(i, j), 1.0 / std::sqrt(2.0), 0.02);
  // Cell areas: the probability follows them, so the face edge's smaller cells hold clouds
  // more often.
  const CubeSphereCell centreCell = grid.cellOf(geodeticNormal(0.0, 0.0));
  const CubeSphereCell edgeCell = grid.cellOf(geodeticNormal(0.0, 44.99));
  EXPECT_NEAR(
    field.cellAreaM2(edgeCell) / field.cellAreaM2(centreCell), 1.0 / std::sqrt(2.0), 0.02);
  EXPECT_NEAR(field.cloudProbability(edgeCell) / field.cloudProbability(centreCell),
    1.0 / std::sqrt(2.0),
    0.02);
}

// Coverage statistics: the sum of footprints over the region's area is the coverage, within 4
// standard deviations of the cloud count (relative sd 1/sqrt(count)), for several coverages and
// types, in a region across a cube corner (where cell areas vary most). And a higher coverage
// keeps every cloud of a lower one.
TEST(CloudField, CoverageMatchesTheLayer)
{
  const GeoCircle region{ 35.264, 45.0, 80000.0 };
  const double area = PI * region.radiusM * region.radiusM;
  std::set<std::int64_t> lower;
  for (double coverage : { 0.1875, 0.4375, 0.75, 1.0 })
  {
    const CloudField field(cumulusLayer(region, coverage));
    const auto clouds = field.cloudsInRegion(0.0);
    const double n = double(clouds.size());
    const double covered = n * field.footprintM2() / area;
    EXPECT_NEAR(covered, coverage, 4.0 * coverage / std::sqrt(n)) << coverage;
    std::set<std::int64_t> ids;
    for (const FieldCloud& c : clouds)
    {
      ids.insert(c.cellId);
    }
    for (std::int64_t id : lower)
    {
      EXPECT_EQ(ids.count(id), 1u);
    }
    lower = ids;
  }
  for (CloudType type : { CloudType::Stratus, CloudType::Cumulonimbus, CloudType::Altocumulus })
  {
    CloudFieldLayer layer = cumulusLayer(GeoCircle{ 35.264, 45.0, 200000.0 }, 0.75);
    layer.type = type;
    layer.sizeScale = 0.8;
    layer.topMslM = 12000.0;
    const CloudField field(layer);
    EXPECT_NEAR(field.footprintM2(), cloudFootprintM2(type) * 0.64, 1e-6 * field.footprintM2());
    const auto clouds = field.cloudsInRegion(0.0);
    const double n = double(clouds.size());
    const double covered = n * field.footprintM2() / (PI * 200000.0 * 200000.0);
    EXPECT_NEAR(covered, 0.75, 4.0 * 0.75 / std::sqrt(n)) << cloudTypeName(type);
  }
}

// The footprint table is the builder's: the mean of pi a b of fitBounds over 12 seeds not used
// to make the table, within 25% (3 standard errors of the mean for the widest spread measured,
// congestus's 29% per cloud, over 12 clouds).
TEST(CloudField, FootprintsAreTheBuildersClouds)
{
  for (CloudType type : ALL_CLOUD_TYPES)
  {
    double sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed)
    {
      CloudBuildOptions options;
      options.type = type;
      options.seed = seed;
      const OrientedBox box = fitBounds(buildCloud(options));
      sum += PI * box.halfExtentsM.x * box.halfExtentsM.y;
    }
    EXPECT_NEAR(sum / 12.0 / cloudFootprintM2(type), 1.0, 0.25) << cloudTypeName(type);
  }
}

// Each cloud of a query lies in its region and the builder's options come from the layer.
TEST(CloudField, CloudsCarryTheLayersSettings)
{
  CloudFieldLayer layer = cumulusLayer(GeoCircle{ -33.9, 151.2, 20000.0 });
  layer.densityScale = 1.5;
  layer.particleSizeScale = 0.8;
  layer.sizeScale = 1.2;
  const CloudField field(layer);
  const auto clouds = field.cloudsInRegion(0.0);
  ASSERT_FALSE(clouds.empty());
  std::set<std::uint64_t> seeds;
  for (const FieldCloud& c : clouds)
  {
    EXPECT_EQ(c.build.type, layer.type);
    EXPECT_EQ(c.build.sizeScale, 1.2);
    EXPECT_EQ(c.build.densityScale, 1.5);
    EXPECT_EQ(c.build.particleSizeScale, 0.8);
    EXPECT_GE(c.position.heightM, layer.baseMslM);
    EXPECT_LE(c.position.heightM, layer.baseMslM + 0.1 * (layer.topMslM - layer.baseMslM));
    EXPECT_LE(distanceM(c.position, { -33.9, 151.2, 0.0 }), 20000.0);
    seeds.insert(c.build.seed);
    // The cloud's frame: orthonormal, right-handed, z the ellipsoid's normal.
    const glm::dmat3 m = c.cloudToEcef;
    EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12);
    const glm::dmat3 enu = c.cloudToEnu(GeoFrame(c.position));
    EXPECT_NEAR(enu[2].z, 1.0, 1e-12);
    EXPECT_NEAR(std::atan2(enu[0].y, enu[0].x) * 180.0 / PI, c.yawDeg, 1e-9);
  }
  EXPECT_EQ(seeds.size(), clouds.size());
}

// Around the observer: the clouds are the ground's, not the observer's: two observers see the
// same clouds where their circles overlap. Without an observer the query is refused.
TEST(CloudField, AroundTheObserver)
{
  const CloudField field(cumulusLayer(AroundObserver{ 15000.0 }));
  const GeodeticPosition a{ 10.0, 10.0, 0.0 };
  const GeodeticPosition b = direct(a, 45.0, 10000.0);
  const auto seenA = field.cloudsInRegion(0.0, a);
  const auto seenB = field.cloudsInRegion(0.0, b);
  std::set<std::int64_t> idsB;
  for (const FieldCloud& c : seenB)
  {
    idsB.insert(c.cellId);
  }
  int shared = 0;
  for (const FieldCloud& c : seenA)
  {
    EXPECT_LE(distanceM(c.position, a), 15000.0);
    const bool inB = distanceM(c.position, b) <= 15000.0;
    EXPECT_EQ(idsB.count(c.cellId) == 1, inB);
    shared += inB ? 1 : 0;
  }
  EXPECT_GT(shared, 100);
  EXPECT_THROW(field.cloudsInRegion(0.0), InputError);
  // cloudsNear with a smaller radius is the subset within it.
  const auto nearA = field.cloudsNear(a, 5000.0, 0.0);
  std::set<std::int64_t> idsA;
  for (const FieldCloud& c : seenA)
  {
    idsA.insert(c.cellId);
  }
  std::size_t within = 0;
  for (const FieldCloud& c : seenA)
  {
    within += distanceM(c.position, a) <= 5000.0 ? 1 : 0;
  }
  EXPECT_EQ(nearA.size(), within);
  for (const FieldCloud& c : nearA)
  {
    EXPECT_EQ(idsA.count(c.cellId), 1u);
  }
}

TEST(CloudField, BadInputIsRefusedWithAClearMessage)
{
  CloudFieldLayer layer = cumulusLayer(GeoCircle{ 45.0, 7.0, 10000.0 });
  layer.coverage = 1.5;
  EXPECT_EQ(message(layer), "error: cloud layer: coverage: expected a number in [0, 1], found 1.5");
  layer.coverage = std::nan("");
  EXPECT_EQ(message(layer), "error: cloud layer: coverage: expected a number in [0, 1], found nan");
  layer = cumulusLayer(GeoCircle{ 45.0, 7.0, 10000.0 });
  layer.topMslM = 1000.0;
  EXPECT_EQ(message(layer),
    "error: cloud layer: topMslM: expected metres above the base (1200) and at most 25000, "
    "found 1000");
  layer = cumulusLayer(GeoCircle{ 45.0, 7.0, -5.0 });
  EXPECT_EQ(message(layer),
    "error: cloud layer: region.radiusM: expected metres in (0, 2000000], found -5");
  layer = cumulusLayer(GeoCircle{ 91.0, 7.0, 5000.0 });
  EXPECT_EQ(message(layer),
    "error: cloud layer: region.centreLatDeg: expected degrees in [-90, 90], found 91");
  layer = cumulusLayer(LatLonBox{ 10.0, 91.0, 0.0, 1.0 });
  EXPECT_EQ(
    message(layer), "error: cloud layer: region.northDeg: expected degrees in [-90, 90], found 91");
  layer = cumulusLayer(LatLonBox{ 10.0, 5.0, 0.0, 1.0 });
  EXPECT_NE(message(layer).find("region.northDeg: expected degrees at least the south edge"),
    std::string::npos);
  layer = cumulusLayer(LatLonBox{ 0.0, 1.0, 5.0, 5.0 });
  EXPECT_NE(message(layer).find("region.eastDeg"), std::string::npos);
  layer = cumulusLayer(AroundObserver{ -1.0 });
  EXPECT_NE(message(layer).find("region.radiusM"), std::string::npos);
  layer = cumulusLayer(AroundObserver{ 1000.0 });
  layer.wind = { 270.0, 10.0 };
  EXPECT_NE(message(layer).find("windAnchor"), std::string::npos);
  layer = cumulusLayer(GeoCircle{ 45.0, 7.0, 10000.0 });
  layer.wind = { 270.0, 200.0 };
  EXPECT_NE(message(layer).find("wind.speedMps"), std::string::npos);
  layer = cumulusLayer(GeoCircle{ 45.0, 7.0, 10000.0 });
  layer.sizeScale = 0.0;
  EXPECT_NE(message(layer).find("sizeScale"), std::string::npos);
  layer = cumulusLayer(GeoCircle{ 45.0, 7.0, 10000.0 }, 1.0);
  layer.cellSizeM = 2000.0; // 4 km^2 cells for a 0.754 km^2 cloud at coverage 1
  EXPECT_NE(message(layer).find("cellSizeM: expected metres at most"), std::string::npos);
  layer.cellSizeM = 500.0;
  EXPECT_EQ(message(layer), "(no error)");

  // Queries: a region too large to enumerate, a bad observer, a bad time.
  const CloudField globe(cumulusLayer(LatLonBox{ -90.0, 90.0, -180.0, 180.0 }));
  EXPECT_THROW(globe.cloudsInRegion(0.0), InputError);
  const CloudField around(cumulusLayer(AroundObserver{ 1000.0 }));
  EXPECT_THROW(around.cloudsNear({ 91.0, 0.0, 0.0 }, 1000.0, 0.0), InputError);
  EXPECT_THROW(around.cloudsNear({ 0.0, 0.0, 0.0 }, -1.0, 0.0), InputError);
  EXPECT_THROW(around.cloudsNear({ 0.0, 0.0, 0.0 }, 1000.0, std::nan("")), InputError);
  EXPECT_THROW(around.cloudInCell(-1, 0.0), InputError);
  EXPECT_THROW(around.cloudInCell(around.grid().cellCount(), 0.0), InputError);
  EXPECT_THROW(around.cloudInCell(0, std::nan("")), InputError);
}
