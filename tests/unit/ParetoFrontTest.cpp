// The Pareto front of (cost, error) points (ParetoFront.h), checked against the definition
// (brute force over all pairs) on fixed and random sets, and the tolerance pick.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ParetoFront.h"
#include "cloudlayer/Random.h"

namespace
{
using namespace cloudlayer;
constexpr double INF = std::numeric_limits<double>::infinity();

// The definition: i is on the front when no j is <= in both and < in one.
std::vector<bool> bruteForce(const std::vector<ParetoPoint>& p)
{
  std::vector<bool> front(p.size(), true);
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    for (std::size_t j = 0; j < p.size(); ++j)
    {
      const bool noWorse = p[j].cost <= p[i].cost && p[j].error <= p[i].error;
      const bool better = p[j].cost < p[i].cost || p[j].error < p[i].error;
      if (j != i && noWorse && better)
      {
        front[i] = false;
      }
    }
  }
  return front;
}
} // namespace

TEST(ParetoFront, SmallCases)
{
  EXPECT_TRUE(paretoFront({}).empty());
  const std::vector<ParetoPoint> one{ { 5.0, 0.1 } };
  EXPECT_EQ(paretoFront(one), std::vector<bool>{ true });
  // A typical sweep: cost rising, error falling then levelling off, one point worse than a
  // cheaper one (index 3), one costlier with the same error as a cheaper one (index 4).
  const std::vector<ParetoPoint> sweep{
    { 1.0, 0.5 }, { 2.0, 0.2 }, { 4.0, 0.1 }, { 8.0, 0.15 }, { 16.0, 0.1 }, { 32.0, 0.09 }
  };
  EXPECT_EQ(paretoFront(sweep), (std::vector<bool>{ true, true, true, false, false, true }));
  // Input order does not matter.
  const std::vector<ParetoPoint> shuffled{
    sweep[3], sweep[5], sweep[0], sweep[4], sweep[2], sweep[1]
  };
  EXPECT_EQ(paretoFront(shuffled), (std::vector<bool>{ false, true, true, false, true, true }));
}

TEST(ParetoFront, TiesAndEqualPoints)
{
  // Equal points do not dominate each other; same cost, larger error is dominated; same error,
  // larger cost is dominated.
  const std::vector<ParetoPoint> p{
    { 1.0, 0.3 }, { 1.0, 0.3 }, { 1.0, 0.4 }, { 2.0, 0.3 }, { 2.0, 0.1 }
  };
  EXPECT_EQ(paretoFront(p), (std::vector<bool>{ true, true, false, false, true }));
}

TEST(ParetoFront, InfinitiesAndNaN)
{
  // +infinity is a value like any other: an error of +inf (a reference that is all black) is
  // dominated by any point no costlier with a finite error; alone at the lowest cost it stays.
  const std::vector<ParetoPoint> p{
    { 1.0, INF }, { 2.0, 0.5 }, { INF, 0.1 }, { 3.0, INF }, { INF, 0.1 }
  };
  EXPECT_EQ(paretoFront(p), (std::vector<bool>{ true, true, true, false, true }));
  EXPECT_EQ(paretoFront(p), bruteForce(p));
  const std::vector<ParetoPoint> allInf{ { 1.0, INF }, { 1.0, INF }, { 2.0, INF } };
  EXPECT_EQ(paretoFront(allInf), (std::vector<bool>{ true, true, false }));

  const double nan = std::nan("");
  for (const ParetoPoint bad : { ParetoPoint{ nan, 0.0 },
         ParetoPoint{ 0.0, nan },
         ParetoPoint{ -INF, 0.0 },
         ParetoPoint{ 0.0, -INF } })
  {
    const std::vector<ParetoPoint> q{ { 1.0, 1.0 }, bad };
    try
    {
      paretoFront(q);
      FAIL() << "expected InputError";
    }
    catch (const InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
    }
  }
}

// Random sets with many ties (values from a small grid) against the definition.
TEST(ParetoFront, MatchesTheDefinitionOnRandomSets)
{
  for (std::uint64_t seed = 1; seed <= 200; ++seed)
  {
    Random rng = Random::stream(seed, 0);
    const int n = 1 + int(rng.uniform(0.0, 40.0));
    std::vector<ParetoPoint> p;
    for (int i = 0; i < n; ++i)
    {
      p.push_back({ std::floor(rng.uniform(0.0, 8.0)), std::floor(rng.uniform(0.0, 8.0)) / 8.0 });
    }
    const std::vector<bool> front = paretoFront(p);
    ASSERT_EQ(front, bruteForce(p)) << "seed " << seed;
    bool any = false;
    for (bool f : front)
    {
      any = any || f;
    }
    EXPECT_TRUE(any) << "a non-empty set has a front";
  }
}

TEST(ParetoFront, CheapestWithinTolerance)
{
  const std::vector<ParetoPoint> sweep{
    { 1.0, 0.5 }, { 2.0, 0.2 }, { 4.0, 0.11 }, { 8.0, 0.15 }, { 16.0, 0.1 }, { 32.0, 0.1 }
  };
  EXPECT_EQ(cheapestWithinTolerance({}, {}), std::nullopt);
  // No tolerance: the most accurate, and of those the cheapest.
  EXPECT_EQ(cheapestWithinTolerance(sweep, {}), std::size_t(4));
  // Within 0.01 of the best (0.1): 0.11 at 4 ms qualifies.
  EXPECT_EQ(cheapestWithinTolerance(sweep, { 0.01, 0.0 }), std::size_t(2));
  EXPECT_EQ(cheapestWithinTolerance(sweep, { 0.0, 0.1 }), std::size_t(2));
  // Just short of it: 0.11 > 0.1 + 0.0099.
  EXPECT_EQ(cheapestWithinTolerance(sweep, { 0.0099, 0.0 }), std::size_t(4));
  // A large tolerance: the cheapest of all.
  EXPECT_EQ(cheapestWithinTolerance(sweep, { 1.0, 0.0 }), std::size_t(0));
  const std::vector<ParetoPoint> allInf{ { 2.0, INF }, { 1.0, INF } };
  EXPECT_EQ(cheapestWithinTolerance(allInf, { 0.1, 0.1 }), std::size_t(1));
  EXPECT_THROW(cheapestWithinTolerance(sweep, { -0.1, 0.0 }), InputError);
  EXPECT_THROW(cheapestWithinTolerance(sweep, { 0.0, std::nan("") }), InputError);
  EXPECT_THROW(cheapestWithinTolerance(sweep, { INF, 0.0 }), InputError);
}
