#include "cloudlayer/FrameStatistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace cloudlayer
{

namespace
{
double percentileOfSorted(const std::vector<double>& sorted, double q)
{
  const double position = q / 100.0 * double(sorted.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, sorted.size() - 1);
  const double fraction = position - double(lower);
  if (fraction == 0.0)
  {
    return sorted[lower]; // an exact rank: no interpolation (and no inf * 0 next to an infinity)
  }
  return std::lerp(sorted[lower], sorted[upper], fraction);
}

std::vector<double> sortedChecked(std::span<const double> values, const char* function)
{
  std::vector<double> sorted(values.begin(), values.end());
  for (double v : sorted)
  {
    if (std::isnan(v))
    {
      throw std::invalid_argument(std::string(function) + ": NaN in input");
    }
  }
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}
} // namespace

double percentile(std::span<const double> values, double q)
{
  if (values.empty())
  {
    throw std::invalid_argument("percentile: empty input");
  }
  if (!(q >= 0.0 && q <= 100.0))
  {
    throw std::invalid_argument("percentile: q must be in [0, 100]");
  }
  return percentileOfSorted(sortedChecked(values, "percentile"), q);
}

FrameTimeSummary summarizeFrameTimes(std::span<const double> frameMs)
{
  FrameTimeSummary summary;
  if (frameMs.empty())
  {
    return summary;
  }
  const std::vector<double> sorted = sortedChecked(frameMs, "summarizeFrameTimes");
  if (sorted.front() < 0.0)
  {
    throw std::invalid_argument("summarizeFrameTimes: negative frame time");
  }
  summary.count = static_cast<int>(sorted.size());
  summary.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / double(sorted.size());
  summary.p50 = percentileOfSorted(sorted, 50.0);
  summary.p95 = percentileOfSorted(sorted, 95.0);
  summary.p99 = percentileOfSorted(sorted, 99.0);
  summary.max = sorted.back();
  return summary;
}

} // namespace cloudlayer
