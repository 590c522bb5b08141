// Unit tests of cloudlayer/FarFieldCaptures.h: which sector captures are mandatory, the urgency
// of stale ones, and the budget (mandatory always served, stale by urgency within what is left).
#include "cloudlayer/FarFieldCaptures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace
{
using namespace cloudlayer;

SectorDecision verdict(SectorVerdict v, double errDeg = 0.0, double moved = 0.0, double maxMove = 100.0)
{
  SectorDecision d;
  d.verdict = v;
  d.angularErrorDeg = errDeg;
  d.movedM = moved;
  d.maxMoveM = maxMove;
  return d;
}

SectorState captured(int res, int required)
{
  SectorState s;
  s.capturedResolution = res;
  s.requiredResolution = required;
  return s;
}
} // namespace

TEST(FarFieldCaptures, NoCaptureOrMembershipChangeIsMandatory)
{
  const FarFieldSettings set;
  const auto none = makeSectorRequest(3, verdict(SectorVerdict::NoCapture), captured(0, 256), set);
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->mandatory);
  EXPECT_EQ(none->sector, 3u);
  EXPECT_EQ(none->resolution, 256);
  EXPECT_TRUE(std::isinf(none->urgency));
  const auto members =
    makeSectorRequest(1, verdict(SectorVerdict::MembershipChanged), captured(256, 256), set);
  ASSERT_TRUE(members);
  EXPECT_TRUE(members->mandatory);
  // A capture that cannot be shown at this exposure is as good as none.
  SectorState dark = captured(256, 256);
  dark.drawableAtThisExposure = false;
  const auto exposure = makeSectorRequest(1, verdict(SectorVerdict::Keep), dark, set);
  ASSERT_TRUE(exposure);
  EXPECT_TRUE(exposure->mandatory);
}

TEST(FarFieldCaptures, KeptWhenNothingApplies)
{
  const FarFieldSettings set;
  EXPECT_FALSE(makeSectorRequest(0, verdict(SectorVerdict::Keep, 0.01, 5.0), captured(256, 256), set));
  // A smaller required resolution is no reason (the capture has more than enough texels).
  EXPECT_FALSE(makeSectorRequest(0, verdict(SectorVerdict::Keep), captured(256, 128), set));
}

TEST(FarFieldCaptures, StaleUrgencyIsTheLargestExcess)
{
  FarFieldSettings set;
  set.toleranceDeg = 0.125;
  const auto angular =
    makeSectorRequest(0, verdict(SectorVerdict::AngularError, 0.25), captured(256, 256), set);
  ASSERT_TRUE(angular);
  EXPECT_FALSE(angular->mandatory);
  EXPECT_DOUBLE_EQ(angular->urgency, 2.0); // 0.25 / 0.125
  const auto moved =
    makeSectorRequest(0, verdict(SectorVerdict::EyeMoved, 0.0, 150.0, 100.0), captured(256, 256), set);
  ASSERT_TRUE(moved);
  EXPECT_DOUBLE_EQ(moved->urgency, 1.5);
  const auto grown = makeSectorRequest(0, verdict(SectorVerdict::Keep), captured(128, 512), set);
  ASSERT_TRUE(grown);
  EXPECT_DOUBLE_EQ(grown->urgency, 4.0);
  EXPECT_EQ(grown->resolution, 512);
  SectorState shaded = captured(256, 256);
  shaded.shadingChanged = true;
  const auto shading = makeSectorRequest(0, verdict(SectorVerdict::Keep), shaded, set);
  ASSERT_TRUE(shading);
  EXPECT_DOUBLE_EQ(shading->urgency, 1.0);
}

TEST(FarFieldCaptures, EveryMandatoryServedThenStaleByUrgencyWithinWhatIsLeft)
{
  const double inf = std::numeric_limits<double>::infinity();
  // Three mandatory 512^2 captures: three times a 512^2 budget, all served.
  std::vector<SectorRequest> r = {
    { 0, 512, inf, true },
    { 1, 128, 1.5, false },
    { 2, 512, inf, true },
    { 3, 128, 3.0, false },
    { 4, 512, inf, true },
  };
  SectorCaptureChoice c = chooseSectorCaptures(r, 512u * 512u);
  EXPECT_EQ(c.served, (std::vector<std::size_t>{ 0, 2, 4 }));
  EXPECT_EQ(c.pixels, 3u * 512u * 512u);
  // With room for two 128^2 captures after the mandatory ones: the more urgent first.
  c = chooseSectorCaptures(r, 3u * 512u * 512u + 2u * 128u * 128u);
  EXPECT_EQ(c.served, (std::vector<std::size_t>{ 0, 2, 4, 3, 1 }));
  c = chooseSectorCaptures(r, 3u * 512u * 512u + 128u * 128u);
  EXPECT_EQ(c.served, (std::vector<std::size_t>{ 0, 2, 4, 3 }));
}

