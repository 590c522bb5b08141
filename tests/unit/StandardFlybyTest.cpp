// Unit tests of cloudlayer/StandardFlyby.h: the flyby planned through a field of cumulus bounds
// comes out as CONTRACTS.md §8 asks when it is flown as a FlightPath and classified per frame.
#include "cloudlayer/StandardFlyby.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "cloudlayer/Errors.h"
#include "cloudlayer/FlightPathFile.h"
#include "cloudlayer/Random.h"

namespace
{

// The shipped configuration (this file is tests/unit/*.cpp).
const std::filesystem::path CONFIG_DIR =
  std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "config";

using cloudlayer::FlightSegment;
using cloudlayer::OrientedBox;

// A field like the standard one: `count` cumulus bounds over a 20 km square centred on the
// origin, bases 1,150 to 1,250 m, 500 to 1,500 m tall, 300 to 900 m across, turned at random.
std::vector<OrientedBox> cumulusField(int count, std::uint64_t seed)
{
  cloudlayer::Random random(seed);
  std::vector<OrientedBox> field;
  for (int i = 0; i < count; ++i)
  {
    OrientedBox box;
    const double base = random.uniform(1150.0, 1250.0);
    const double height = random.uniform(500.0, 1500.0);
    box.halfExtentsM =
      glm::dvec3(random.uniform(150.0, 450.0), random.uniform(150.0, 450.0), 0.5 * height);
    box.centre = glm::dvec3(
      random.uniform(-10000.0, 10000.0), random.uniform(-10000.0, 10000.0), base + 0.5 * height);
    const double yaw = random.uniform(0.0, std::numbers::pi);
    box.axes = glm::dmat3(glm::dvec3(std::cos(yaw), std::sin(yaw), 0.0),
      glm::dvec3(-std::sin(yaw), std::cos(yaw), 0.0),
      glm::dvec3(0.0, 0.0, 1.0));
    field.push_back(box);
  }
  return field;
}

const cloudlayer::GeodeticPosition ORIGIN{ 47.45, 8.56, 0.0 };

class StandardFlybyFields : public testing::TestWithParam<std::uint64_t>
{
};

TEST_P(StandardFlybyFields, SegmentsComeOutAsIntended)
{
  const std::vector<OrientedBox> field = cumulusField(150, GetParam());
  const cloudlayer::StandardFlyby plan = cloudlayer::planStandardFlyby(field, ORIGIN);
  ASSERT_EQ(plan.waypoints.size(), 4u);
  EXPECT_NE(plan.firstCloud, plan.secondCloud);
  const cloudlayer::FlightPath path(plan.waypoints);
  EXPECT_EQ(path.startTimeS(), 0.0);
  EXPECT_EQ(path.endTimeS(), 60.0);
  const cloudlayer::GeoFrame local(ORIGIN);

  // Fly it as the benchmark does: 1,800 frames at 1/30 s, classified by the field's bounds.
  double outsideBeforeFirstApproachS = -1.0;
  double insideS = 0.0;
  bool enteredFirst = false;
  bool enteredSecond = false;
  double previousAltitude = -1e9;
  for (int frame = 0; frame < 1800; ++frame)
  {
    const double t = frame * cloudlayer::FLYBY_FRAME_S;
    const cloudlayer::FlightPose pose = path.sample(t);
    const glm::dvec3 p = local.ecefToEnu(pose.positionEcefM);
    const FlightSegment segment = cloudlayer::flightSegmentAt(field, p);
    if (segment != FlightSegment::Outside && outsideBeforeFirstApproachS < 0.0)
    {
      outsideBeforeFirstApproachS = t;
    }
    if (segment == FlightSegment::Inside)
    {
      insideS += cloudlayer::FLYBY_FRAME_S;
      // Inside only during the 20 s through-window.
      EXPECT_GE(t, 20.0) << "frame " << frame;
      EXPECT_LE(t, 40.0) << "frame " << frame;
    }
    enteredFirst = enteredFirst || field[plan.firstCloud].contains(p);
    enteredSecond = enteredSecond || field[plan.secondCloud].contains(p);
    // Ground speed 80 m/s on the local line at the pass height, R / (R + h) of it on the ground;
    // tolerance 0.01 m/s: R varies by 0.3 % with latitude and direction (4e-3 m/s here).
    EXPECT_NEAR(pose.groundSpeedMps, 80.0 * 6371000.0 / (6371000.0 + plan.passHeightM), 0.01) << t;
    if (t >= 40.0)
    {
      EXPECT_GE(pose.position.heightM, previousAltitude - 1e-9) << "climbing at " << t;
    }
    previousAltitude = pose.position.heightM;
  }
  // About 20 s outside before the first approach (by construction no cloud within the switch
  // distance for the first 20 s; the geodesic is within centimetres of the planned line).
  EXPECT_GE(outsideBeforeFirstApproachS, 20.0 - cloudlayer::FLYBY_FRAME_S);
  EXPECT_LE(outsideBeforeFirstApproachS, 30.0);
  EXPECT_GT(insideS, 1.0);
  EXPECT_TRUE(enteredFirst);
  EXPECT_TRUE(enteredSecond);
  // At the end: above the layer's highest top by more than the switch distance, so outside, and
  // nose up.
  const cloudlayer::FlightPose end = path.sample(60.0);
  const glm::dvec3 endLocal = local.ecefToEnu(end.positionEcefM);
  EXPECT_GT(endLocal.z, plan.layerTopM + cloudlayer::DEFAULT_SWITCH_DISTANCE_M);
  EXPECT_EQ(cloudlayer::flightSegmentAt(field, endLocal), FlightSegment::Outside);
  EXPECT_GT(path.sample(50.0).pitchDeg, 5.0);
  // The pass is inside both clouds' vertical extents and near the bases (1,150 - 1,250 m).
  EXPECT_GT(plan.passHeightM, 1150.0);
  EXPECT_LT(plan.passHeightM, plan.layerTopM);
}

INSTANTIATE_TEST_SUITE_P(Seeds, StandardFlybyFields, testing::Values(1u, 2u, 3u, 2026u));

TEST(StandardFlyby, ShippedFileIsThePlanForTheReferenceField)
{
  // config/paths/standard_flyby.toml is the plan for the seed-2026 field at ORIGIN. Tolerances
  // 1e-9 degree (0.1 mm) and 1e-6 m: the file holds the plan's doubles exactly; the margin is
  // for another compiler's last-bit differences in the trigonometry.
  const cloudlayer::StandardFlyby plan =
    cloudlayer::planStandardFlyby(cumulusField(150, 2026), ORIGIN);
  const cloudlayer::FlightPathFile file =
    cloudlayer::loadFlightPathFile(CONFIG_DIR / "paths" / "standard_flyby.toml");
  ASSERT_EQ(file.waypoints.size(), plan.waypoints.size());
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
  {
    EXPECT_EQ(file.waypoints[i].timeS, plan.waypoints[i].timeS);
    EXPECT_NEAR(file.waypoints[i].latitudeDeg, plan.waypoints[i].latitudeDeg, 1e-9);
    EXPECT_NEAR(file.waypoints[i].longitudeDeg, plan.waypoints[i].longitudeDeg, 1e-9);
    EXPECT_NEAR(file.waypoints[i].altitudeMslM, plan.waypoints[i].altitudeMslM, 1e-6);
    EXPECT_EQ(file.waypoints[i].attitude.mode, cloudlayer::AttitudeMode::AlongPath);
  }
}

TEST(StandardFlyby, TwoCloudsInARow)
{
  // Two 400 m cubes 700 m apart along east, nothing else: the pass goes east through both, with
  // the through-window centred on them (A entered at 20 + (1600 - 1100) / 2 / 80 s = 23.125 s).
  std::vector<OrientedBox> clouds(2);
  clouds[0].centre = glm::dvec3(0.0, 0.0, 1400.0);
  clouds[1].centre = glm::dvec3(700.0, 0.0, 1400.0);
  clouds[0].halfExtentsM = clouds[1].halfExtentsM = glm::dvec3(200.0);
  const cloudlayer::StandardFlyby plan = cloudlayer::planStandardFlyby(clouds, ORIGIN);
  EXPECT_EQ(plan.firstCloud, 0u);
  EXPECT_EQ(plan.secondCloud, 1u);
  EXPECT_NEAR(plan.passHeightM, 1400.0, 1e-9);
  EXPECT_NEAR(plan.layerTopM, 1600.0, 1e-9);
  ASSERT_EQ(plan.waypointsLocalM.size(), 4u);
  // Start: the window [-200 - 250, ...] starts at x = -450, the approach 1,600 m before it.
  // Tolerance 1 cm: the waypoints are at one altitude, the local z sags by d^2 / 2R (0.3 m at
  // 2 km), which moves x by a few micrometres.
  EXPECT_NEAR(plan.waypointsLocalM[0].x, -2050.0, 0.01);
  EXPECT_NEAR(plan.waypointsLocalM[1].x, -450.0, 0.01);
  // The climb's 450 m rise is along the end's own vertical, tilted by 2750 / R from the local
  // frame's z: 0.19 m further east.
  EXPECT_NEAR(plan.waypointsLocalM[3].x, 2750.0 + 450.0 * 2750.0 / 6371000.0, 0.01);
  // The end: the layer top + switch distance + clearance, less the sag at 2.75 km (0.6 m).
  EXPECT_NEAR(plan.waypointsLocalM[3].z, 1600.0 + 200.0 + cloudlayer::FLYBY_TOP_CLEARANCE_M, 1.0);
  EXPECT_NEAR(plan.waypointsLocalM[1].z, 1400.0, 0.1); // the window's middle is at x = 350
  for (const glm::dvec3& p : plan.waypointsLocalM)
  {
    EXPECT_NEAR(p.y, 0.0, 0.01);
  }
}

TEST(StandardFlyby, RefusesFieldsItCannotFly)
{
  std::vector<OrientedBox> one(1);
  one[0].halfExtentsM = glm::dvec3(100.0);
  EXPECT_THROW(cloudlayer::planStandardFlyby(one, ORIGIN), cloudlayer::InputError);
  // Two clouds 5 km apart: no 20 s window holds both.
  std::vector<OrientedBox> far(2);
  far[0].halfExtentsM = far[1].halfExtentsM = glm::dvec3(100.0);
  far[1].centre = glm::dvec3(5000.0, 0.0, 0.0);
  try
  {
    cloudlayer::planStandardFlyby(far, ORIGIN);
    FAIL() << "no error";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_NE(
      std::string(e.what()).find("standard flyby: clouds: expected two clouds within 1200 m"),
      std::string::npos)
      << e.what();
  }
  // Different heights that do not overlap: no level pass through both.
  std::vector<OrientedBox> stacked(2);
  stacked[0].halfExtentsM = stacked[1].halfExtentsM = glm::dvec3(100.0);
  stacked[1].centre = glm::dvec3(500.0, 0.0, 500.0);
  EXPECT_THROW(cloudlayer::planStandardFlyby(stacked, ORIGIN), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::planStandardFlyby(far, ORIGIN, -1.0), cloudlayer::InputError);
}

} // namespace
