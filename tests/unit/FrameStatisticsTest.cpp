// Unit tests of cloudlayer/FrameStatistics.h: percentile (linear interpolation between closest
// ranks, numpy's default) and summarizeFrameTimes. Reference values were worked by hand from
// position = q/100 * (n - 1) in sorted order, and checked with plain python3.
#include "cloudlayer/FrameStatistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace
{

using Values = std::vector<double>;
using cloudlayer::percentile;
using cloudlayer::summarizeFrameTimes;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double INF = std::numeric_limits<double>::infinity();

// Absolute tolerance relative to the magnitude of the expected value.
double tolerance(double expected)
{
  return 1e-12 * std::max(1.0, std::abs(expected));
}

// ---- percentile: reference table ------------------------------------------------------------

struct PercentileCase
{
  const char* name;
  Values values;
  double q;
  double expected;
};

void PrintTo(const PercentileCase& c, std::ostream* os)
{
  *os << c.name;
}

class PercentileTable : public testing::TestWithParam<PercentileCase>
{
};

TEST_P(PercentileTable, MatchesReference)
{
  const PercentileCase& c = GetParam();
  EXPECT_NEAR(percentile(c.values, c.q), c.expected, tolerance(c.expected));
}

TEST_P(PercentileTable, IndependentOfInputOrder)
{
  const PercentileCase& c = GetParam();
  Values reversed(c.values.rbegin(), c.values.rend());
  EXPECT_EQ(percentile(reversed, c.q), percentile(c.values, c.q));
}

Values oneTo(int n)
{
  Values v(static_cast<std::size_t>(n));
  std::iota(v.begin(), v.end(), 1.0);
  return v;
}

Values zeroTo(int n)
{
  Values v(static_cast<std::size_t>(n) + 1);
  std::iota(v.begin(), v.end(), 0.0);
  return v;
}

const Values FRAMES = { 16.7, 16.6, 33.4, 16.8, 17.0, 16.9, 50.1, 16.7 };
// Sorted: 16.6 16.7 16.7 16.8 16.9 17.0 33.4 50.1.

const PercentileCase PERCENTILE_CASES[] = {
  // {1, 2, 3, 4}: position = q/100 * 3.
  { "Four_q0", { 1, 2, 3, 4 }, 0, 1.0 },
  { "Four_q10", { 1, 2, 3, 4 }, 10, 1.3 },   // position 0.3: 1 + 0.3
  { "Four_q25", { 1, 2, 3, 4 }, 25, 1.75 },  // position 0.75
  { "Four_q50", { 1, 2, 3, 4 }, 50, 2.5 },   // position 1.5
  { "Four_q75", { 1, 2, 3, 4 }, 75, 3.25 },  // position 2.25
  { "Four_q90", { 1, 2, 3, 4 }, 90, 3.7 },   // position 2.7
  { "Four_q100", { 1, 2, 3, 4 }, 100, 4.0 },
  // numpy's documentation-style example {15, 20, 35, 40, 50}: position = q/100 * 4.
  { "Five_q5", { 15, 20, 35, 40, 50 }, 5, 16.0 },   // position 0.2: 15 + 0.2 * 5
  { "Five_q30", { 15, 20, 35, 40, 50 }, 30, 23.0 }, // position 1.2: 20 + 0.2 * 15
  { "Five_q40", { 15, 20, 35, 40, 50 }, 40, 29.0 }, // position 1.6: 20 + 0.6 * 15
  { "Five_q50", { 15, 20, 35, 40, 50 }, 50, 35.0 }, // position 2: an exact rank
  { "Five_q100", { 15, 20, 35, 40, 50 }, 100, 50.0 },
  // Unsorted input.
  { "Unsorted_q50", { 3, 1, 2 }, 50, 2.0 },
  { "Unsorted_q0", { 3, 1, 2 }, 0, 1.0 },
  { "Unsorted_q100", { 3, 1, 2 }, 100, 3.0 },
  // A single value is every percentile.
  { "Single_q0", { 7.5 }, 0, 7.5 },
  { "Single_q37", { 7.5 }, 37, 7.5 },
  { "Single_q100", { 7.5 }, 100, 7.5 },
  // Two values: a straight line between them.
  { "Two_q50", { 10, 20 }, 50, 15.0 },
  { "Two_q99", { 10, 20 }, 99, 19.9 },
  // Duplicates.
  { "Duplicates_q50", { 2, 2, 2, 5 }, 50, 2.0 },  // position 1.5 between two 2s
  { "Duplicates_q90", { 2, 2, 2, 5 }, 90, 4.1 },  // position 2.7: 2 + 0.7 * 3
  { "AllEqual_q73", { 4, 4, 4, 4, 4 }, 73, 4.0 },
  // Negative values and zero.
  { "Negative_q50", { -5, -1, 0, 10 }, 50, -0.5 },   // position 1.5
  { "Negative_q12_5", { -5, -1, 0, 10 }, 12.5, -3.5 }, // position 0.375: -5 + 0.375 * 4
  // 1..100: position = q/100 * 99, value = 1 + position.
  { "OneTo100_q0_5", oneTo(100), 0.5, 1.495 },
  { "OneTo100_q50", oneTo(100), 50, 50.5 },
  { "OneTo100_q95", oneTo(100), 95, 95.05 },
  { "OneTo100_q99", oneTo(100), 99, 99.01 },
  // 0..20: position = q/100 * 20; q = 95 lands on the exact rank 19.
  { "ZeroTo20_q95", zeroTo(20), 95, 19.0 },
  { "ZeroTo20_q99", zeroTo(20), 99, 19.8 },
  // Realistic frame times (ms): positions 3.5, 6.65, 6.93 in the sorted order above.
  { "Frames_q50", FRAMES, 50, 16.85 },   // (16.8 + 16.9) / 2
  { "Frames_q95", FRAMES, 95, 44.255 },  // 33.4 + 0.65 * 16.7
  { "Frames_q99", FRAMES, 99, 48.931 },  // 33.4 + 0.93 * 16.7
};

std::string percentileCaseName(const testing::TestParamInfo<PercentileCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, PercentileTable, testing::ValuesIn(PERCENTILE_CASES), percentileCaseName);

// ---- percentile: invalid input --------------------------------------------------------------

TEST(Percentile, EmptyInputThrows)
{
  EXPECT_THROW(percentile(Values{}, 50), std::invalid_argument);
  EXPECT_THROW(percentile(Values{}, 0), std::invalid_argument);
}

TEST(Percentile, QOutsideRangeThrows)
{
  const Values v = { 1, 2, 3 };
  for (double q : { -1e-9, -1.0, 100.000001, 101.0, 1e300, -INF, INF, NaN, -NaN })
  {
    EXPECT_THROW(percentile(v, q), std::invalid_argument) << "q = " << q;
  }
}

TEST(Percentile, QAtBoundsIsMinAndMax)
{
  const Values v = { 9, -3, 4, 12.5, 0 };
  EXPECT_EQ(percentile(v, 0.0), -3.0);
  EXPECT_EQ(percentile(v, -0.0), -3.0);
  EXPECT_EQ(percentile(v, 100.0), 12.5);
}

TEST(Percentile, NaNValueThrows)
{
  EXPECT_THROW(percentile(Values{ NaN }, 50), std::invalid_argument);
  EXPECT_THROW(percentile(Values{ 1, 2, NaN }, 50), std::invalid_argument);
  EXPECT_THROW(percentile(Values{ NaN, 1, 2 }, 0), std::invalid_argument);
  EXPECT_THROW(percentile(Values{ 1, -NaN, 2 }, 100), std::invalid_argument);
}

TEST(Percentile, InputIsNotModified)
{
  const Values original = { 5, 3, 9, 1 };
  Values v = original;
  (void)percentile(v, 50);
  EXPECT_EQ(v, original);
}

TEST(Percentile, InfiniteValues)
{
  // Infinity is not NaN, so it is a valid value (only NaN is rejected). Mathematically:
  //  - where position = q/100 * (n - 1) is an exact rank, the percentile is the sorted value at
  //    that rank; nothing is interpolated, so an infinite neighbour must not matter;
  //  - strictly between a finite value and +inf (or -inf and a finite value) the interpolation is
  //    +inf (or -inf).
  // BUG (reported): the implementation always evaluates lo + (hi - lo) * fraction. With fraction 0
  // and an infinite neighbour that is inf * 0 = NaN (at q = 100 with max +inf, inf - inf = NaN);
  // with lo = -inf it is -inf + inf = NaN. numpy's default has a related flaw at exact ranks
  // (numpy/numpy#12282, open), but numpy interpolates -inf correctly where t >= 0.5.
  const Values v = { 1, 2, INF };  // sorted ranks 0, 1, 2 at q = 0, 50, 100
  EXPECT_EQ(percentile(v, 0), 1.0);
  EXPECT_EQ(percentile(v, 50), 2.0);   // fails: NaN from 2 + (inf - 2) * 0
  EXPECT_EQ(percentile(v, 75), INF);   // position 1.5: 2 + (inf - 2) * 0.5
  EXPECT_EQ(percentile(v, 100), INF);  // fails: NaN from inf + (inf - inf) * 0
  const Values w = { -INF, 1, 2 };
  EXPECT_EQ(percentile(w, 0), -INF);   // fails: NaN from -inf + (1 + inf) * 0
  EXPECT_EQ(percentile(w, 25), -INF);  // fails: NaN from -inf + (1 + inf) * 0.5
  EXPECT_EQ(percentile(w, 50), 1.0);
  EXPECT_EQ(percentile(w, 100), 2.0);
}

// ---- percentile: properties ---------------------------------------------------------------------

// A small deterministic generator (64-bit LCG, Knuth's MMIX constants) for reproducible data.
class Lcg
{
public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi)
  {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * double(state_ >> 11) / 9007199254740992.0; // [lo, hi)
  }

private:
  std::uint64_t state_;
};

