#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ImpostorBudget.h"

using namespace cloudlayer;

TEST(ImpostorBudget, MostUrgentFirstAndCloudsWithoutImpostorBeforeAll)
{
  const std::vector<ImpostorRequest> r = {
    { 0, 64, 1.5, true },
    { 1, 64, 9.0, true },
    { 2, 64, 1.1, false }, // nothing to draw: first, whatever its urgency
    { 3, 64, 3.0, true },
  };
  const auto served = chooseImpostorRegenerations(r, 64 * 64 * 10);
  ASSERT_EQ(served.size(), 4u);
  EXPECT_EQ(served, (std::vector<std::size_t>{ 2, 1, 3, 0 }));
  // Budget for two: the two most urgent.
  EXPECT_EQ(chooseImpostorRegenerations(r, 64 * 64 * 2), (std::vector<std::size_t>{ 2, 1 }));
}

TEST(ImpostorBudget, NeverExceedsThePixelsExceptToGuaranteeProgress)
{
  // Random requests: the served set fits the budget, or is a single request.
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<ImpostorRequest> r;
    const int n = int(next() % 40);
    for (int i = 0; i < n; ++i)
    {
      r.push_back({ std::size_t(i), 1 << (4 + next() % 6), double(next() % 1000) / 100.0,
        next() % 5 != 0 });
    }
    const std::uint64_t budget = 1 + next() % (512 * 512);
    const auto served = chooseImpostorRegenerations(r, budget);
    std::uint64_t spent = 0;
    for (std::size_t i : served)
    {
      spent += impostorPixelCost(r[i].resolution);
    }
    if (served.size() > 1)
    {
      EXPECT_LE(spent, budget);
    }
    EXPECT_EQ(served.empty(), r.empty()); // progress: something is served when asked
    // Most urgent first: the served ones are a prefix of the urgency order.
    for (std::size_t k = 1; k < served.size(); ++k)
    {
      const auto& a = r[served[k - 1]];
      const auto& b = r[served[k]];
      EXPECT_TRUE((!a.hasImpostor && b.hasImpostor) ||
        (a.hasImpostor == b.hasImpostor && a.urgency >= b.urgency));
    }
    // No unserved request is more urgent than a served one (strict priority).
    for (std::size_t i = 0; i < r.size(); ++i)
    {
      if (std::find(served.begin(), served.end(), i) != served.end() || served.empty())
      {
        continue;
      }
      const auto& last = r[served.back()];
      EXPECT_FALSE((!r[i].hasImpostor && last.hasImpostor) ||
        (r[i].hasImpostor == last.hasImpostor && r[i].urgency > last.urgency));
    }
  }
}

TEST(ImpostorBudget, OneCaptureAboveTheBudgetIsStillServedAlone)
{
  const std::vector<ImpostorRequest> r = { { 0, 512, 2.0, true }, { 1, 16, 1.0, true } };
  const auto served = chooseImpostorRegenerations(r, 1000);
  EXPECT_EQ(served, (std::vector<std::size_t>{ 0 })); // the small one does not jump the queue
  EXPECT_TRUE(chooseImpostorRegenerations({}, 1000).empty());
}

TEST(ImpostorBudget, RefusesBadRequests)
{
  const std::vector<ImpostorRequest> zero = { { 0, 0, 1.0, true } };
  EXPECT_THROW(chooseImpostorRegenerations(zero, 100), InputError);
  const std::vector<ImpostorRequest> nan = { { 0, 16, std::nan(""), true } };
  EXPECT_THROW(chooseImpostorRegenerations(nan, 100), InputError);
  const std::vector<ImpostorRequest> inf = { { 0, 16, std::numeric_limits<double>::infinity(), false } };
  EXPECT_EQ(chooseImpostorRegenerations(inf, 100).size(), 1u);
}

TEST(ImpostorBudget, FirstCapturesHaveABudgetOfTheirOwn)
{
  const std::vector<ImpostorRequest> r = {
    { 0, 64, 1.5, true },
    { 1, 32, INFINITY, false },
    { 2, 32, INFINITY, false },
    { 3, 64, 3.0, true },
    { 4, 32, INFINITY, false },
  };
  // The shared budget of one 64^2: the three first captures of 32^2 (3/4 of it), no stale one.
  EXPECT_EQ(chooseImpostorRegenerations(r, 64 * 64), (std::vector<std::size_t>{ 1, 2, 4 }));
  // Apart: all three first captures in a budget of three 32^2, and the most urgent stale one in
  // the regeneration budget of one 64^2.
  EXPECT_EQ(chooseImpostorRegenerations(r, 64 * 64, 3 * 32 * 32),
    (std::vector<std::size_t>{ 1, 2, 4, 3 }));
  // A first-capture budget of two: two of them (by cloud index), the stale ones as before.
  EXPECT_EQ(chooseImpostorRegenerations(r, 64 * 64, 2 * 32 * 32),
    (std::vector<std::size_t>{ 1, 2, 3 }));
  // Progress: below one capture, the first of the first captures alone (no stale one is needed
  // for progress then).
  EXPECT_EQ(chooseImpostorRegenerations(r, 1, 1), (std::vector<std::size_t>{ 1 }));
  // Only stale ones: the first served even above the budget.
  const std::vector<ImpostorRequest> stale = { { 0, 512, 2.0, true }, { 1, 16, 1.0, true } };
  EXPECT_EQ(chooseImpostorRegenerations(stale, 1000, 1000), (std::vector<std::size_t>{ 0 }));
  EXPECT_TRUE(chooseImpostorRegenerations({}, 1000, 1000).empty());
  const std::vector<ImpostorRequest> bad = { { 0, 0, 1.0, true } };
  EXPECT_THROW(chooseImpostorRegenerations(bad, 100, 100), InputError);
}
