// Unit tests of cloudlayer/SplitImpostor.h: the split plane, when a split capture goes stale
// (the whole-cloud reasons, then the object moving off the split plane), and where the two quads
// lie (behind / in front of the object's box for the capture eye and for a moved eye).
#include "cloudlayer/SplitImpostor.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace
{
using namespace cloudlayer;

OrientedBox box(glm::dvec3 centre, glm::dvec3 half)
{
  OrientedBox b;
  b.centre = centre;
  b.halfExtentsM = half;
  return b;
}

const glm::dvec3 EYE(0.0, 0.0, 1500.0);
const glm::dvec3 CLOUD_CENTRE(0.0, 3000.0, 1500.0);
const double CLOUD_RADIUS = 600.0;
const OrientedBox AIRCRAFT = box({ 30.0, 2900.0, 1510.0 }, { 20.0, 18.0, 4.0 });

SplitImpostorCapture captureAt(const glm::dvec3& eye, const OrientedBox& object)
{
  SplitImpostorCapture c;
  c.capture = makeImpostorCapture(eye, CLOUD_CENTRE, CLOUD_RADIUS, 256, 3);
  const SplitPlane p = splitPlaneFor(eye, CLOUD_CENTRE, object);
  c.axis = p.axis;
  c.splitDepthM = p.depthM;
  return c;
}

// The corners' depths along `axis` from `from`.
DepthExtent cornersDepth(const OrientedBox& b, const glm::dvec3& from, const glm::dvec3& axis)
{
  DepthExtent e{ 1e300, 0.0, -1e300 };
  for (int k = 0; k < 8; ++k)
  {
    const glm::dvec3 s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    const double d = glm::dot(b.centre + b.axes * (s * b.halfExtentsM) - from, axis);
    e.nearM = std::min(e.nearM, d);
    e.farM = std::max(e.farM, d);
  }
  return e;
}
} // namespace

TEST(SplitImpostor, PlaneIsThroughTheObjectCentreAlongTheCaptureAxis)
{
  const SplitPlane p = splitPlaneFor(EYE, CLOUD_CENTRE, AIRCRAFT);
  EXPECT_NEAR(glm::length(p.axis), 1.0, 1e-12);
  EXPECT_NEAR(p.axis.y, 1.0, 1e-12);
  EXPECT_NEAR(p.depthM, 2900.0, 1e-9); // the aircraft's centre, 2,900 m ahead along +y
  EXPECT_NEAR(p.object.nearM, 2882.0, 1e-9);
  EXPECT_NEAR(p.object.farM, 2918.0, 1e-9);
  EXPECT_THROW(splitPlaneFor(CLOUD_CENTRE, CLOUD_CENTRE, AIRCRAFT), InputError);
  EXPECT_THROW(splitPlaneFor(glm::dvec3(NAN, 0, 0), CLOUD_CENTRE, AIRCRAFT), InputError);
}

TEST(SplitImpostor, StaleWhenTheObjectMovesOffThePlaneByMoreThanTheTolerance)
{
  const std::optional<SplitImpostorCapture> c = captureAt(EYE, AIRCRAFT);
  // Same eye, same object: valid.
  SplitImpostorDecision d = decideSplitImpostor(c, EYE, 256, 3, 0.125, AIRCRAFT, 5.0);
  EXPECT_FALSE(d.regenerate);
  EXPECT_EQ(d.reason, SplitReason::Valid);
  EXPECT_NEAR(d.splitOffsetM, 0.0, 1e-9);
  // Moved across the view (in the plane): the partition is the same.
  OrientedBox moved = AIRCRAFT;
  moved.centre.x += 80.0;
  moved.centre.z -= 30.0;
  d = decideSplitImpostor(c, EYE, 256, 3, 0.125, moved, 5.0);
  EXPECT_FALSE(d.regenerate);
  // Along the axis by exactly the tolerance: kept; by more: regenerated.
  moved = AIRCRAFT;
  moved.centre.y += 5.0;
  d = decideSplitImpostor(c, EYE, 256, 3, 0.125, moved, 5.0);
  EXPECT_FALSE(d.regenerate);
  EXPECT_NEAR(d.splitOffsetM, 5.0, 1e-9);
  moved.centre.y -= 5.5; // 0.5 m toward the eye from the captured plane
  d = decideSplitImpostor(c, EYE, 256, 3, 0.125, moved, 0.4);
  EXPECT_TRUE(d.regenerate);
  EXPECT_EQ(d.reason, SplitReason::SplitMoved);
  EXPECT_NEAR(d.splitOffsetM, 0.5, 1e-9);
}

