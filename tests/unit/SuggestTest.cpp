#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/Suggest.h"

namespace
{
struct DistanceCase
{
  const char* a;
  const char* b;
  std::size_t distance;
};
} // namespace

TEST(EditDistance, ReferenceTable)
{
  const DistanceCase cases[] = {
    { "", "", 0 },
    { "", "abc", 3 },
    { "abc", "", 3 },
    { "run", "run", 0 },
    { "rnu", "run", 1 },         // adjacent swap
    { "--frams", "--frames", 1 }, // deletion
    { "kitten", "sitting", 3 },   // the classic
    { "ca", "abc", 3 },           // OSA (not full Damerau, which gives 2)
    { "Run", "run", 1 },          // case-sensitive
  };
  for (const DistanceCase& c : cases)
  {
    EXPECT_EQ(cloudlayer::editDistance(c.a, c.b), c.distance) << c.a << " / " << c.b;
    EXPECT_EQ(cloudlayer::editDistance(c.b, c.a), c.distance) << "symmetry: " << c.a << " / " << c.b;
  }
}

TEST(SuggestNearest, FindsLikelyTypos)
{
  const std::vector<std::string> options{ "--out", "--frames", "--frame-every", "--size" };
  EXPECT_EQ(cloudlayer::suggestNearest("--frams", options), "--frames");
  EXPECT_EQ(cloudlayer::suggestNearest("--szie", options), "--size");
  EXPECT_EQ(cloudlayer::suggestNearest("--ot", options), "--out");
}

TEST(SuggestNearest, NothingForUnrelatedNames)
{
  const std::vector<std::string> options{ "--out", "--frames" };
  EXPECT_FALSE(cloudlayer::suggestNearest("--backend", options).has_value());
  EXPECT_FALSE(cloudlayer::suggestNearest("x", std::vector<std::string>{}).has_value());
}

TEST(SuggestNearest, TiesGoToTheFirstCandidate)
{
  const std::vector<std::string> options{ "abcd", "abce" };
  EXPECT_EQ(cloudlayer::suggestNearest("abcf", options), "abcd");
}