TEST(Percentile, MonotoneInQAndWithinRange)
{
  Lcg rng(42);
  Values v(257);
  for (double& x : v)
  {
    x = rng.uniform(5.0, 40.0);
  }
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  double previous = -INF;
  for (int step = 0; step <= 400; ++step)
  {
    const double q = step * 0.25;
    const double p = percentile(v, q);
    EXPECT_GE(p, previous) << "q = " << q;
    EXPECT_GE(p, *lo);
    EXPECT_LE(p, *hi);
    previous = p;
  }
}

TEST(Percentile, ExactRanksGiveTheSortedValues)
{
  // With n = 11, q = 10 k lands exactly on rank k.
  const Values v = { 0.5, 8, 3, 3, 21, -4, 9.25, 100, 7, 1, 2 };
  Values sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k <= 10; ++k)
  {
    EXPECT_NEAR(percentile(v, 10.0 * k), sorted[std::size_t(k)], 1e-12) << "rank " << k;
  }
}

// ---- summarizeFrameTimes --------------------------------------------------------------------

struct SummaryCase
{
  const char* name;
  Values frameMs;
  double mean, p50, p95, p99, max;
  int count;
};

void PrintTo(const SummaryCase& c, std::ostream* os)
{
  *os << c.name;
}

class SummarizeFrameTimesTable : public testing::TestWithParam<SummaryCase>
{
};

