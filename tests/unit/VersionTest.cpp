// Unit test of the generated cloudlayer/Version.h: the string agrees with its components.
#include "cloudlayer/Version.h"

#include <gtest/gtest.h>

#include <string>

TEST(Version, StringMatchesComponents)
{
  const std::string expected = std::to_string(cloudlayer::VERSION_MAJOR) + "." +
    std::to_string(cloudlayer::VERSION_MINOR) + "." + std::to_string(cloudlayer::VERSION_PATCH);
  EXPECT_EQ(std::string(cloudlayer::VERSION), expected);
  EXPECT_GE(cloudlayer::VERSION_MAJOR, 0);
  EXPECT_GE(cloudlayer::VERSION_MINOR, 0);
  EXPECT_GE(cloudlayer::VERSION_PATCH, 0);
}
