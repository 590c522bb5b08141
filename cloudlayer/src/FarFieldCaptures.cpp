#include "cloudlayer/FarFieldCaptures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ImpostorBudget.h"
#include "cloudlayer/ImpostorRule.h"

#include <glm/geometric.hpp>

namespace cloudlayer
{

SectorFraming frameSector(const FarFieldSector& sector, std::span<const FarFieldCloud> clouds,
  const glm::dvec3& eyeM, const glm::dvec3& upHint)
{
  SectorFraming f;
  const glm::dvec3 toCentre = sector.centreM - eyeM;
  f.distanceM = glm::length(toCentre);
  if (!(f.distanceM > 1.05 * sector.radiusM) || !std::isfinite(f.distanceM))
  {
    throw InputError("far-field framing: expected the eye more than 1.05 sector radii (" +
      formatNumber(sector.radiusM) + " m) from the sector's centre, found " +
      formatNumber(f.distanceM) + " m");
  }
  f.forward = toCentre / f.distanceM;
  glm::dvec3 hint = upHint;
  const double hintLength = glm::length(hint);
  if (!(hintLength > 0.0) || !std::isfinite(hintLength) ||
    glm::length(glm::cross(f.forward, hint)) < 1.0e-3 * hintLength)
  {
    hint = std::abs(f.forward.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  }
  f.right = glm::normalize(glm::cross(f.forward, hint));
  f.up = glm::cross(f.right, f.forward);
  bool first = true;
  double nearM = 0.0, farM = 0.0;
  for (const std::size_t m : sector.members)
  {
    const FarFieldCloud& c = clouds[m];
    const glm::dvec3 v = c.centreM - eyeM;
    const double x = glm::dot(v, f.right), y = glm::dot(v, f.up), z = glm::dot(v, f.forward);
    const double len = glm::length(v);
    if (!(len > c.radiusM) || !(z > 0.0))
    {
      throw InputError("far-field framing: a member's sphere holds the eye or lies behind it");
    }
    const double half = std::asin(std::min(1.0, c.radiusM / len));
    const double ax = std::atan2(x, z), ay = std::atan2(y, z);
    constexpr double LIMIT = 1.4; // radians (80 degrees): tangents stay finite
    const double x0 = std::tan(std::max(-LIMIT, ax - half)), x1 = std::tan(std::min(LIMIT, ax + half));
    const double y0 = std::tan(std::max(-LIMIT, ay - half)), y1 = std::tan(std::min(LIMIT, ay + half));
    const double n = z - c.radiusM, fa = z + c.radiusM;
    if (first)
    {
      f.minTanX = x0, f.maxTanX = x1, f.minTanY = y0, f.maxTanY = y1;
      nearM = n, farM = fa;
      first = false;
    }
    else
    {
      f.minTanX = std::min(f.minTanX, x0), f.maxTanX = std::max(f.maxTanX, x1);
      f.minTanY = std::min(f.minTanY, y0), f.maxTanY = std::max(f.maxTanY, y1);
      nearM = std::min(nearM, n), farM = std::max(farM, fa);
    }
  }
  f.nearM = std::max(nearM, 1.0e-3 * f.distanceM);
  f.farM = std::max(farM, f.nearM * 1.001);
  return f;
}

SectorCaptureSize sectorCaptureSize(const SectorFraming& framing, int viewportHeightPx,
  double fovyDeg, int minResolution, int maxResolution)
{
  if (viewportHeightPx < 1 || !(fovyDeg > 0.0 && fovyDeg < 180.0) || minResolution < 1 ||
    maxResolution < minResolution)
  {
    throw InputError("far-field resolution: expected a viewport >= 1 px, a field of view in "
      "(0, 180) degrees and 1 <= min <= max resolution");
  }
  const double pxPerTan = viewportHeightPx / (2.0 * std::tan(0.5 * fovyDeg * M_PI / 180.0));
  const auto side = [&](double extent) {
    const double px = std::max(1.0, extent * pxPerTan);
    if (!(px < double(maxResolution)))
    {
      return maxResolution;
    }
    return std::clamp(nextPowerOfTwo(px), minResolution, maxResolution);
  };
  return { side(framing.maxTanX - framing.minTanX), side(framing.maxTanY - framing.minTanY) };
}

int sectorResolution(const SectorFraming& framing, int viewportHeightPx, double fovyDeg,
  int minResolution, int maxResolution)
{
  const SectorCaptureSize size =
    sectorCaptureSize(framing, viewportHeightPx, fovyDeg, minResolution, maxResolution);
  return std::max(size.width, size.height);
}

std::optional<SectorRequest> makeSectorRequest(std::size_t sector, const SectorDecision& decision,
  const SectorState& state, const FarFieldSettings& settings)
{
  if (state.requiredResolution < 1)
  {
    throw InputError("far-field capture: required resolution: expected >= 1, found " +
      std::to_string(state.requiredResolution));
  }
  if (state.capturedResolution < 0)
  {
    throw InputError("far-field capture: captured resolution: expected >= 0, found " +
      std::to_string(state.capturedResolution));
  }
  SectorRequest r;
  r.sector = sector;
  r.resolution = state.requiredResolution;
  if (state.capturedResolution == 0 || decision.verdict == SectorVerdict::NoCapture ||
    decision.verdict == SectorVerdict::MembershipChanged || !state.drawableAtThisExposure)
  {
    r.mandatory = true;
    r.urgency = std::numeric_limits<double>::infinity();
    return r;
  }
  double urgency = 0.0;
  if (decision.verdict == SectorVerdict::AngularError)
  {
    urgency = std::max(urgency, decision.angularErrorDeg / settings.toleranceDeg);
  }
  if (decision.verdict == SectorVerdict::EyeMoved && decision.maxMoveM > 0.0)
  {
    urgency = std::max(urgency, decision.movedM / decision.maxMoveM);
  }
  if (decision.verdict == SectorVerdict::EyeMoved && !(decision.maxMoveM > 0.0))
  {
    urgency = std::max(urgency, 1.0);
  }
  if (state.requiredResolution > state.capturedResolution)
  {
    urgency = std::max(urgency, double(state.requiredResolution) / state.capturedResolution);
  }
  if (state.shadingChanged)
  {
    urgency = std::max(urgency, 1.0);
  }
  if (urgency <= 0.0)
  {
    return std::nullopt;
  }
  r.urgency = urgency;
  return r;
}

SectorCaptureChoice chooseSectorCaptures(
  std::span<const SectorRequest> requests, std::uint64_t pixelBudget)
{
  std::vector<std::size_t> stale;
  SectorCaptureChoice out;
  for (std::size_t i = 0; i < requests.size(); ++i)
  {
    const SectorRequest& r = requests[i];
    if (r.resolution < 1)
    {
      throw InputError("far-field capture: resolution: expected >= 1, found " +
        std::to_string(r.resolution));
    }
    if (!(r.urgency >= 0.0))
    {
      throw InputError(
        "far-field capture: urgency: expected a number >= 0, found " + formatNumber(r.urgency));
    }
    if (r.mandatory)
    {
      out.served.push_back(i);
      out.pixels += impostorPixelCost(r.resolution);
    }
    else
    {
      stale.push_back(i);
    }
  }
  std::stable_sort(stale.begin(), stale.end(), [&](std::size_t a, std::size_t b) {
    if (requests[a].urgency != requests[b].urgency)
    {
      return requests[a].urgency > requests[b].urgency;
    }
    return requests[a].sector < requests[b].sector;
  });
  const bool progress = out.served.empty();
  for (std::size_t k = 0; k < stale.size(); ++k)
  {
    const std::uint64_t cost = impostorPixelCost(requests[stale[k]].resolution);
    const bool fits = out.pixels + cost <= pixelBudget;
    if (!fits && !(progress && k == 0))
    {
      break;
    }
    out.served.push_back(stale[k]);
    out.pixels += cost;
  }
  return out;
}

} // namespace cloudlayer
