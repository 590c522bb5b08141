#include "cloudlayer/StandardFlyby.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double PHASE_M = FLYBY_SPEED_MPS * FLYBY_PHASE_S; // 1,600 m

// Half the box's extent along world axis `axis` (0 x, 1 y, 2 z).
double halfExtentAlong(const OrientedBox& box, int axis)
{
  double h = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    h += std::abs(box.axes[k][axis]) * box.halfExtentsM[k];
  }
  return h;
}

// The parameters [enter, leave] where the line origin + s * direction crosses the box, if it does.
std::optional<std::pair<double, double>> crossing(const OrientedBox& box,
  const glm::dvec3& origin,
  const glm::dvec3& direction)
{
  const glm::dvec3 o = glm::transpose(box.axes) * (origin - box.centre);
  const glm::dvec3 d = glm::transpose(box.axes) * direction;
  double enter = -std::numeric_limits<double>::infinity();
  double leave = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    const double h = box.halfExtentsM[k];
    if (std::abs(d[k]) < 1e-12)
    {
      if (std::abs(o[k]) > h)
      {
        return std::nullopt;
      }
      continue;
    }
    double a = (-h - o[k]) / d[k];
    double b = (h - o[k]) / d[k];
    if (a > b)
    {
      std::swap(a, b);
    }
    enter = std::max(enter, a);
    leave = std::min(leave, b);
  }
  if (!(enter < leave))
  {
    return std::nullopt;
  }
  return std::make_pair(enter, leave);
}

bool finiteBox(const OrientedBox& box)
{
  for (int k = 0; k < 3; ++k)
  {
    for (int r = 0; r < 3; ++r)
    {
      if (!std::isfinite(box.axes[k][r]))
      {
        return false;
      }
    }
    if (!std::isfinite(box.centre[k]) || !(box.halfExtentsM[k] >= 0.0) ||
        !std::isfinite(box.halfExtentsM[k]))
    {
      return false;
    }
  }
  return true;
}

// The candidate flight in the local frame.
struct Candidate
{
  glm::dvec3 start{ 0.0 };     // at t = 0, pass height
  glm::dvec3 direction{ 0.0 }; // horizontal unit
  double passZ = 0.0;
  double endZ = 0.0;

  // Position at time t: constant ground speed; level until 40 s, then the path's own monotone
  // Hermite climb (zero vertical speed at 40 s, the leg's mean at 60 s): z = z0 + dz (2u^2 - u^3).
  glm::dvec3 at(double t) const
  {
    glm::dvec3 p = start + direction * (FLYBY_SPEED_MPS * t);
    p.z = passZ;
    if (t > 2.0 * FLYBY_PHASE_S)
    {
      const double u = (t - 2.0 * FLYBY_PHASE_S) / FLYBY_PHASE_S;
      p.z += (endZ - passZ) * (2.0 * u * u - u * u * u);
    }
    return p;
  }
};

struct Score
{
  bool feasible = false;
  double climbInsideS = 0.0;
  double climbApproachS = 0.0;
  bool startInField = false;
  double leastInsideS = 0.0; // time inside the less-crossed of the two clouds

  // Lexicographic: less climbing inside, less climbing near, start outside the field, more inside.
  bool betterThan(const Score& o) const
  {
    if (climbInsideS != o.climbInsideS)
    {
      return climbInsideS < o.climbInsideS;
    }
    if (climbApproachS != o.climbApproachS)
    {
      return climbApproachS < o.climbApproachS;
    }
    if (startInField != o.startInField)
    {
      return !startInField;
    }
    return leastInsideS > o.leastInsideS;
  }
};

Score score(const Candidate& c,
  std::span<const OrientedBox> clouds,
  std::size_t a,
  std::size_t b,
  double switchM,
  const glm::dvec2& fieldMin,
  const glm::dvec2& fieldMax)
{
  Score s;
  double insideA = 0.0;
  double insideB = 0.0;
  const int steps = static_cast<int>(std::lround(FLYBY_DURATION_S / FLYBY_SCORE_STEP_S));
  for (int i = 0; i <= steps; ++i)
  {
    const double t = i * FLYBY_SCORE_STEP_S;
    const glm::dvec3 p = c.at(t);
    const double nearest = signedDistanceToNearest(clouds, p);
    if (t < FLYBY_PHASE_S)
    {
      if (!(nearest > switchM))
      {
        return s; // the approach is not clear
      }
    }
    else if (t <= 2.0 * FLYBY_PHASE_S)
    {
      insideA += clouds[a].signedDistance(p) <= 0.0 ? FLYBY_SCORE_STEP_S : 0.0;
      insideB += clouds[b].signedDistance(p) <= 0.0 ? FLYBY_SCORE_STEP_S : 0.0;
    }
    else
    {
      s.climbInsideS += nearest <= 0.0 ? FLYBY_SCORE_STEP_S : 0.0;
      s.climbApproachS += nearest <= switchM ? FLYBY_SCORE_STEP_S : 0.0;
    }
  }
  if (!(insideA > 0.0 && insideB > 0.0))
  {
    return s;
  }
  s.feasible = true;
  s.leastInsideS = std::min(insideA, insideB);
  s.startInField = c.start.x >= fieldMin.x && c.start.x <= fieldMax.x && c.start.y >= fieldMin.y &&
                   c.start.y <= fieldMax.y;
  return s;
}
} // namespace

