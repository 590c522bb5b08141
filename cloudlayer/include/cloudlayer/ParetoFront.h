#pragma once
// The Pareto front of settings that trade time for accuracy (issue #8 part 1, `sim_demo
// accuracy`): given each setting's cost (ms) and error (rel_rmse, or any measure where smaller is
// better), which settings are not dominated. A point dominates another when it is no worse in
// both and strictly better in one; the front is the points no other point dominates. Equal
// points do not dominate each other: both stay on the front.
//
// And the pick the accuracy report explains each default with: the cheapest point of the front
// whose error is within a stated tolerance of the front's best error (the "knee" of a front
// whose error levels off).
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace cloudlayer
{

/// One measured setting: both smaller-is-better.
struct ParetoPoint
{
  double cost = 0.0;  ///< e.g. milliseconds; finite or +infinity, not NaN
  double error = 0.0; ///< e.g. rel_rmse; finite or +infinity, not NaN
};

/// `front[i]` is true when no other point dominates point i. O(n log n). Empty input gives an
/// empty result. Throws InputError naming the index when a cost or error is NaN or -infinity.
std::vector<bool> paretoFront(std::span<const ParetoPoint> points);

/// How close to the best error a pick must come: within absoluteError, or within relativeError
/// times the best error, whichever is larger (both >= 0, finite).
struct ParetoTolerance
{
  double absoluteError = 0.0;
  double relativeError = 0.0;
};

/// The index of the cheapest point on the front whose error is at most best + max(absolute,
/// relative * best), `best` the smallest error of all points (ties in cost: the smaller error,
/// then the lower index). std::nullopt for no points. Throws InputError as paretoFront, or for
/// a negative or non-finite tolerance.
std::optional<std::size_t> cheapestWithinTolerance(std::span<const ParetoPoint> points,
  const ParetoTolerance& tolerance);

} // namespace cloudlayer
