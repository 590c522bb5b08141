#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/StandardAtmosphere.h"

namespace
{
struct IsaCase
{
  double geopotentialHeightM;
  double temperatureC;
  double pressureHpa;
};

// The geometric height of a geopotential height (ISO 2533's radius 6356766 m).
double geometricHeightM(double geopotentialM)
{
  constexpr double R = 6356766.0;
  return R * geopotentialM / (R - geopotentialM);
}
} // namespace

// U.S. Standard Atmosphere 1976 (= ISO 2533 to 50 km), by geopotential height: the layer bases
// of its Table 4 (226.3206, 54.74889, 8.680187, 1.109063 hPa) and tabulated levels. Tolerance:
// 1e-4 relative in pressure, 1e-9 degrees in temperature.
TEST(StandardAtmosphere, ReferenceTable)
{
  const IsaCase cases[] = {
    { -2000.0, 28.0, 1277.74 },
    { -400.0, 17.6, 1062.23 },
    { 0.0, 15.0, 1013.25 },
    { 1000.0, 8.5, 898.746 },
    { 5000.0, -17.5, 540.199 },
    { 11000.0, -56.5, 226.3206 },
    { 15000.0, -56.5, 120.446 },
    { 20000.0, -56.5, 54.74889 },
    { 32000.0, -44.5, 8.680187 },
    { 47000.0, -2.5, 1.109063 },
  };
  for (const IsaCase& c : cases)
  {
    const cloudlayer::AtmosphereState s =
      cloudlayer::standardAtmosphere(geometricHeightM(c.geopotentialHeightM));
    EXPECT_NEAR(s.temperatureC, c.temperatureC, 1e-9) << c.geopotentialHeightM;
    EXPECT_NEAR(s.pressureHpa / c.pressureHpa, 1.0, 1e-4) << c.geopotentialHeightM;
  }
}

TEST(StandardAtmosphere, GeopotentialHeight)
{
  EXPECT_EQ(cloudlayer::geopotentialHeightM(0.0), 0.0);
  EXPECT_NEAR(cloudlayer::geopotentialHeightM(20000.0), 19937.27, 0.01);
  EXPECT_NEAR(cloudlayer::geopotentialHeightM(geometricHeightM(11000.0)), 11000.0, 1e-6);
}

TEST(StandardAtmosphere, ClampsOutsideItsRangeAndKeepsNaN)
{
  const auto low = cloudlayer::standardAtmosphere(cloudlayer::STANDARD_ATMOSPHERE_MIN_HEIGHT_M);
  const auto lower = cloudlayer::standardAtmosphere(-10000.0);
  EXPECT_EQ(low.pressureHpa, lower.pressureHpa);
  const auto high = cloudlayer::standardAtmosphere(cloudlayer::STANDARD_ATMOSPHERE_MAX_HEIGHT_M);
  EXPECT_GT(high.pressureHpa, 0.7);
  EXPECT_LT(high.pressureHpa, 0.9);
  EXPECT_EQ(cloudlayer::standardAtmosphere(1e6).pressureHpa, high.pressureHpa);
  EXPECT_TRUE(std::isnan(cloudlayer::standardAtmosphere(std::nan("")).pressureHpa));
}

TEST(StandardAtmosphere, PressureFallsMonotonically)
{
  double previous = 1e9;
  for (double h = -2000.0; h <= 50000.0; h += 250.0)
  {
    const double p = cloudlayer::standardAtmosphere(h).pressureHpa;
    EXPECT_LT(p, previous) << h;
    previous = p;
  }
}
