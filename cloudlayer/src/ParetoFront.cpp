#include "cloudlayer/ParetoFront.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
void checkPoints(std::span<const ParetoPoint> points)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    // NaN fails both comparisons; -inf is not a cost or an error.
    if (!(points[i].cost > -std::numeric_limits<double>::infinity()) ||
        !(points[i].error > -std::numeric_limits<double>::infinity()))
    {
      throw InputError("Pareto front: point " + std::to_string(i) +
                       ": expected a cost and an error that are numbers (finite or +infinity)");
    }
  }
}
} // namespace

std::vector<bool> paretoFront(std::span<const ParetoPoint> points)
{
  checkPoints(points);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  // Cheapest first, then most accurate: a point can only be dominated by points before it.
  std::sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b)
    {
      if (points[a].cost != points[b].cost)
      {
        return points[a].cost < points[b].cost;
      }
      if (points[a].error != points[b].error)
      {
        return points[a].error < points[b].error;
      }
      return a < b;
    });
  std::vector<bool> front(points.size(), false);
  // A point is on the front when its error is the smallest of its cost and smaller than every
  // strictly cheaper point's (an equal error at a lower cost dominates it; +infinity included).
  bool anyCheaper = false;
  double cheaperBest = std::numeric_limits<double>::infinity();
  std::size_t i = 0;
  while (i < order.size())
  {
    std::size_t j = i;
    while (j < order.size() && points[order[j]].cost == points[order[i]].cost)
    {
      ++j;
    }
    const double groupBest = points[order[i]].error; // sorted: the first has the smallest
    for (std::size_t k = i; k < j; ++k)
    {
      const double e = points[order[k]].error;
      front[order[k]] = e == groupBest && (!anyCheaper || e < cheaperBest);
    }
    anyCheaper = true;
    cheaperBest = std::min(cheaperBest, groupBest);
    i = j;
  }
  return front;
}

std::optional<std::size_t> cheapestWithinTolerance(std::span<const ParetoPoint> points,
  const ParetoTolerance& tolerance)
{
  if (!(tolerance.absoluteError >= 0.0 && std::isfinite(tolerance.absoluteError)) ||
      !(tolerance.relativeError >= 0.0 && std::isfinite(tolerance.relativeError)))
  {
    throw InputError("Pareto front: tolerance: expected finite values >= 0");
  }
  const std::vector<bool> front = paretoFront(points);
  if (points.empty())
  {
    return std::nullopt;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const ParetoPoint& p : points)
  {
    best = std::min(best, p.error);
  }
  // With every error +infinity the limit is +infinity: the cheapest front point (a non-empty
  // set always has one).
  const double limit = std::isinf(best)
                         ? best
                         : best + std::max(tolerance.absoluteError, tolerance.relativeError * best);
  std::optional<std::size_t> pick;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!front[i] || !(points[i].error <= limit))
    {
      continue;
    }
    if (!pick || points[i].cost < points[*pick].cost ||
        (points[i].cost == points[*pick].cost && points[i].error < points[*pick].error))
    {
      pick = i;
    }
  }
  return pick;
}

} // namespace cloudlayer