StandardFlyby planStandardFlyby(std::span<const OrientedBox> clouds,
  const GeodeticPosition& origin,
  double switchDistanceM)
{
  const GeoFrame frame(origin); // throws for an origin out of range
  if (!(switchDistanceM >= 0.0) || !std::isfinite(switchDistanceM))
  {
    throw InputError("standard flyby: switch distance: expected finite metres >= 0, found " +
                     std::to_string(switchDistanceM));
  }
  if (clouds.size() < 2)
  {
    throw InputError(
      "standard flyby: clouds: expected at least 2 clouds, found " + std::to_string(clouds.size()));
  }
  double layerTop = -std::numeric_limits<double>::infinity();
  glm::dvec2 fieldMin(std::numeric_limits<double>::infinity());
  glm::dvec2 fieldMax(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    const OrientedBox& box = clouds[i];
    if (!finiteBox(box))
    {
      throw InputError("standard flyby: cloud " + std::to_string(i) +
                       ": bounds: expected finite numbers and half extents >= 0");
    }
    layerTop = std::max(layerTop, box.centre.z + halfExtentAlong(box, 2));
    for (int axis = 0; axis < 2; ++axis)
    {
      fieldMin[axis] = std::min(fieldMin[axis], box.centre[axis] - halfExtentAlong(box, axis));
      fieldMax[axis] = std::max(fieldMax[axis], box.centre[axis] + halfExtentAlong(box, axis));
    }
  }
  const double endZ = layerTop + switchDistanceM + FLYBY_TOP_CLEARANCE_M;
  // The stretch from entering A to leaving B must leave the switch distance free at both ends of
  // the through-window.
  const double maxStretch = PHASE_M - 2.0 * switchDistanceM;

  std::optional<Candidate> best;
  Score bestScore;
  StandardFlyby plan;
  for (std::size_t a = 0; a < clouds.size(); ++a)
  {
    for (std::size_t b = 0; b < clouds.size(); ++b)
    {
      if (a == b)
      {
        continue;
      }
      const OrientedBox& A = clouds[a];
      const OrientedBox& B = clouds[b];
      glm::dvec3 direction(B.centre.x - A.centre.x, B.centre.y - A.centre.y, 0.0);
      const double separation = glm::length(direction);
      if (!(separation > 1.0) || separation > maxStretch)
      {
        continue;
      }
      direction /= separation;
      const double low =
        std::max(A.centre.z - halfExtentAlong(A, 2), B.centre.z - halfExtentAlong(B, 2));
      const double high =
        std::min(A.centre.z + halfExtentAlong(A, 2), B.centre.z + halfExtentAlong(B, 2));
      if (!(high - low > 1.0))
      {
        continue;
      }
      const double passZ = 0.5 * (low + high);
      const glm::dvec3 lineOrigin(A.centre.x, A.centre.y, passZ);
      const auto crossA = crossing(A, lineOrigin, direction);
      const auto crossB = crossing(B, lineOrigin, direction);
      if (!crossA || !crossB || !(crossB->second > crossA->first))
      {
        continue;
      }
      const double enter = std::min(crossA->first, crossB->first);
      const double leave = std::max(crossA->second, crossB->second);
      if (leave - enter > maxStretch)
      {
        continue;
      }
      Candidate c;
      c.direction = direction;
      c.passZ = passZ;
      c.endZ = endZ;
      const double windowStart = 0.5 * (enter + leave) - 0.5 * PHASE_M;
      c.start = lineOrigin + direction * (windowStart - PHASE_M);
      const Score s = score(c, clouds, a, b, switchDistanceM, fieldMin, fieldMax);
      if (s.feasible && (!best || s.betterThan(bestScore)))
      {
        best = c;
        bestScore = s;
        plan.firstCloud = a;
        plan.secondCloud = b;
      }
    }
  }
  if (!best)
  {
    throw InputError(
      "standard flyby: clouds: expected two clouds within " +
      std::to_string(static_cast<int>(maxStretch)) +
      " m of each other along a line whose 1600 m approach is clear of the others, found none");
  }
  plan.passHeightM = best->passZ;
  plan.layerTopM = layerTop;
  // The level pass is level in altitude (the height of the through-window's middle), not in the
  // local frame's z (which curves away from the Earth by d^2 / 2R: 8 m at 10 km); the climb adds
  // its height to that altitude over the last waypoint's own footpoint, so that every leg spans
  // the same ground distance and the ground speed stays constant.
  const double passAltitude =
    frame.enuToGeodetic(best->start + best->direction * (1.5 * PHASE_M)).heightM;
  for (int k = 0; k <= 3; ++k)
  {
    const GeodeticPosition g = frame.enuToGeodetic(best->start + best->direction * (PHASE_M * k));
    Waypoint w;
    w.timeS = k * FLYBY_PHASE_S;
    w.latitudeDeg = g.latitudeDeg;
    w.longitudeDeg = g.longitudeDeg;
    w.altitudeMslM = passAltitude + (k == 3 ? best->endZ - best->passZ : 0.0);
    plan.waypoints.push_back(w);
    plan.waypointsLocalM.push_back(
      frame.geodeticToEnu({ w.latitudeDeg, w.longitudeDeg, w.altitudeMslM }));
  }
  return plan;
}

} // namespace cloudlayer
