// Unit tests of cloudlayer/BenchFields.h: the benchmark's fields hold what CONTRACTS.md §8 and
// issue #7 ask for (counts, particles, extent, bases), and the standard flyby can be planned on
// the standard field's real cloud bounds and flies outside -> inside -> above.
#include "cloudlayer/BenchFields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/CloudInstance.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/StandardFlyby.h"

namespace
{
using namespace cloudlayer;

std::vector<OrientedBox> renderBounds(const std::vector<FieldCloud>& clouds, std::size_t particles)
{
  const FloatingOrigin origin(BENCH_FIELD_ORIGIN, MAX_RECENTRE_DISTANCE_M);
  std::vector<OrientedBox> out;
  for (const CloudInstance& instance : makeCloudInstances(clouds, origin, particles))
  {
    out.push_back(fitBounds(instance.renderParticles()));
  }
  return out;
}

TEST(BenchFields, StandardFieldHasTheContractsCloudsOverA20KmSquare)
{
  const CloudField field(standardFlybyLayer());
  const std::vector<FieldCloud> clouds = field.cloudsInRegion(0.0);
  // CONTRACTS.md §8: at least 150 cumulus, at least 150k particles.
  EXPECT_GE(clouds.size(), 150u);
  EXPECT_GE(clouds.size() * STANDARD_FLYBY_PARTICLES_PER_CLOUD, 150000u);
  // The expected count is coverage * area / footprint (CloudField.h); a binomial count of ~212
  // has a standard deviation under 15, so +-3 sigma is +-45.
  const double expected = STANDARD_FLYBY_COVERAGE * 4.0 * STANDARD_FLYBY_HALF_SIDE_M *
                          STANDARD_FLYBY_HALF_SIDE_M / field.footprintM2();
  EXPECT_NEAR(double(clouds.size()), expected, 45.0);
  const GeoFrame local(BENCH_FIELD_ORIGIN);
  for (const FieldCloud& c : clouds)
  {
    EXPECT_EQ(c.build.type, CloudType::CumulusHumilis);
    // Bases in the layer's lowest tenth: 1,200 to 1,300 m MSL (near 1,200 m).
    EXPECT_GE(c.position.heightM, 1200.0 - 1e-6);
    EXPECT_LE(c.position.heightM, 1300.0 + 1e-6);
    // Base centres in the square. Tolerance 20 m: the box's edges are lines of latitude and
    // longitude through the corners, which bow from the ENU square by d^2 tan(lat) / 2R
    // (9 m at 10 km and 47 degrees).
    const glm::dvec3 p = c.enuM(local);
    EXPECT_LE(std::abs(p.x), STANDARD_FLYBY_HALF_SIDE_M + 20.0);
    EXPECT_LE(std::abs(p.y), STANDARD_FLYBY_HALF_SIDE_M + 20.0);
  }
  // The particles the benchmark draws: every cloud has its particle count.
  const FloatingOrigin origin(BENCH_FIELD_ORIGIN, MAX_RECENTRE_DISTANCE_M);
  EXPECT_EQ(makeCloudInstance(clouds.front(), origin, STANDARD_FLYBY_PARTICLES_PER_CLOUD)
              .particles.size(),
    STANDARD_FLYBY_PARTICLES_PER_CLOUD);
}

class BenchFieldsSquares : public testing::TestWithParam<double>
{
};

TEST_P(BenchFieldsSquares, StandardFlybyFliesThroughTheRealField)
{
  const std::vector<FieldCloud> clouds =
    CloudField(standardFlybyLayer(BENCH_FIELD_ORIGIN, GetParam())).cloudsInRegion(0.0);
  const std::vector<OrientedBox> bounds = renderBounds(clouds, STANDARD_FLYBY_PARTICLES_PER_CLOUD);
  const StandardFlyby plan = planStandardFlyby(bounds, BENCH_FIELD_ORIGIN);
  const FlightPath path(plan.waypoints);
  const GeoFrame local(BENCH_FIELD_ORIGIN);
  double firstNotOutsideS = -1.0;
  double insideS = 0.0;
  for (int frame = 0; frame < 1800; ++frame)
  {
    const double t = frame * FLYBY_FRAME_S;
    const glm::dvec3 p = local.ecefToEnu(path.sample(t).positionEcefM);
    const FlightSegment segment = flightSegmentAt(bounds, p);
    if (segment != FlightSegment::Outside && firstNotOutsideS < 0.0)
    {
      firstNotOutsideS = t;
    }
    insideS += segment == FlightSegment::Inside ? FLYBY_FRAME_S : 0.0;
  }
  // About 20 s outside first (the planner's guarantee, to one frame), time inside clouds (the
  // two it passes through), and above the layer at the end.
  EXPECT_GE(firstNotOutsideS, 20.0 - FLYBY_FRAME_S);
  EXPECT_GT(insideS, 2.0);
  const glm::dvec3 end = local.ecefToEnu(path.sample(60.0).positionEcefM);
  EXPECT_EQ(flightSegmentAt(bounds, end), FlightSegment::Outside);
  EXPECT_GT(end.z, plan.layerTopM);
  // The pass is at the clouds' level: bases near 1,200 m, and below the layer's top.
  EXPECT_GT(plan.passHeightM, 1200.0);
  EXPECT_LT(plan.passHeightM, plan.layerTopM);
}

// The standard square and the smoke suite's smaller one.
INSTANTIATE_TEST_SUITE_P(HalfSides, BenchFieldsSquares,
  testing::Values(STANDARD_FLYBY_HALF_SIDE_M, SMOKE_FLYBY_HALF_SIDE_M));

TEST(BenchFields, SmokeSquareHoldsTheStandardFieldsMiddleClouds)
{
  const std::vector<FieldCloud> all = CloudField(standardFlybyLayer()).cloudsInRegion(0.0);
  const std::vector<FieldCloud> smoke =
    CloudField(standardFlybyLayer(BENCH_FIELD_ORIGIN, SMOKE_FLYBY_HALF_SIDE_M)).cloudsInRegion(0.0);
  // The same weather: every cloud of the small square is one of the big one's, at the same place
  // (cells are global, CloudField.h).
  ASSERT_GE(smoke.size(), 10u);
  for (const FieldCloud& c : smoke)
  {
    bool found = false;
    for (const FieldCloud& d : all)
    {
      found = found || (d.cellId == c.cellId && glm::length(d.ecefM - c.ecefM) < 1e-6);
    }
    EXPECT_TRUE(found) << c.cellId;
  }
  EXPECT_THROW(standardFlybyLayer(BENCH_FIELD_ORIGIN, 500.0), InputError);
}

TEST(BenchFields, FarFieldHasThousandsOfCloudsTo50Km)
{
  const CloudField field(farFieldLayer());
  const std::vector<FieldCloud> clouds = field.cloudsInRegion(0.0);
  // Issue #7: at least 2,000 clouds to 50 km (2/8 of mediocris: about 2,600).
  EXPECT_GE(clouds.size(), 2000u);
  double farthest = 0.0;
  for (const FieldCloud& c : clouds)
  {
    double s = 0.0;
    GeographicLib::Geodesic::WGS84().Inverse(BENCH_FIELD_ORIGIN.latitudeDeg,
      BENCH_FIELD_ORIGIN.longitudeDeg, c.position.latitudeDeg, c.position.longitudeDeg, s);
    EXPECT_LE(s, FAR_FIELD_RADIUS_M + 1e-3);
    farthest = std::max(farthest, s);
  }
  // It reaches out to 50 km: the farthest cloud within a cell (about 870 m) of the edge.
  EXPECT_GT(farthest, FAR_FIELD_RADIUS_M - 1000.0);
}

TEST(BenchFields, FarFieldFlightIsLevelAboveTheLayerAt80MetresPerSecond)
{
  const FlightPath path(farFieldFlight(20.0));
  EXPECT_EQ(path.startTimeS(), 0.0);
  EXPECT_EQ(path.endTimeS(), 20.0);
  const FlightPose mid = path.sample(10.0);
  // Tolerance 0.05 m/s: the legs are placed on the local frame's east axis, which leaves the
  // ellipsoid's surface by d^2 / 2R (0.05 m at 800 m), so the geodesic is shorter by a few ppm.
  EXPECT_NEAR(mid.groundSpeedMps, FLYBY_SPEED_MPS, 0.05);
  EXPECT_NEAR(mid.position.heightM, FAR_FIELD_FLIGHT_ALTITUDE_M, 1e-6);
  EXPECT_NEAR(mid.pitchDeg, FAR_FIELD_FLIGHT_PITCH_DEG, 1e-9);
  EXPECT_NEAR(mid.headingDeg, 90.0, 1e-9);
  // Above the far field's tops by more than the switch distance (its first 300 clouds' bounds,
  // as the benchmark builds them), so the whole flight is `outside`.
  std::vector<FieldCloud> clouds = CloudField(farFieldLayer()).cloudsInRegion(0.0);
  clouds.resize(300);
  double top = 0.0;
  for (const OrientedBox& box : renderBounds(clouds, FAR_FIELD_PARTICLES_PER_CLOUD))
  {
    double reach = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      reach += std::abs(box.axes[i].z) * box.halfExtentsM[i];
    }
    top = std::max(top, box.centre.z + reach);
  }
  EXPECT_GT(FAR_FIELD_FLIGHT_ALTITUDE_M, top + DEFAULT_SWITCH_DISTANCE_M);
}

TEST(BenchFields, RefusesBadInput)
{
  EXPECT_THROW(farFieldFlight(0.0), InputError);
  EXPECT_THROW(farFieldFlight(std::nan("")), InputError);
  EXPECT_THROW(standardFlybyLayer(GeodeticPosition{ 91.0, 0.0, 0.0 }), InputError);
  EXPECT_THROW(standardFlybyLayer(GeodeticPosition{ 89.95, 0.0, 0.0 }), InputError);
  EXPECT_THROW(farFieldLayer(GeodeticPosition{ 0.0, std::nan(""), 0.0 }), InputError);
}

} // namespace
