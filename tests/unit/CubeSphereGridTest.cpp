#include <cmath>
#include <cstdint>
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CubeSphereGrid.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"

namespace
{
using namespace cloudlayer;
constexpr double PI = 3.14159265358979323846;

// A direction within `radius` of `centre`, uniform in angle and distance (not in area: the test
// wants points near the rim as often as near the centre).
glm::dvec3 pointInCap(const SphericalCap& cap, Random& rng)
{
  const glm::dvec3 helper =
    std::abs(cap.centre.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 e1 = glm::normalize(glm::cross(helper, cap.centre));
  const glm::dvec3 e2 = glm::cross(cap.centre, e1);
  double c = 1.0;
  double s = 0.0;
  rng.unitCircle(c, s);
  const double d = cap.radiusRad * std::sqrt(rng.uniform());
  return std::cos(d) * cap.centre + std::sin(d) * (c * e1 + s * e2);
}

glm::dvec3 randomDirection(Random& rng)
{
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  do
  {
    rng.unitBall(x, y, z);
  } while (x * x + y * y + z * z < 1e-6);
  return glm::normalize(glm::dvec3(x, y, z));
}
} // namespace

TEST(CubeSphereGrid, IdsRoundTrip)
{
  const CubeSphereGrid grid(1000);
  Random rng(7);
  for (int k = 0; k < 1000; ++k)
  {
    const auto id = static_cast<std::int64_t>(rng.below(std::uint64_t(grid.cellCount())));
    const CubeSphereCell c = grid.cell(id);
    ASSERT_GE(c.face, 0);
    ASSERT_LT(c.face, 6);
    ASSERT_EQ(grid.id(c), id);
  }
}

// Directions inside a cell map back to it; every direction maps to some cell that holds it.
TEST(CubeSphereGrid, CellOfInvertsDirection)
{
  const CubeSphereGrid grid(997);
  Random rng(11);
  for (int k = 0; k < 2000; ++k)
  {
    const auto id = static_cast<std::int64_t>(rng.below(std::uint64_t(grid.cellCount())));
    const CubeSphereCell c = grid.cell(id);
    const double a = rng.uniform(0.01, 0.99);
    const double b = rng.uniform(0.01, 0.99);
    const glm::dvec3 d = grid.direction(c, a, b);
    ASSERT_NEAR(glm::length(d), 1.0, 1e-15);
    ASSERT_EQ(grid.id(grid.cellOf(d)), id);
  }
  // The poles and the antimeridian are face centres.
  EXPECT_EQ(grid.cellOf(glm::dvec3(0, 0, 1)).face, 4);
  EXPECT_EQ(grid.cellOf(glm::dvec3(0, 0, -1)).face, 5);
  EXPECT_EQ(grid.cellOf(glm::dvec3(-1, 0, 0)).face, 2);
  EXPECT_EQ(grid.cellOf(glm::dvec3(-1, 1e-12, 0)).face, 2);
  EXPECT_EQ(grid.cellOf(glm::dvec3(-1, -1e-12, 0)).face, 2);
}

// The exact solid angles tile the sphere: 4 pi to rounding (1e-12 over 6 * 49 cells), and a
// face centre's cell is sqrt(2) times a face edge middle's (CubeSphereGrid.h), to 1% at 101.
TEST(CubeSphereGrid, SolidAnglesTileTheSphere)
{
  const CubeSphereGrid grid(7);
  double total = 0.0;
  for (std::int64_t id = 0; id < grid.cellCount(); ++id)
  {
    total += grid.cellSolidAngle(grid.cell(id));
  }
  EXPECT_NEAR(total, 4.0 * PI, 1e-12);

  const CubeSphereGrid fine(101);
  const double centre = fine.cellSolidAngle({ 0, 50, 50 });
  const double edgeMiddle = fine.cellSolidAngle({ 0, 100, 50 });
  const double corner = fine.cellSolidAngle({ 0, 100, 100 });
  EXPECT_NEAR(centre / (fine.stepRad() * fine.stepRad()), 1.0, 1e-3);
  EXPECT_NEAR(edgeMiddle / centre, 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_NEAR(corner / centre, 4.0 / std::pow(3.0, 1.5), 0.01);
}

// forEachCellNear never misses a cell that holds a point of the cap: caps at the poles, on the
// antimeridian, on face edges and corners, small and large, each with 400 random points.
TEST(CubeSphereGrid, CellsNearACapHoldEveryPointOfIt)
{
  const CubeSphereGrid grid(500);
  Random rng(3);
  std::vector<SphericalCap> caps = {
    { glm::dvec3(0, 0, 1), 0.01 },
    { glm::dvec3(0, 0, -1), 0.2 },
    { glm::dvec3(-1, 0, 0), 0.05 },
    { glm::normalize(glm::dvec3(1, 1, 0)), 0.03 },
    { glm::normalize(glm::dvec3(1, 1, 1)), 0.04 },
    { glm::normalize(glm::dvec3(-1, 1, -1)), 0.5 },
    { glm::dvec3(1, 0, 0), 1.2 },
  };
  for (int k = 0; k < 20; ++k)
  {
    caps.push_back({ randomDirection(rng), rng.uniform(0.001, 0.3) });
  }
  for (const SphericalCap& cap : caps)
  {
    std::set<std::int64_t> visited;
    grid.forEachCellNear(cap, [&](const CubeSphereCell& c) { visited.insert(grid.id(c)); });
    EXPECT_EQ(std::int64_t(visited.size()), grid.countCellsNear(cap));
    for (int p = 0; p < 400; ++p)
    {
      const glm::dvec3 d = pointInCap(cap, rng);
      ASSERT_TRUE(visited.count(grid.id(grid.cellOf(d))) == 1)
        << "cap centre (" << cap.centre.x << ", " << cap.centre.y << ", " << cap.centre.z
        << ") radius " << cap.radiusRad;
    }
  }
}

// Visiting stays near the cap: a cap of radius r visits at most 3 times the cells its own area
// needs at the smallest cells (its bounding box in the face angles is 4/pi of its area, cells
// are 0.707 to 1 of nominal area), not the globe.
TEST(CubeSphereGrid, CellsNearACapAreFew)
{
  const CubeSphereGrid grid(10000);
  const double r = 0.008; // 50 km on the Earth
  for (const glm::dvec3& centre : { glm::dvec3(0, 0, 1),
         glm::dvec3(1, 0, 0),
         glm::normalize(glm::dvec3(1, 1, 0)),
         glm::normalize(glm::dvec3(1, 1, 1)) })
  {
    const double needed = PI * r * r / (0.707 * grid.stepRad() * grid.stepRad());
    const std::int64_t n = grid.countCellsNear({ centre, r });
    EXPECT_GT(double(n), 0.7 * needed);
    EXPECT_LT(double(n), 3.0 * needed);
  }
}

TEST(CubeSphereGrid, RejectsBadSizes)
{
  EXPECT_THROW(CubeSphereGrid(0), InputError);
  EXPECT_THROW(CubeSphereGrid(CubeSphereGrid::MAX_CELLS_PER_EDGE + 1), InputError);
  EXPECT_THROW(CubeSphereGrid::withCellSize(-1.0, 6.4e6), InputError);
  EXPECT_THROW(CubeSphereGrid::withCellSize(std::nan(""), 6.4e6), InputError);
  EXPECT_THROW(CubeSphereGrid::withCellSize(1000.0, 0.0), InputError);
  EXPECT_EQ(CubeSphereGrid::withCellSize(1000.0, 6.4e6).cellsPerEdge(),
    std::int64_t(std::round(6.4e6 * PI / 2.0 / 1000.0)));
}
