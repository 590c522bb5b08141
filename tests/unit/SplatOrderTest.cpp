// Back-to-front order of splats and the re-sort rule (SkyWorks: cos < 0.8 or 10 m).
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/SplatOrder.h"

using namespace cloudlayer;

TEST(BackToFrontOrder, FarthestFirstTiesByIndex)
{
  const std::vector<glm::vec3> centres{ { 0, 10, 0 }, { 0, 30, 0 }, { 0, -20, 0 }, { 10, 0, 0 },
    { 0, 0, 30 } };
  const auto order = backToFrontOrder(centres, glm::dvec3(0.0));
  // Distances 10, 30, 20, 10, 30: 30s first (index 1 before 4), then 20, then 10s (0 before 3).
  const std::vector<std::uint32_t> expected{ 1, 4, 2, 0, 3 };
  EXPECT_EQ(order, expected);
}

TEST(BackToFrontOrder, DependsOnTheEye)
{
  const std::vector<glm::vec3> centres{ { 0, 0, 0 }, { 100, 0, 0 } };
  EXPECT_EQ(backToFrontOrder(centres, { -50, 0, 0 }), (std::vector<std::uint32_t>{ 1, 0 }));
  EXPECT_EQ(backToFrontOrder(centres, { 150, 0, 0 }), (std::vector<std::uint32_t>{ 0, 1 }));
  EXPECT_TRUE(backToFrontOrder({}, { 0, 0, 0 }).empty());
}

TEST(BackToFrontOrder, IsAPermutationForManyParticles)
{
  std::vector<glm::vec3> centres;
  for (int i = 0; i < 1000; ++i)
  {
    centres.emplace_back(std::sin(i * 1.7) * 500, std::cos(i * 0.3) * 400, (i % 17) * 10.0);
  }
  const glm::dvec3 eye{ 12.0, -900.0, 40.0 };
  const auto order = backToFrontOrder(centres, eye);
  ASSERT_EQ(order.size(), centres.size());
  std::vector<bool> seen(centres.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    ASSERT_FALSE(seen[order[i]]);
    seen[order[i]] = true;
    if (i > 0)
    {
      EXPECT_GE(glm::length(glm::dvec3(centres[order[i - 1]]) - eye),
        glm::length(glm::dvec3(centres[order[i]]) - eye));
    }
  }
}

TEST(NeedsResort, FirstFrameSorts)
{
  EXPECT_TRUE(needsResort(std::nullopt, SortViewpoint{}));
}

TEST(NeedsResort, TableOfMovesAndTurns)
{
  // Reference cases around the thresholds (defaults: cos 0.8, 10 m).
  const SortViewpoint last{ { 100.0, 200.0, 1200.0 }, { 1.0, 0.0, 0.0 } };
  struct Case
  {
    glm::dvec3 eyeMove;
    double turnDeg; // about z
    bool resort;
  };
  const double limitDeg = std::acos(0.8) * 180.0 / M_PI; // 36.87 degrees
  const Case cases[] = {
    { { 0, 0, 0 }, 0.0, false },
    { { 9.99, 0, 0 }, 0.0, false },
    { { 10.0, 0, 0 }, 0.0, false }, // "more than 10 m"
    { { 10.01, 0, 0 }, 0.0, true },
    { { 0, 6, 8.01 }, 0.0, true },  // 10.006 m diagonally
    { { 0, 0, 0 }, limitDeg - 0.01, false },
    { { 0, 0, 0 }, limitDeg + 0.01, true },
    { { 0, 0, 0 }, 180.0, true },
    { { 5, 0, 0 }, 30.0, false },
  };
  for (const Case& c : cases)
  {
    const double a = c.turnDeg * M_PI / 180.0;
    const SortViewpoint now{ last.eye + c.eyeMove, { std::cos(a), std::sin(a), 0.0 } };
    EXPECT_EQ(needsResort(last, now), c.resort)
      << "move " << glm::length(c.eyeMove) << " m, turn " << c.turnDeg << " deg";
  }
}

TEST(NeedsResort, ViewDirectionsNeedNotBeUnit)
{
  const SortViewpoint last{ { 0, 0, 0 }, { 0, 5, 0 } };
  EXPECT_FALSE(needsResort(last, { { 0, 0, 0 }, { 0, 0.01, 0.001 } }));
}

TEST(NeedsResort, RuleIsAnInput)
{
  const SortViewpoint last{ { 0, 0, 0 }, { 1, 0, 0 } };
  const SortViewpoint moved{ { 3, 0, 0 }, { 1, 0, 0 } };
  EXPECT_FALSE(needsResort(last, moved));
  EXPECT_TRUE(needsResort(last, moved, ResortRule{ 0.8, 2.0 }));
  const SortViewpoint turned{ { 0, 0, 0 }, { 1, 0.2, 0 } }; // cos 0.98
  EXPECT_TRUE(needsResort(last, turned, ResortRule{ 0.99, 10.0 }));
}

TEST(NeedsResort, InvalidInputSorts)
{
  const SortViewpoint last{ { 0, 0, 0 }, { 1, 0, 0 } };
  EXPECT_TRUE(needsResort(last, { { 0, 0, 0 }, { 0, 0, 0 } }));
  EXPECT_TRUE(needsResort(last, { { 0, 0, 0 }, { NAN, 0, 0 } }));
  EXPECT_TRUE(needsResort(last, { { NAN, 0, 0 }, { 1, 0, 0 } }));
  EXPECT_TRUE(needsResort(SortViewpoint{ { 0, 0, 0 }, { 0, 0, 0 } }, last));
}
