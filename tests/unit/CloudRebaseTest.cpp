// Cloud rebase (CloudRebase.h): a cloud and its cached impostor carried into a re-centred render
// frame are the same in the world, and the impostor decisions from the carried eye are unchanged.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudRebase.h"
#include "cloudlayer/GeoFrame.h"

namespace
{
using namespace cloudlayer;

// A real re-centre 20 km north near the pole (0.18 degrees of turn).
RenderRebase polarRebase(FloatingOrigin& origin)
{
  const GeoFrame frame = origin.frame();
  const auto r = origin.update(frame.enuToEcef({ 0.0, 20100.0, 0.0 }));
  EXPECT_TRUE(r.has_value());
  return *r;
}
} // namespace

// Particles at an origin: world position before (old frame) and after (new frame) map to the same
// ECEF point within float rounding of the cloud-frame offsets (1 km: 0.1 mm) plus the double
// origin; the box and the capture likewise; the angular and parallax errors from the carried eye
// are the old ones (1e-9 degrees).
TEST(CloudRebase, CarriedCloudAndCaptureAreTheSameInTheWorld)
{
  FloatingOrigin origin = FloatingOrigin::pinnedHeight({ 88.0, -30.0, 0.0 }, 20000.0);
  const FloatingOrigin before = origin;
  const RenderRebase r = polarRebase(origin);
  Particles p;
  p.push_back(Particle{ { 300.0f, -200.0f, 150.0f }, 120.0f, 4.0f, 0.9f, glm::vec3(1.0f) });
  p.push_back(Particle{ { -800.0f, 500.0f, 20.0f }, 80.0f, 2.0f, 0.8f, glm::vec3(1.0f) });
  const glm::dvec3 cloudOrigin{ 5000.0, 12000.0, 1500.0 };
  const Particles q = rebaseParticles(p, r);
  const glm::dvec3 newOrigin = r.applyToPoint(cloudOrigin);
  for (std::size_t k = 0; k < p.size(); ++k)
  {
    const glm::dvec3 oldWorld =
      before.frame().enuToEcef(cloudOrigin + glm::dvec3(p.centre[k]));
    const glm::dvec3 newWorld = origin.frame().enuToEcef(newOrigin + glm::dvec3(q.centre[k]));
    EXPECT_LT(glm::distance(oldWorld, newWorld), 2e-4);
    EXPECT_EQ(q.radiusM[k], p.radiusM[k]);
    EXPECT_EQ(q.tau[k], p.tau[k]);
  }
  OrientedBox box;
  box.centre = cloudOrigin;
  box.halfExtentsM = { 900.0, 600.0, 300.0 };
  const OrientedBox moved = rebaseBox(box, r);
  const glm::dvec3 eyeOld{ 0.0, -3000.0, 11000.0 };
  const glm::dvec3 eyeNew = r.applyToPoint(eyeOld);
  EXPECT_NEAR(moved.signedDistance(eyeNew), box.signedDistance(eyeOld), 1e-6);
  EXPECT_NEAR(glm::determinant(moved.axes), 1.0, 1e-12);

  const ImpostorCapture capture = makeImpostorCapture(eyeOld, cloudOrigin, 1100.0, 128, 3);
  const ImpostorCapture carried = rebaseCapture(capture, r);
  EXPECT_EQ(carried.resolution, 128);
  EXPECT_EQ(carried.shadingVersion, 3u);
  EXPECT_DOUBLE_EQ(carried.radiusM, 1100.0);
  const glm::dvec3 laterOld = eyeOld + glm::dvec3(150.0, 400.0, -20.0);
  const glm::dvec3 laterNew = r.applyToPoint(laterOld);
  EXPECT_NEAR(impostorAngularErrorDeg(carried, laterNew), impostorAngularErrorDeg(capture, laterOld),
    1e-9);
  EXPECT_NEAR(impostorParallaxErrorDeg(carried, laterNew),
    impostorParallaxErrorDeg(capture, laterOld), 1e-9);
  EXPECT_NEAR(impostorAngularErrorDeg(carried, eyeNew), 0.0, 1e-6);
  // Not a no-op: the turn is real (0.18 degrees) and the translation 20 km.
  EXPECT_GT(glm::length(r.translationM), 19000.0);
  EXPECT_GT(std::acos(std::min(1.0, r.rotation[2][2])) * 180.0 / M_PI, 0.1);
}
