#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "cloudlayer/AerialPerspective.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/GroundHaze.h"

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

// The moon's air light adds to the sun's; with no moon (fraction 0) it is the sun's alone, and
// the transmittance never depends on the light.
TEST(AerialPerspective, SunAndMoonAddTheMoonsAirLight)
{
  const glm::dvec3 v = direction(1.0, 40.0);
  const glm::dvec3 sun = direction(-30.0, 200.0);
  const glm::dvec3 moon = direction(35.0, 60.0);
  const AerialPerspective sunOnly = aerialPerspective(20000.0, v, sun, 800.0);
  const AerialPerspective noMoon =
    cloudlayer::aerialPerspectiveSunAndMoon(20000.0, v, sun, moon, 0.0, 800.0);
  EXPECT_EQ(noMoon.transmittance, sunOnly.transmittance);
  EXPECT_EQ(noMoon.inScattered, sunOnly.inScattered);
  const AerialPerspective full =
    cloudlayer::aerialPerspectiveSunAndMoon(20000.0, v, sun, moon, 1.0, 800.0);
  EXPECT_EQ(full.transmittance, sunOnly.transmittance);
  const glm::dvec3 moonAir = aerialPerspective(20000.0, v, moon, 800.0).inScattered;
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(full.inScattered[c],
      sunOnly.inScattered[c] + cloudlayer::moonIrradianceRatio(1.0) * moonAir[c],
      1e-15 + 1e-12 * full.inScattered[c]);
  EXPECT_GT(full.inScattered.y, 0.0);
  EXPECT_THROW(cloudlayer::aerialPerspectiveSunAndMoon(1.0, v, sun, moon, 1.5, 800.0),
    cloudlayer::InputError);
}

// The air light of any segment is at most the sky's radiance along the whole ray (the segment is
// part of that ray; skyRadiance also adds the lit ground where it ends on it), so hazing a far
// object never makes it brighter than the sky behind it; the transmittance falls toward 0 with
// distance along the horizon (green below 10 % at 200 km from 1 km up).
TEST(AerialPerspective, AirLightNeverExceedsTheSky)
{
  const cloudlayer::SkyModel& sky = cloudlayer::SkyModel::earth();
  const glm::dvec3 s = direction(25.0, 150.0);
  for (double ve : { 30.0, 3.0, 0.0, -1.0 })
  {
    const glm::dvec3 v = direction(ve, 10.0);
    const glm::dvec3 whole = sky.skyRadiance(v, s, 1000.0, 64);
    for (double d : { 100.0, 3000.0, 30000.0, 200000.0 })
    {
      const AerialPerspective air = aerialPerspective(d, v, s, 1000.0, sky, 64);
      for (int c = 0; c < 3; ++c)
        EXPECT_LE(air.inScattered[c], whole[c] * (1.0 + 5e-3)) << ve << " " << d; // as above: 0.5 %
    }
  }
  const AerialPerspective far = aerialPerspective(200000.0, direction(0.0, 10.0), s, 1000.0, sky, 64);
  EXPECT_LT(far.transmittance.y, 0.1);
  RecordProperty("transmittance_200km_green", std::to_string(far.transmittance.y));
}

// Ground haze: the table agrees with aerialPerspectiveSunAndMoon along the slant ray to the
// ground point — exactly at a node, within 3 % between nodes (measured 2.2 %, with 72 x 24 nodes;
// the haze is smooth in azimuth and distance) — nothing at zero height and distance, more haze
// farther.
TEST(GroundHaze, MatchesTheSlantRay)
{
  cloudlayer::SkyDomeLights l;
  l.sunDir = direction(20.0, 135.0);
  l.moonDir = direction(-10.0, 0.0);
  l.observerAltitudeM = 1500.0;
  const double h = 900.0;
  const cloudlayer::GroundHaze haze(l, h, 40000.0);
  const auto slant = [&](double e, double n)
  {
    const glm::dvec3 p(e, n, -h);
    return cloudlayer::aerialPerspectiveSunAndMoon(
      glm::length(p), glm::normalize(p), l.sunDir, l.moonDir, 0.0, l.observerAltitudeM);
  };
  // Node: azimuth 0 (east), distance node 23 of 24 (40 km).
  {
    const AerialPerspective got = haze.at(40000.0, 0.0);
    const AerialPerspective want = slant(40000.0, 0.0);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(got.transmittance[c], want.transmittance[c], 1e-9);
      EXPECT_NEAR(got.inScattered[c], want.inScattered[c], 1e-9 * want.inScattered[c]);
    }
  }
  double worst = 0.0;
  for (double d : { 700.0, 3100.0, 9000.0, 27000.0 })
    for (double a : { 10.0, 100.0, 200.0, 333.0 })
    {
      const double e = d * std::cos(a * DEG);
      const double n = d * std::sin(a * DEG);
      const AerialPerspective got = haze.at(e, n);
      const AerialPerspective want = slant(e, n);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(got.transmittance[c], want.transmittance[c], 0.03 * want.transmittance[c]) << d << " " << a;
        EXPECT_NEAR(got.inScattered[c], want.inScattered[c], 0.03 * want.inScattered[c]) << d << " " << a;
        worst = std::max(worst, std::abs(got.inScattered[c] / want.inScattered[c] - 1.0));
      }
    }
  RecordProperty("worst_air_light_error", std::to_string(worst));
  std::printf("ground haze: worst air-light error between nodes %.4f\n", worst);
  EXPECT_GT(haze.at(20000.0, 0.0).inScattered.y, haze.at(2000.0, 0.0).inScattered.y);
  const cloudlayer::GroundHaze flat(l, 0.0, 1000.0);
  EXPECT_EQ(flat.at(0.0, 0.0).transmittance, glm::dvec3(1.0));
  EXPECT_EQ(flat.at(0.0, 0.0).inScattered, glm::dvec3(0.0));
  EXPECT_THROW(cloudlayer::GroundHaze(l, -1.0, 1000.0), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::GroundHaze(l, 10.0, 0.0), cloudlayer::InputError);
}
