// Unit tests of cloudlayer/RenderCamera.h: a flight path's pose in the floating-origin render
// frame, re-centring as the camera flies.
#include "cloudlayer/RenderCamera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

namespace
{

using cloudlayer::FlightPath;
using cloudlayer::FloatingOrigin;
using cloudlayer::Waypoint;

Waypoint wp(double t, double lat, double lon, double alt)
{
  Waypoint w;
  w.timeS = t;
  w.latitudeDeg = lat;
  w.longitudeDeg = lon;
  w.altitudeMslM = alt;
  return w;
}

TEST(RenderCamera, LongFlightStaysNearTheRenderOrigin)
{
  // About 500 km (Paris -> Lyon -> Geneva) at about 250 m/s, one frame per second: the render
  // frame re-centres whenever the camera is 2 km out, so the camera's render position never
  // exceeds 2 km, where a float carries at most 2000 * 2^-24 = 0.12 mm of rounding.
  const FlightPath path({ wp(0.0, 48.86, 2.35, 10000.0),
    wp(1600.0, 45.76, 4.84, 9000.0),
    wp(2000.0, 46.20, 6.14, 3000.0) });
  ASSERT_GT(path.totalLengthM(), 480e3);
  FloatingOrigin origin(path.sample(0.0).position);
  double farthest = 0.0;
  double worstRoundTripM = 0.0;
  double worstDirection = 0.0;
  std::uint64_t rebases = 0;
  for (int second = 0; second <= 2000; ++second)
  {
    const cloudlayer::FlownCamera camera = cloudlayer::flyCamera(path, origin, second);
    farthest = std::max(farthest, double(glm::length(camera.render.positionM)));
    // Back to ECEF: the float position is the pose to float rounding (tolerance 1 mm, eight
    // times the 0.12 mm bound).
    worstRoundTripM = std::max(worstRoundTripM,
      glm::distance(origin.fromRender(camera.render.positionM), camera.pose.positionEcefM));
    // The render axes are the pose's ECEF axes (tolerance 1e-6: float unit vectors).
    worstDirection = std::max(worstDirection,
      glm::distance(origin.fromRenderDirection(camera.render.forward), camera.pose.forwardEcef));
    worstDirection = std::max(worstDirection,
      glm::distance(origin.fromRenderDirection(camera.render.up), camera.pose.upEcef));
    EXPECT_NEAR(glm::dot(camera.render.forward, camera.render.up), 0.0f, 1e-6f);
    if (camera.rebase)
    {
      ++rebases;
      EXPECT_LT(glm::length(camera.render.positionM), 1e-3f); // re-centred on the camera
    }
  }
  EXPECT_LE(farthest, cloudlayer::DEFAULT_RECENTRE_DISTANCE_M);
  EXPECT_LT(worstRoundTripM, 1e-3);
  EXPECT_LT(worstDirection, 1e-6);
  // 500 km in steps of about 250 m past a 2 km radius: about one re-centre every 8 frames.
  EXPECT_EQ(rebases, origin.rebaseCount());
  EXPECT_GT(origin.rebaseCount(), 200u);
  EXPECT_LT(origin.rebaseCount(), 300u);
}

TEST(RenderCamera, RecentringFrameReportsTheRebase)
{
  // 100 m/s east: at 2 km from the origin (t = 20 s) nothing happens, past it (21 s) the frame
  // re-centres on the camera and the camera is at the render origin.
  const FlightPath path({ wp(0.0, 0.0, 0.0, 1000.0),
    wp(100.0, 0.0, 10000.0 / 6378137.0 * 180.0 / std::numbers::pi, 1000.0) });
  FloatingOrigin origin(path.sample(0.0).position);
  const cloudlayer::FlownCamera at20 = cloudlayer::flyCamera(path, origin, 19.9);
  EXPECT_FALSE(at20.rebase.has_value());
  // 1,990 m of equator at sea level are (a + 1000) / a times longer at 1,000 m.
  EXPECT_NEAR(at20.render.positionM.x, 1990.0 * (6378137.0 + 1000.0) / 6378137.0, 0.01);
  const cloudlayer::FlownCamera at21 = cloudlayer::flyCamera(path, origin, 21.0);
  ASSERT_TRUE(at21.rebase.has_value());
  EXPECT_LT(glm::length(at21.render.positionM), 1e-3f);
  // The view along the path is east in the new frame too.
  EXPECT_NEAR(at21.render.forward.x, 1.0f, 1e-6f);
  EXPECT_NEAR(at21.render.up.z, 1.0f, 1e-6f);
}

TEST(RenderCamera, RenderPoseWithoutRecentringIsTheEnuOffset)
{
  // renderCameraPose alone never moves the frame: 20 km out the camera sits 20 km from the
  // origin, in the origin's ENU axes.
  const FlightPath path(
    { wp(0.0, 60.0, 10.0, 500.0), wp(100.0, 60.0 + 20000.0 / 111412.0, 10.0, 500.0) });
  const FloatingOrigin origin(path.sample(0.0).position);
  const cloudlayer::FlightPose end = path.sample(100.0);
  const cloudlayer::RenderCameraPose render = cloudlayer::renderCameraPose(end, origin);
  const glm::dvec3 expected = origin.frame().ecefToEnu(end.positionEcefM);
  EXPECT_LT(glm::distance(glm::dvec3(render.positionM), expected), 2e-3); // float at 20 km: 1.2 mm
  EXPECT_NEAR(render.positionM.y, 20000.0f, 20.0f);
  EXPECT_EQ(origin.rebaseCount(), 0u);
}

} // namespace
