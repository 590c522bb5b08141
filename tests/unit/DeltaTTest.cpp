#include <cmath>

#include <gtest/gtest.h>

#include "cloudlayer/DeltaT.h"

using cloudlayer::UtcTime;

namespace
{
struct DeltaTCase
{
  int year;
  int month;
  double deltaTS;
};
} // namespace

// Espenak & Meeus (2006) evaluated at year + (month - 0.5) / 12. Reference values from pvlib's
// independent implementation of the same polynomials (pvlib.spa.calculate_deltat); the
// historical rows agree with the measured ΔT of their Table 1 (1900 -2.7 s, 1950 29.1 s,
// 2000 63.8 s) to 0.1 s. Tolerance 1e-4 s.
TEST(DeltaT, EspenakMeeusPolynomials)
{
  const DeltaTCase cases[] = {
    { 1800, 1, 13.7062 },
    { 1850, 6, 7.1608 },
    { 1900, 1, -2.7278 },
    { 1925, 7, 23.9016 },
    { 1950, 1, 29.0870 },
    { 1959, 12, 33.0852 },
    { 1970, 1, 40.2347 },
    { 1990, 1, 56.9214 },
    { 2000, 1, 63.8738 },
    { 2010, 1, 66.7187 },
    { 2027, 1, 75.7190 },
    { 2050, 1, 93.0848 },
    { 2100, 1, 202.8381 },
    { 2150, 1, 328.5680 },
    { 2200, 12, 444.4136 },
  };
  for (const DeltaTCase& c : cases)
  {
    EXPECT_NEAR(cloudlayer::espenakMeeusDeltaTS(c.year + (c.month - 0.5) / 12.0), c.deltaTS, 1e-4)
      << c.year << "-" << c.month;
  }
  EXPECT_TRUE(std::isnan(cloudlayer::espenakMeeusDeltaTS(1799.9)));
  EXPECT_TRUE(std::isnan(cloudlayer::espenakMeeusDeltaTS(std::nan(""))));
}

TEST(DeltaT, PiecesJoinWithinASecond)
{
  for (const double boundary : { 1860.0, 1900.0, 1920.0, 1941.0, 1961.0, 1986.0, 2005.0, 2050.0,
         2150.0 })
  {
    EXPECT_NEAR(cloudlayer::espenakMeeusDeltaTS(boundary - 1e-9),
      cloudlayer::espenakMeeusDeltaTS(boundary), 1.0)
      << boundary;
  }
}

TEST(DeltaT, LeapSecondTable)
{
  EXPECT_EQ(cloudlayer::taiMinusUtcS(UtcTime{ 1972, 1, 1, 0, 0, 0.0 }), 10.0);
  EXPECT_EQ(cloudlayer::taiMinusUtcS(UtcTime{ 2003, 10, 17, 19, 30, 30.0 }), 32.0);
  EXPECT_EQ(cloudlayer::taiMinusUtcS(UtcTime{ 2016, 12, 31, 23, 59, 60.5 }), 36.0);
  EXPECT_EQ(cloudlayer::taiMinusUtcS(UtcTime{ 2017, 1, 1, 0, 0, 0.0 }), 37.0);
  // 1960-1971: the drifting UTC (1960-01-01: 1.4178180 s + (MJD - 37300) * 0.001296 s).
  EXPECT_NEAR(*cloudlayer::taiMinusUtcS(UtcTime{ 1960, 1, 1, 0, 0, 0.0 }), 0.9434820, 1e-6);
  EXPECT_FALSE(cloudlayer::taiMinusUtcS(UtcTime{ 1959, 12, 31, 0, 0, 0.0 }).has_value());
  EXPECT_FALSE(cloudlayer::taiMinusUtcS(UtcTime{ 2100, 1, 1, 0, 0, 0.0 }).has_value());
}

TEST(DeltaT, DefaultUsesLeapSecondsWhereKnownElseThePolynomials)
{
  // TT - UT1 = 32.184 + (TAI - UTC) - (UT1 - UTC).
  EXPECT_NEAR(cloudlayer::defaultDeltaTS(UtcTime{ 2003, 10, 17, 19, 30, 30.0 }, 0.0), 64.184, 1e-9);
  EXPECT_NEAR(cloudlayer::defaultDeltaTS(UtcTime{ 2024, 6, 1, 0, 0, 0.0 }, 0.0), 69.184, 1e-9);
  EXPECT_NEAR(cloudlayer::defaultDeltaTS(UtcTime{ 2024, 6, 1, 0, 0, 0.0 }, 0.3), 68.884, 1e-9);
  EXPECT_NEAR(cloudlayer::defaultDeltaTS(UtcTime{ 1950, 1, 1, 0, 0, 0.0 }, 0.0), 29.0870, 1e-4);
  EXPECT_NEAR(cloudlayer::defaultDeltaTS(UtcTime{ 2100, 1, 1, 0, 0, 0.0 }, 0.0), 202.8381, 1e-4);
  // Where both apply they agree to a few seconds (measured ΔT 1960: 33.2 s).
  EXPECT_NEAR(cloudlayer::defaultDeltaTS(UtcTime{ 1960, 1, 1, 0, 0, 0.0 }, 0.0),
    cloudlayer::espenakMeeusDeltaTS(1960.04), 0.5);
}
