#include "cloudlayer/FloatingOrigin.h"

#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
// Written so that NaN fails.
void checkRecentreDistance(double recentreDistanceM)
{
  if (!(recentreDistanceM > 0.0 && recentreDistanceM <= MAX_RECENTRE_DISTANCE_M))
  {
    char buffer[160];
    std::snprintf(buffer,
      sizeof buffer,
      "floating origin: re-centre distance: expected metres in (0, %g], found %g",
      MAX_RECENTRE_DISTANCE_M,
      recentreDistanceM);
    throw InputError(buffer);
  }
}

RecentreDecision decide(const GeoFrame& frame, const glm::dvec3& cameraEcefM, double distanceM)
{
  // ecefToGeodetic checks that the camera is finite and in the height range, so a bad camera
  // throws whether or not it is far from the origin.
  const GeodeticPosition camera = ecefToGeodetic(cameraEcefM);
  if (glm::distance(cameraEcefM, frame.originEcefM()) > distanceM)
  {
    return { true, camera };
  }
  return { false, frame.origin() };
}

void checkPinnedHeight(double heightM)
{
  if (!(heightM >= GEODETIC_MIN_HEIGHT_M && heightM <= GEODETIC_MAX_HEIGHT_M))
  {
    char buffer[160];
    std::snprintf(buffer,
      sizeof buffer,
      "floating origin: pinned height: expected metres in [%g, %g], found %g",
      GEODETIC_MIN_HEIGHT_M,
      GEODETIC_MAX_HEIGHT_M,
      heightM);
    throw InputError(buffer);
  }
}

RecentreDecision decidePinned(
  const GeoFrame& frame, const glm::dvec3& cameraEcefM, double distanceM, double heightM)
{
  GeodeticPosition below = ecefToGeodetic(cameraEcefM);
  below.heightM = heightM;
  if (glm::distance(geodeticToEcef(below), frame.originEcefM()) > distanceM)
  {
    return { true, below };
  }
  return { false, frame.origin() };
}
} // namespace

RecentreDecision decideRecentre(const GeodeticPosition& origin,
  const glm::dvec3& cameraEcefM,
  double recentreDistanceM)
{
  checkRecentreDistance(recentreDistanceM);
  return decide(GeoFrame(origin), cameraEcefM, recentreDistanceM);
}

RecentreDecision decideRecentreAtHeight(const GeodeticPosition& origin,
  const glm::dvec3& cameraEcefM,
  double recentreDistanceM,
  double pinnedHeightM)
{
  checkRecentreDistance(recentreDistanceM);
  checkPinnedHeight(pinnedHeightM);
  return decidePinned(GeoFrame(origin), cameraEcefM, recentreDistanceM, pinnedHeightM);
}

glm::dvec3 RenderRebase::applyToPoint(const glm::dvec3& oldRenderM) const
{
  return rotation * oldRenderM + translationM;
}

glm::dvec3 RenderRebase::applyToDirection(const glm::dvec3& oldRender) const
{
  return rotation * oldRender;
}

FloatingOrigin::FloatingOrigin(const GeodeticPosition& origin, double recentreDistanceM)
  : mFrame(origin)
  , mRecentreDistanceM(recentreDistanceM)
{
  checkRecentreDistance(recentreDistanceM);
}

FloatingOrigin FloatingOrigin::pinnedHeight(
  const GeodeticPosition& origin, double recentreDistanceM)
{
  checkPinnedHeight(origin.heightM);
  FloatingOrigin out(origin, recentreDistanceM);
  out.mPinnedHeightM = origin.heightM;
  return out;
}

std::optional<RenderRebase> FloatingOrigin::update(const glm::dvec3& cameraEcefM)
{
  const RecentreDecision decision = mPinnedHeightM
    ? decidePinned(mFrame, cameraEcefM, mRecentreDistanceM, *mPinnedHeightM)
    : decide(mFrame, cameraEcefM, mRecentreDistanceM);
  if (!decision.recentre)
  {
    return std::nullopt;
  }
  const GeoFrame next(decision.newOrigin);
  // new = N^T (O_old + M_old * old - O_new) = (N^T M_old) old + N^T (O_old - O_new).
  const glm::dmat3 toNew = glm::transpose(next.enuToEcefRotation());
  RenderRebase rebase;
  rebase.rotation = toNew * mFrame.enuToEcefRotation();
  rebase.translationM = toNew * (mFrame.originEcefM() - next.originEcefM());
  mFrame = next;
  ++mRebaseCount;
  return rebase;
}

glm::vec3 FloatingOrigin::toRender(const glm::dvec3& ecefM) const
{
  return glm::vec3(mFrame.ecefToEnu(ecefM));
}

glm::dvec3 FloatingOrigin::fromRender(const glm::vec3& renderM) const
{
  return mFrame.enuToEcef(glm::dvec3(renderM));
}

glm::vec3 FloatingOrigin::toRenderDirection(const glm::dvec3& ecef) const
{
  return glm::vec3(mFrame.ecefToEnuDirection(ecef));
}

glm::dvec3 FloatingOrigin::fromRenderDirection(const glm::vec3& render) const
{
  return mFrame.enuToEcefDirection(glm::dvec3(render));
}

} // namespace cloudlayer