TEST(SplitImpostor, WholeCloudReasonsComeFirst)
{
  const std::optional<SplitImpostorCapture> c = captureAt(EYE, AIRCRAFT);
  SplitImpostorDecision d = decideSplitImpostor(std::nullopt, EYE, 256, 3, 0.125, AIRCRAFT, 5.0);
  EXPECT_TRUE(d.regenerate);
  EXPECT_EQ(d.reason, SplitReason::Impostor);
  EXPECT_EQ(d.impostor.reason, ImpostorReason::NoCapture);
  d = decideSplitImpostor(c, EYE, 256, 4, 0.125, AIRCRAFT, 5.0);
  EXPECT_EQ(d.impostor.reason, ImpostorReason::ShadingChanged);
  EXPECT_EQ(d.reason, SplitReason::Impostor);
  d = decideSplitImpostor(c, EYE, 512, 3, 0.125, AIRCRAFT, 5.0);
  EXPECT_EQ(d.impostor.reason, ImpostorReason::ResolutionRose);
  // The eye 100 m sideways at 3 km: far past 0.125 degrees of parallax on a 600 m sphere.
  d = decideSplitImpostor(c, EYE + glm::dvec3(100.0, 0.0, 0.0), 256, 3, 0.125, AIRCRAFT, 5.0);
  EXPECT_TRUE(d.regenerate);
  EXPECT_EQ(d.impostor.reason, ImpostorReason::AngularError);
  EXPECT_THROW(decideSplitImpostor(c, EYE, 256, 3, 0.125, AIRCRAFT, -1.0), InputError);
  EXPECT_THROW(decideSplitImpostor(c, EYE, 256, 3, 0.125, AIRCRAFT, NAN), InputError);
}

TEST(SplitImpostor, QuadsLieBehindAndInFrontOfTheObjectBox)
{
  const SplitImpostorCapture c = captureAt(EYE, AIRCRAFT);
  // From the capture eye, and with the object moved within the tolerance and an eye moved a
  // little (the quads follow the current box without a capture).
  OrientedBox moved = AIRCRAFT;
  moved.centre += glm::dvec3(15.0, 4.0, -6.0);
  for (const auto& [object, eye] :
    { std::pair{ AIRCRAFT, EYE }, std::pair{ moved, EYE + glm::dvec3(2.0, 10.0, 1.0) } })
  {
    const SplitQuadDistances q = splitQuadDistances(c, object, eye, 1.0);
    const DepthExtent corners = cornersDepth(object, c.capture.eye, c.axis);
    EXPECT_GT(q.farM, corners.farM);
    EXPECT_LT(q.nearM, corners.nearM);
    EXPECT_FALSE(q.nearClamped);
    // Margins: 1e-3 of the far depth (about 2.9 m here), no more.
    EXPECT_NEAR(q.farM - corners.farM, 1e-3 * corners.farM, 1e-9);
    EXPECT_NEAR(corners.nearM - q.nearM, 1e-3 * corners.farM, 1e-9);
  }
  // An object reaching past the camera's near distance: the near quad stays minAheadM ahead of
  // the eye (so it is not clipped), and says so; the far quad stays behind it.
  const glm::dvec3 closeEye = AIRCRAFT.centre - glm::dvec3(0.0, 18.5, 0.0);
  const SplitQuadDistances q = splitQuadDistances(c, AIRCRAFT, closeEye, 1.0);
  EXPECT_TRUE(q.nearClamped);
  EXPECT_NEAR(q.nearM, glm::dot(closeEye - c.capture.eye, c.axis) + 1.0, 1e-9);
  EXPECT_GE(q.farM, q.nearM);
  EXPECT_THROW(splitQuadDistances(c, AIRCRAFT, EYE, 0.0), InputError);
}

TEST(SplitImpostor, AxisAlignedBoxFromBounds)
{
  const OrientedBox b = axisAlignedBox({ -1.0, 2.0, 10.0 }, { 3.0, 2.0, 14.0 });
  EXPECT_EQ(b.centre, glm::dvec3(1.0, 2.0, 12.0));
  EXPECT_EQ(b.halfExtentsM, glm::dvec3(2.0, 0.0, 2.0));
  EXPECT_EQ(b.axes, glm::dmat3(1.0));
  EXPECT_TRUE(b.contains({ 3.0, 2.0, 10.0 }));
  EXPECT_THROW(axisAlignedBox({ 1.0, 0.0, 0.0 }, { 0.0, 1.0, 1.0 }), InputError);
  EXPECT_THROW(axisAlignedBox({ 0.0, 0.0, 0.0 }, { INFINITY, 1.0, 1.0 }), InputError);
}