TEST_P(SummarizeFrameTimesTable, MatchesReference)
{
  const SummaryCase& c = GetParam();
  const cloudlayer::FrameTimeSummary s = summarizeFrameTimes(c.frameMs);
  EXPECT_EQ(s.count, c.count);
  EXPECT_NEAR(s.mean, c.mean, tolerance(c.mean));
  EXPECT_NEAR(s.p50, c.p50, tolerance(c.p50));
  EXPECT_NEAR(s.p95, c.p95, tolerance(c.p95));
  EXPECT_NEAR(s.p99, c.p99, tolerance(c.p99));
  EXPECT_EQ(s.max, c.max);
}

TEST_P(SummarizeFrameTimesTable, PercentilesAgreeWithPercentile)
{
  const SummaryCase& c = GetParam();
  const cloudlayer::FrameTimeSummary s = summarizeFrameTimes(c.frameMs);
  EXPECT_EQ(s.p50, percentile(c.frameMs, 50));
  EXPECT_EQ(s.p95, percentile(c.frameMs, 95));
  EXPECT_EQ(s.p99, percentile(c.frameMs, 99));
  EXPECT_EQ(s.max, percentile(c.frameMs, 100));
}

const SummaryCase SUMMARY_CASES[] = {
  { "Single", { 16.7 }, 16.7, 16.7, 16.7, 16.7, 16.7, 1 },
  { "Zero", { 0.0 }, 0, 0, 0, 0, 0, 1 },
  // Positions 1.5, 2.85, 2.97: 20 + 5, 30 + 8.5, 30 + 9.7.
  { "Four", { 40, 10, 30, 20 }, 25, 25, 38.5, 39.7, 40, 4 },
  // 1..100 ms: mean 50.5; positions 49.5, 94.05, 98.01.
  { "OneTo100", oneTo(100), 50.5, 50.5, 95.05, 99.01, 100, 100 },
  // Sum 184.2 over 8 frames: mean 23.025; percentiles as in the percentile table.
  { "Frames", FRAMES, 23.025, 16.85, 44.255, 48.931, 50.1, 8 },
  // A steady 60 Hz with one 100 ms hitch in 50 frames: mean (49 * 16.5 + 100) / 50 = 18.17;
  // positions 24.5 and 46.55 are steady frames, position 48.51 is 16.5 + 0.51 * 83.5 = 59.085.
  { "OneHitch", [] { Values v(50, 16.5); v[17] = 100; return v; }(), 18.17, 16.5, 16.5, 59.085, 100, 50 },
};

