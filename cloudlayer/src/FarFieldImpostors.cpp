#include "cloudlayer/FarFieldImpostors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double DEG = M_PI / 180.0;

std::string numberText(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void badSetting(const char* field, const char* expected, double found)
{
  throw InputError(
    std::string("far field: ") + field + ": expected " + expected + ", found " + numberText(found));
}

bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double horizontalDistance(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}

// atan2(|a x b|, a . b) in degrees: accurate for tiny angles.
double angleDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) / DEG;
}
} // namespace

void validateFarFieldSettings(const FarFieldSettings& s)
{
  if (!(s.farFieldDistanceM >= 100.0 && s.farFieldDistanceM <= 1e6))
  {
    badSetting("farFieldDistanceM", "a number of metres in [100, 1e6]", s.farFieldDistanceM);
  }
  if (!(s.azimuthSectors >= 1 && s.azimuthSectors <= 360))
  {
    badSetting("azimuthSectors", "an integer in [1, 360]", s.azimuthSectors);
  }
  if (!(s.ringRatio >= 1.05 && s.ringRatio <= 100.0))
  {
    badSetting("ringRatio", "a number in [1.05, 100]", s.ringRatio);
  }
  if (!(s.maxRings >= 1 && s.maxRings <= 1000))
  {
    badSetting("maxRings", "an integer in [1, 1000]", s.maxRings);
  }
  if (!(s.toleranceDeg > 0.0 && s.toleranceDeg <= 10.0))
  {
    badSetting("toleranceDeg", "a number of degrees in (0, 10]", s.toleranceDeg);
  }
  if (!(s.reanchorFraction > 0.0 && s.reanchorFraction <= 0.5))
  {
    badSetting("reanchorFraction", "a number in (0, 0.5]", s.reanchorFraction);
  }
  if (!(s.hysteresisFraction >= 0.0 && s.hysteresisFraction <= 0.5))
  {
    badSetting("hysteresisFraction", "a number in [0, 0.5]", s.hysteresisFraction);
  }
}

FarFieldLayout layoutFarField(std::span<const FarFieldCloud> clouds,
  const glm::dvec3& anchorM,
  const FarFieldSettings& s,
  const FarFieldLayout* previous)
{
  validateFarFieldSettings(s);
  if (!finite(anchorM))
  {
    throw InputError("far field: anchor: expected a finite position");
  }
  FarFieldLayout layout;
  layout.anchorM = anchorM;
  layout.sectorOf.assign(clouds.size(), -1);
  const double logRatio = std::log(s.ringRatio);
  const double binDeg = 360.0 / s.azimuthSectors;
  std::map<std::tuple<std::uint32_t, int, int>, std::size_t> index;
  // The previous place of a cloud: at the same index when the cloud list is the same (the usual
  // case: a fast path), else looked up by (group, id) in a map built on first need.
  std::map<std::pair<std::uint32_t, std::uint64_t>, const FarFieldPlace*> before;
  bool beforeBuilt = false;
  auto previousPlace = [&](std::size_t i, const FarFieldCloud& c) -> const FarFieldPlace*
  {
    if (!previous)
    {
      return nullptr;
    }
    if (i < previous->places.size() && previous->places[i].group == c.group &&
        previous->places[i].id == c.id)
    {
      return &previous->places[i];
    }
    if (!beforeBuilt)
    {
      for (const FarFieldPlace& place : previous->places)
      {
        before.emplace(std::make_pair(place.group, place.id), &place);
      }
      beforeBuilt = true;
    }
    const auto found = before.find({ c.group, c.id });
    return found == before.end() ? nullptr : found->second;
  };
  const double margin = s.hysteresisFraction * s.farFieldDistanceM;
  const double marginDeg = std::asin(std::min(1.0, margin / s.farFieldDistanceM)) / DEG;
  auto ringInner = [&](int ring) { return s.farFieldDistanceM * std::pow(s.ringRatio, ring); };
  auto ringOuter = [&](int ring)
  {
    return ring == s.maxRings - 1 ? std::numeric_limits<double>::infinity()
                                  : s.farFieldDistanceM * std::pow(s.ringRatio, ring + 1);
  };
  layout.places.resize(clouds.size());
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    const FarFieldCloud& c = clouds[i];
    if (!finite(c.centreM) || !(c.radiusM >= 0.0 && std::isfinite(c.radiusM)))
    {
      throw InputError("far field: cloud " + std::to_string(i) +
                       ": expected a finite centre and a finite radius >= 0");
    }
    const double d = horizontalDistance(c.centreM, anchorM);
    double az = std::atan2(c.centreM.x - anchorM.x, c.centreM.y - anchorM.y) / DEG;
    if (az < 0.0)
    {
      az += 360.0;
    }
    FarFieldPlace& place = layout.places[i];
    place.group = c.group;
    place.id = c.id;
    // Natural place, then the previous one where hysteresis keeps it.
    place.ring =
      d < s.farFieldDistanceM
        ? -1
        : std::min(s.maxRings - 1, int(std::floor(std::log(d / s.farFieldDistanceM) / logRatio)));
    place.azimuth = std::min(s.azimuthSectors - 1, int(az / binDeg));
    if (const FarFieldPlace* oldPlace = previousPlace(i, c))
    {
      const FarFieldPlace& old = *oldPlace;
      if (old.ring < 0)
      {
        if (d < s.farFieldDistanceM + margin)
        {
          place.ring = -1;
        }
      }
      else if (old.ring < s.maxRings && old.azimuth < s.azimuthSectors &&
               d >= s.farFieldDistanceM - margin && d >= ringInner(old.ring) - margin &&
               d < ringOuter(old.ring) + margin)
      {
        // Circular distance (degrees) from az to the old bin [a0, a0 + binDeg).
        const double a0 = old.azimuth * binDeg;
        const double off = std::fmod(az - a0 + 360.0, 360.0); // in [0, 360)
        const double outside = off < binDeg ? 0.0 : std::min(off - binDeg, 360.0 - off);
        if (outside <= marginDeg)
        {
          place.ring = old.ring;
          place.azimuth = old.azimuth;
        }
      }
    }
    if (place.ring < 0)
    {
      place.azimuth = 0; // a near cloud has no bin
      layout.nearClouds.push_back(i);
      continue;
    }
    const int ring = place.ring;
    const int bin = place.azimuth;
    const auto key = std::make_tuple(c.group, ring, bin);
    auto [it, added] = index.try_emplace(key, 0);
    if (added)
    {
      FarFieldSector sector;
      sector.group = c.group;
      sector.ring = ring;
      sector.azimuth = bin;
      sector.innerDistanceM = ringInner(ring);
      sector.outerDistanceM = ringOuter(ring);
      it->second = layout.sectors.size();
      layout.sectors.push_back(std::move(sector));
    }
    layout.sectors[it->second].members.push_back(i);
  }
  // Sectors in (group, ring, azimuth) order; the map's order is that order.
  std::vector<FarFieldSector> ordered;
  ordered.reserve(layout.sectors.size());
  for (const auto& [key, at] : index)
  {
    ordered.push_back(std::move(layout.sectors[at]));
  }
  layout.sectors = std::move(ordered);
  for (std::size_t k = 0; k < layout.sectors.size(); ++k)
  {
    FarFieldSector& sector = layout.sectors[k];
    glm::dvec3 mean(0.0);
    for (std::size_t i : sector.members)
    {
      mean += clouds[i].centreM;
      sector.memberIds.push_back(clouds[i].id);
      layout.sectorOf[i] = int(k);
    }
    sector.centreM = mean / double(sector.members.size());
    sector.nearestDistanceM = std::numeric_limits<double>::infinity();
    for (std::size_t i : sector.members)
    {
      sector.nearestDistanceM = std::min(sector.nearestDistanceM,
        std::max(1.0, horizontalDistance(clouds[i].centreM, anchorM) - clouds[i].radiusM));
      sector.radiusM = std::max(
        sector.radiusM, glm::length(clouds[i].centreM - sector.centreM) + clouds[i].radiusM);
    }
    std::sort(sector.memberIds.begin(), sector.memberIds.end());
  }
  return layout;
}

