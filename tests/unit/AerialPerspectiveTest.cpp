#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "cloudlayer/AerialPerspective.h"

namespace
{
using cloudlayer::AerialPerspective;
using cloudlayer::aerialPerspective;

constexpr double DEG = std::numbers::pi / 180.0;

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}
} // namespace

TEST(AerialPerspective, NothingAtZeroDistance)
{
  const AerialPerspective air =
    aerialPerspective(0.0, direction(0.0, 0.0), direction(30.0, 90.0), 500.0);
  EXPECT_EQ(air.transmittance, glm::dvec3(1.0));
  EXPECT_EQ(air.inScattered, glm::dvec3(0.0));
  EXPECT_EQ(
    aerialPerspective(-5.0, direction(0.0, 0.0), direction(30.0, 90.0), 500.0).transmittance,
    glm::dvec3(1.0));
}

// Farther objects lose more of their light and gain more haze; blue is lost and gained first.
// The haze may fall back by up to 0.5 % once the transmittance is near 0 (the 16 samples spread
// over a longer path; measured 0.1 % at 130 km, looking 1 degree down from 1 km).
TEST(AerialPerspective, MonotoneInDistance)
{
  for (double ve : { 0.0, 5.0, -1.0 })
  {
    AerialPerspective previous;
    for (double d = 1000.0; d <= 200000.0; d *= 1.5)
    {
      const AerialPerspective air =
        aerialPerspective(d, direction(ve, 0.0), direction(20.0, 90.0), 1000.0);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_LE(air.transmittance[c], previous.transmittance[c] + 1e-12) << ve << " " << d;
        EXPECT_GE(air.inScattered[c], previous.inScattered[c] * (1.0 - 5e-3)) << ve << " " << d;
      }
      previous = air;
    }
  }
  const AerialPerspective air =
    aerialPerspective(30000.0, direction(0.0, 0.0), direction(20.0, 90.0), 0.0);
  EXPECT_LT(air.transmittance.z, air.transmittance.x);
}

// A horizontal path at sea level: over 10 km the ground falls away by only 8 m, so the
// transmittance is exp(-extinction(0) * 10 km) within 0.5 %; the meteorological visibility
// (Koschmieder, T = 0.02) is about 40 km for the default aerosol.
TEST(AerialPerspective, HorizontalPathMatchesSeaLevelExtinction)
{
  const cloudlayer::Atmosphere& atmosphere = cloudlayer::Atmosphere::earth();
  const AerialPerspective air =
    aerialPerspective(10000.0, direction(0.0, 0.0), direction(20.0, 90.0), 0.0);
  const glm::dvec3 sigma = atmosphere.extinctionPerM(0.0);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(air.transmittance[c] / std::exp(-sigma[c] * 10000.0), 1.0, 5e-3) << c;
  const double visibilityKm = 3.912 / sigma.y / 1000.0;
  EXPECT_GT(visibilityKm, 30.0);
  EXPECT_LT(visibilityKm, 50.0);
}

// Beyond the end of the atmosphere the haze is the sky itself: the same integral as skyRadiance
// (with the same number of samples) for a ray that leaves the air.
TEST(AerialPerspective, FarLimitIsTheSky)
{
  const cloudlayer::SkyModel& sky = cloudlayer::SkyModel::earth();
  for (double ve : { 90.0, 20.0, 2.0 })
  {
    const glm::dvec3 v = direction(ve, 30.0);
    const glm::dvec3 s = direction(15.0, 120.0);
    const AerialPerspective air =
      aerialPerspective(std::numeric_limits<double>::infinity(), v, s, 2000.0, sky, 32);
    const glm::dvec3 l = sky.skyRadiance(v, s, 2000.0, 32);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(air.inScattered[c], l[c], 1e-12 * l[c]) << ve;
  }
  const AerialPerspective air = { glm::dvec3(0.5), glm::dvec3(0.1, 0.2, 0.3) };
  const glm::dvec3 seen = cloudlayer::applyAerialPerspective(glm::dvec3(1.0, 2.0, 3.0), air);
  EXPECT_EQ(seen, glm::dvec3(0.6, 1.2, 1.8));
}