std::string summaryCaseName(const testing::TestParamInfo<SummaryCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, SummarizeFrameTimesTable, testing::ValuesIn(SUMMARY_CASES), summaryCaseName);

TEST(SummarizeFrameTimes, EmptyIsAllZero)
{
  const cloudlayer::FrameTimeSummary s = summarizeFrameTimes(Values{});
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.p50, 0.0);
  EXPECT_EQ(s.p95, 0.0);
  EXPECT_EQ(s.p99, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

TEST(SummarizeFrameTimes, NaNThrows)
{
  EXPECT_THROW(summarizeFrameTimes(Values{ NaN }), std::invalid_argument);
  EXPECT_THROW(summarizeFrameTimes(Values{ 16.6, NaN, 16.7 }), std::invalid_argument);
}

TEST(SummarizeFrameTimes, NegativeThrows)
{
  EXPECT_THROW(summarizeFrameTimes(Values{ -0.001 }), std::invalid_argument);
  EXPECT_THROW(summarizeFrameTimes(Values{ 16.6, 16.7, -1e-300 }), std::invalid_argument);
  EXPECT_THROW(summarizeFrameTimes(Values{ -INF, 16.7 }), std::invalid_argument);
}

TEST(SummarizeFrameTimes, InfiniteFrameTime)
{
  // An infinite frame time is not NaN and not negative, so it is accepted. Sorted {16.6, 16.7, inf}:
  // p50 is the exact rank 1 (16.7); p95 and p99 interpolate towards inf (positions 1.9, 1.98).
  // BUG (reported): p50 comes out NaN, from 16.7 + (inf - 16.7) * 0, while max is inf.
  const cloudlayer::FrameTimeSummary s = summarizeFrameTimes(Values{ 16.6, INF, 16.7 });
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.mean, INF);
  EXPECT_EQ(s.p50, 16.7); // fails: NaN
  EXPECT_EQ(s.p95, INF);
  EXPECT_EQ(s.p99, INF);
  EXPECT_EQ(s.max, INF);
}

TEST(SummarizeFrameTimes, OrderedAndBoundedOnRandomData)
{
  Lcg rng(7);
  Values v(10000);
  for (double& x : v)
  {
    x = rng.uniform(8.0, 33.0);
  }
  const cloudlayer::FrameTimeSummary s = summarizeFrameTimes(v);
  const double lo = *std::min_element(v.begin(), v.end());
  EXPECT_EQ(s.count, 10000);
  EXPECT_LE(lo, s.p50);
  EXPECT_LE(s.p50, s.p95);
  EXPECT_LE(s.p95, s.p99);
  EXPECT_LE(s.p99, s.max);
  EXPECT_EQ(s.max, *std::max_element(v.begin(), v.end()));
  EXPECT_GE(s.mean, lo);
  EXPECT_LE(s.mean, s.max);
  // Uniform on [8, 33): mean, median near 20.5, p95 near 31.75, p99 near 32.75 (loose: sampling).
  EXPECT_NEAR(s.mean, 20.5, 0.3);
  EXPECT_NEAR(s.p50, 20.5, 0.5);
  EXPECT_NEAR(s.p95, 31.75, 0.3);
  EXPECT_NEAR(s.p99, 32.75, 0.15);
  EXPECT_EQ(s.p95, percentile(v, 95));
}

} // namespace