bool needsFarFieldReanchor(const glm::dvec3& anchorM,
  const glm::dvec3& eyeM,
  const FarFieldSettings& s)
{
  return horizontalDistance(anchorM, eyeM) > s.reanchorFraction * s.farFieldDistanceM;
}

SectorCapture captureSector(const FarFieldSector& sector,
  std::span<const FarFieldCloud> clouds,
  const glm::dvec3& eyeM)
{
  SectorCapture capture;
  capture.eyeM = eyeM;
  capture.memberIds = sector.memberIds;
  const glm::dvec3 toCentre = sector.centreM - eyeM;
  const double len = glm::length(toCentre);
  const glm::dvec3 u = len > 0.0 ? toCentre / len : glm::dvec3(0.0, 1.0, 0.0);
  double nearDepth = std::numeric_limits<double>::infinity();
  double farDepth = -std::numeric_limits<double>::infinity();
  for (std::size_t i : sector.members)
  {
    const double depth = glm::dot(clouds[i].centreM - eyeM, u);
    nearDepth = std::min(nearDepth, depth - clouds[i].radiusM);
    farDepth = std::max(farDepth, depth + clouds[i].radiusM);
  }
  if (sector.members.empty())
  {
    nearDepth = farDepth = len;
  }
  capture.nearPointM = eyeM + u * nearDepth;
  capture.farPointM = eyeM + u * farDepth;
  return capture;
}

std::string_view sectorVerdictName(SectorVerdict v)
{
  switch (v)
  {
    case SectorVerdict::Keep:
      return "keep";
    case SectorVerdict::NoCapture:
      return "no_capture";
    case SectorVerdict::MembershipChanged:
      return "membership_changed";
    case SectorVerdict::AngularError:
      return "angular_error";
    case SectorVerdict::EyeMoved:
      return "eye_moved";
  }
  return "keep";
}

SectorDecision decideSectorImpostor(const std::optional<SectorCapture>& capture,
  const FarFieldSector& sector,
  const glm::dvec3& eyeM,
  const FarFieldSettings& s)
{
  SectorDecision d;
  const double halfWidthRad = M_PI / s.azimuthSectors;
  d.maxMoveM = sector.nearestDistanceM * (s.toleranceDeg * DEG) / halfWidthRad;
  if (!capture)
  {
    d.verdict = SectorVerdict::NoCapture;
    return d;
  }
  d.movedM = glm::length(eyeM - capture->eyeM);
  d.angularErrorDeg = angleDeg(capture->nearPointM - eyeM, capture->farPointM - eyeM);
  if (capture->memberIds != sector.memberIds)
  {
    d.verdict = SectorVerdict::MembershipChanged;
  }
  else if (d.angularErrorDeg > s.toleranceDeg)
  {
    d.verdict = SectorVerdict::AngularError;
  }
  else if (d.movedM > d.maxMoveM)
  {
    d.verdict = SectorVerdict::EyeMoved;
  }
  return d;
}

} // namespace cloudlayer
