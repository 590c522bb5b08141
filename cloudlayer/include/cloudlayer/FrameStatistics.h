#pragma once
// Summary statistics of per-frame times for the benchmark harness (`frame_ms` in bench.json,
// CONTRACTS.md §6).
#include <span>

namespace cloudlayer
{

struct FrameTimeSummary
{
  double mean = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  int count = 0;
};

/// Percentile `q` in [0, 100] of `values` by linear interpolation between closest ranks
/// (the same as numpy's default): position `q/100 * (n - 1)` in sorted order. Throws
/// std::invalid_argument for an empty input, a q outside [0, 100] or NaN, or a NaN value.
double percentile(std::span<const double> values, double q);

/// Mean, p50, p95, p99 and max of `frameMs` (milliseconds). An empty input gives all zeros and
/// count 0; a NaN or negative value throws std::invalid_argument.
FrameTimeSummary summarizeFrameTimes(std::span<const double> frameMs);

} // namespace cloudlayer
