#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/Refraction.h"

namespace
{
struct RefractionCase
{
  double elevationDeg;
  double pressureHpa;
  double temperatureC;
  double refractionDeg;
};
} // namespace

// Saemundsson's formula as SPA eq. 42 writes it, evaluated independently (Python, double
// precision) for this table; at the horizon it gives the classical 29' for a true altitude of 0
// (Meeus ch. 16). Tolerance 1e-7 degrees.
TEST(Refraction, ReferenceTable)
{
  const RefractionCase cases[] = {
    { -0.8, 1010.0, 10.0, 0.6125196 },
    { -0.5, 1010.0, 10.0, 0.5614633 },
    { 0.0, 1010.0, 10.0, 0.4830321 },
    { 0.5, 1010.0, 10.0, 0.4167318 },
    { 1.0, 1010.0, 10.0, 0.3623981 },
    { 2.0, 1010.0, 10.0, 0.2820953 },
    { 5.0, 1010.0, 10.0, 0.1612354 },
    { 10.0, 1010.0, 10.0, 0.0901280 },
    { 20.0, 1010.0, 10.0, 0.0456867 },
    { 30.0, 1010.0, 10.0, 0.0290998 },
    { 45.0, 1010.0, 10.0, 0.0168785 },
    { 60.0, 1010.0, 10.0, 0.0097525 },
    { 80.0, 1010.0, 10.0, 0.0029605 },
    { 89.0, 1010.0, 10.0, 0.0002643 },
    { 10.0, 820.0, 11.0, 0.0729156 }, // SPA example's weather
    { 0.0, 505.0, -10.0, 0.2598823 },
  };
  for (const RefractionCase& c : cases)
  {
    EXPECT_NEAR(cloudlayer::refractionDeg(c.elevationDeg, c.pressureHpa, c.temperatureC),
      c.refractionDeg, 1e-7)
      << c.elevationDeg << " " << c.pressureHpa << " " << c.temperatureC;
  }
}

TEST(Refraction, NoneBelowTheCutOffOrWithoutAir)
{
  const double cutoff = cloudlayer::REFRACTION_CUTOFF_ELEVATION_DEG;
  EXPECT_NEAR(cutoff, -0.83337, 1e-12);
  EXPECT_GT(cloudlayer::refractionDeg(cutoff, 1010.0, 10.0), 0.6);
  EXPECT_EQ(cloudlayer::refractionDeg(std::nextafter(cutoff, -90.0), 1010.0, 10.0), 0.0);
  EXPECT_EQ(cloudlayer::refractionDeg(-5.11, 1010.0, 10.0), 0.0); // the formula's pole
  EXPECT_EQ(cloudlayer::refractionDeg(-90.0, 1010.0, 10.0), 0.0);
  EXPECT_EQ(cloudlayer::refractionDeg(10.0, 0.0, 10.0), 0.0);
  EXPECT_EQ(cloudlayer::apparentElevationDeg(-3.0, 1010.0, 10.0), -3.0);
}

TEST(Refraction, ZenithStaysAtNinety)
{
  for (const double h : { 89.9, 89.99, 90.0 })
  {
    const double r = cloudlayer::refractionDeg(h, 1100.0, -50.0);
    EXPECT_GE(r, 0.0) << h;
    EXPECT_LT(r, 1e-4) << h;
    EXPECT_LE(cloudlayer::apparentElevationDeg(h, 1100.0, -50.0), 90.0) << h;
  }
}

TEST(Refraction, FallsWithElevationAboveTheHorizon)
{
  double previous = 1e9;
  for (double h = -0.8; h <= 89.0; h += 0.1)
  {
    const double r = cloudlayer::refractionDeg(h, 1013.25, 15.0);
    EXPECT_LT(r, previous) << h;
    previous = r;
  }
}

TEST(Refraction, NaNPropagates)
{
  EXPECT_TRUE(std::isnan(cloudlayer::refractionDeg(std::nan(""), 1010.0, 10.0)));
  EXPECT_TRUE(std::isnan(cloudlayer::refractionDeg(10.0, std::nan(""), 10.0)));
  EXPECT_TRUE(std::isnan(cloudlayer::apparentElevationDeg(std::nan(""), 1010.0, 10.0)));
}
