// The re-shade schedule over a sequence of sun directions (ReshadeSchedule.h).
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ReshadeRule.h"
#include "cloudlayer/ReshadeSchedule.h"

namespace
{
using namespace cloudlayer;
constexpr double DEG = M_PI / 180.0;

// A sun turning about z at `stepDeg` per step, `steps` + 1 directions, 30 degrees up.
std::vector<glm::dvec3> turning(double stepDeg, int steps)
{
  std::vector<glm::dvec3> d;
  for (int i = 0; i <= steps; ++i)
  {
    const double a = double(i) * stepDeg * DEG;
    d.push_back({ std::cos(a) * std::cos(30.0 * DEG),
      std::sin(a) * std::cos(30.0 * DEG),
      std::sin(30.0 * DEG) });
  }
  return d;
}
} // namespace

TEST(ReshadeSchedule, EmptyAndStill)
{
  EXPECT_TRUE(reshadeSchedule({}, 0.5).empty());
  const std::vector<glm::dvec3> still(100, glm::dvec3(0.3, 0.4, 0.8));
  EXPECT_EQ(reshadeSchedule(still, 0.5), std::vector<std::size_t>{ 0 });
}

// A sun turning by a fixed step: the arc between consecutive re-shades is the first multiple of
// the step that reaches the threshold, so the count is (steps / ceil(threshold / arc-step)) + 1;
// the shading is never the threshold or more from the sun between re-shades.
TEST(ReshadeSchedule, CountAndStalenessForAMovingSun)
{
  const double stepDeg = 0.01; // along a circle of elevation 30: 0.01 * cos 30 degrees of arc
  const int steps = 20000;
  const std::vector<glm::dvec3> sun = turning(stepDeg, steps);
  const double arcStep = angleBetweenDeg(sun[0], sun[1]);
  for (double threshold : { 0.1, 0.5, 2.0, 5.0 })
  {
    const std::vector<std::size_t> s = reshadeSchedule(sun, threshold);
    const int every = int(std::ceil(threshold / arcStep - 1e-9));
    // The arc of k steps along a small circle is slightly less than k arc steps: an interval is
    // `every` or `every + 1` steps long.
    EXPECT_GE(s.size(), std::size_t(steps / (every + 1))) << threshold;
    EXPECT_LE(s.size(), std::size_t(steps / every + 1)) << threshold;
    ASSERT_EQ(s.front(), 0u);
    std::size_t k = 0;
    for (std::size_t i = 0; i < sun.size(); ++i)
    {
      if (k + 1 < s.size() && s[k + 1] == i)
      {
        ++k;
      }
      EXPECT_LT(angleBetweenDeg(sun[s[k]], sun[i]), threshold) << threshold << " at " << i;
    }
    for (std::size_t j = 1; j < s.size(); ++j)
    {
      EXPECT_GE(angleBetweenDeg(sun[s[j - 1]], sun[s[j]]), threshold);
      EXPECT_LT(angleBetweenDeg(sun[s[j - 1]], sun[s[j] - 1]), threshold);
    }
  }
  // A smaller threshold never re-shades less.
  EXPECT_GT(reshadeSchedule(sun, 0.1).size(), reshadeSchedule(sun, 0.5).size());
}

TEST(ReshadeSchedule, BadInput)
{
  const std::vector<glm::dvec3> sun = turning(0.1, 10);
  EXPECT_THROW(reshadeSchedule(sun, 0.0), InputError);
  EXPECT_THROW(reshadeSchedule({}, std::nan("")), InputError);
  std::vector<glm::dvec3> bad = sun;
  bad[5] = glm::dvec3(0.0);
  EXPECT_THROW(reshadeSchedule(bad, 0.5), InputError);
  bad[5] = glm::dvec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0);
  EXPECT_THROW(reshadeSchedule(bad, 0.5), InputError);
}