TEST(FarFieldCaptures, StaleOnlyServesAtLeastOneAndStopsAtTheFirstThatDoesNotFit)
{
  std::vector<SectorRequest> r = {
    { 0, 128, 1.2, false },
    { 1, 1024, 5.0, false },
    { 2, 64, 1.1, false },
  };
  // The most urgent (1024^2) alone exceeds the budget: served anyway (progress), nothing else.
  SectorCaptureChoice c = chooseSectorCaptures(r, 256u * 256u);
  EXPECT_EQ(c.served, (std::vector<std::size_t>{ 1 }));
  EXPECT_EQ(c.pixels, 1024u * 1024u);
  // Room for all.
  c = chooseSectorCaptures(r, 1024u * 1024u + 128u * 128u + 64u * 64u);
  EXPECT_EQ(c.served, (std::vector<std::size_t>{ 1, 0, 2 }));
  // Ties by sector index.
  std::vector<SectorRequest> tie = { { 5, 64, 2.0, false }, { 2, 64, 2.0, false } };
  c = chooseSectorCaptures(tie, 64u * 64u);
  EXPECT_EQ(c.served, (std::vector<std::size_t>{ 1 }));
  EXPECT_TRUE(chooseSectorCaptures({}, 100).served.empty());
}

TEST(FarFieldCaptures, BadInputIsRefused)
{
  const FarFieldSettings set;
  EXPECT_THROW(makeSectorRequest(0, verdict(SectorVerdict::Keep), captured(256, 0), set), InputError);
  EXPECT_THROW(makeSectorRequest(0, verdict(SectorVerdict::Keep), captured(-1, 64), set), InputError);
  std::vector<SectorRequest> bad = { { 0, 0, 1.0, false } };
  EXPECT_THROW(chooseSectorCaptures(bad, 100), InputError);
  bad = { { 0, 64, std::nan(""), false } };
  EXPECT_THROW(chooseSectorCaptures(bad, 100), InputError);
  bad = { { 0, 64, -1.0, false } };
  EXPECT_THROW(chooseSectorCaptures(bad, 100), InputError);
}

TEST(FarFieldCaptures, FramingHoldsEveryMemberAndFitsAThinBand)
{
  // Twenty clouds of radius 500 m in a band 10-15 km north of the eye, 22.5 degrees wide, at
  // 1,500 m; the eye at 2,800 m: the members fill a thin horizontal band of the sector.
  std::vector<FarFieldCloud> clouds;
  FarFieldSector sector;
  for (int i = 0; i < 20; ++i)
  {
    const double az = (-10.0 + i) * M_PI / 180.0;
    const double r = 10500.0 + 220.0 * i;
    clouds.push_back({ { r * std::sin(az), r * std::cos(az), 1500.0 }, 500.0, std::uint64_t(i), 0 });
    sector.members.push_back(std::size_t(i));
  }
  glm::dvec3 sum(0.0);
  for (const FarFieldCloud& c : clouds)
  {
    sum += c.centreM;
  }
  sector.centreM = sum / double(clouds.size());
  for (const FarFieldCloud& c : clouds)
  {
    sector.radiusM = std::max(sector.radiusM, glm::length(c.centreM - sector.centreM) + c.radiusM);
  }
  const glm::dvec3 eye(0.0, 0.0, 2800.0);
  const SectorFraming f = frameSector(sector, clouds, eye, { 0.0, 0.0, 1.0 });
  EXPECT_NEAR(glm::length(f.forward), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(f.right, f.up), 0.0, 1e-12);
  EXPECT_GT(f.up.z, 0.9); // up stays up
  // Every member's sphere inside the tangent bounds: its centre's tangents +- r / z at least.
  for (const FarFieldCloud& c : clouds)
  {
    const glm::dvec3 v = c.centreM - eye;
    const double z = glm::dot(v, f.forward);
    const double tx = glm::dot(v, f.right) / z, ty = glm::dot(v, f.up) / z;
    const double margin = c.radiusM / glm::length(v);
    EXPECT_LE(f.minTanX, tx - margin);
    EXPECT_GE(f.maxTanX, tx + margin);
    EXPECT_LE(f.minTanY, ty - margin);
    EXPECT_GE(f.maxTanY, ty + margin);
    EXPECT_LE(f.nearM, z - c.radiusM + 1e-6);
    EXPECT_GE(f.farM, z + c.radiusM - 1e-6);
  }
  // A thin band: far less tall than wide, and far smaller than the sphere's square.
  const double width = f.maxTanX - f.minTanX, height = f.maxTanY - f.minTanY;
  const double sphere = 2.0 * sector.radiusM / f.distanceM; // at least the sphere's tangent span
  EXPECT_LT(height, 0.35 * width);
  EXPECT_LT(width * height, 0.2 * sphere * sphere);
  // Resolution: the larger extent on screen (720 px over 60 degrees), to a power of two.
  const double px = width * 720.0 / (2.0 * std::tan(30.0 * M_PI / 180.0));
  const int res = sectorResolution(f, 720, 60.0, 16, 4096);
  EXPECT_GE(res, px);
  EXPECT_LT(res, 2.0 * px);
  // Per side: the short side of the band needs far fewer texels.
  const SectorCaptureSize size = sectorCaptureSize(f, 720, 60.0, 16, 4096);
  EXPECT_EQ(size.width, res);
  EXPECT_LE(size.height * 4, size.width);
  const double pxHigh = height * 720.0 / (2.0 * std::tan(30.0 * M_PI / 180.0));
  EXPECT_GE(size.height, pxHigh);
  EXPECT_LT(size.height, 2.0 * std::max(16.0, pxHigh));
  EXPECT_EQ(sectorResolution(f, 720, 60.0, 16, 64), 64);
  EXPECT_EQ(sectorResolution(f, 720, 60.0, 2048, 4096), 2048);
  // An eye inside the sector's sphere cannot frame it.
  EXPECT_THROW(frameSector(sector, clouds, sector.centreM, { 0.0, 0.0, 1.0 }), InputError);
  EXPECT_THROW(sectorResolution(f, 0, 60.0, 16, 512), InputError);
}
