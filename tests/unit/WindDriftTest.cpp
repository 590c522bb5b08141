#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/WindDrift.h"

namespace
{
using namespace cloudlayer;
constexpr double PI = 3.14159265358979323846;
} // namespace

TEST(WindDrift, NoWindIsIdentity)
{
  const WindDrift none;
  const glm::dmat3 r = none.toEarth(3600.0);
  for (int c = 0; c < 3; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(r[c][k], c == k ? 1.0 : 0.0);
    }
  }
  const WindDrift calm({ 45.0, 7.0, 1000.0 }, { 270.0, 0.0 });
  EXPECT_EQ(calm.rateRadPerS(), 0.0);
}

TEST(WindDrift, IsARotation)
{
  const WindDrift drift({ 30.0, -100.0, 1500.0 }, { 45.0, 25.0 });
  const glm::dmat3 r = drift.toEarth(7200.0);
  const glm::dmat3 i = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(i[c][k], c == k ? 1.0 : 0.0, 1e-14);
    }
  }
  EXPECT_NEAR(glm::determinant(r), 1.0, 1e-14);
}

// The anchor moves downwind by speed * t: checked in the ENU frame of its start point, for
// winds from four directions, at the equator, mid-latitudes and the north pole. Over 600 s at
// 20 m/s (12 km) the arc and its chord differ by 12e3^3 / (24 R^2) = 2 mm and the drop below
// the start's horizontal is 11 m; the meridional radius changes by up to 2e-5 over 12 km of
// latitude (dM/dlat is 64 km per radian at 45 degrees), which moves the end by up to 0.12 m;
// tolerance 0.25 m horizontally.
TEST(WindDrift, AnchorMovesDownwindAtTheWindSpeed)
{
  const double speed = 20.0;
  const double t = 600.0;
  for (const GeodeticPosition& anchor : { GeodeticPosition{ 0.0, 0.0, 1000.0 },
         GeodeticPosition{ 45.0, 7.0, 1500.0 },
         GeodeticPosition{ -60.0, 179.5, 3000.0 },
         GeodeticPosition{ 90.0, 0.0, 1000.0 } })
  {
    for (double from : { 0.0, 90.0, 225.0, 270.0 })
    {
      const WindDrift drift(anchor, { from, speed });
      const GeoFrame frame(anchor);
      const glm::dvec3 up0 = frame.enuToEcefDirection(glm::dvec3(0, 0, 1));
      const glm::dvec3 up1 = drift.toEarth(t) * up0;
      const GeodeticPosition moved{
        std::asin(up1.z) * 180.0 / PI, std::atan2(up1.y, up1.x) * 180.0 / PI, anchor.heightM
      };
      const glm::dvec3 enu = frame.geodeticToEnu(moved);
      const double towards = (from + 180.0) * PI / 180.0;
      EXPECT_NEAR(enu.x, speed * t * std::sin(towards), 0.25) << anchor.latitudeDeg << " " << from;
      EXPECT_NEAR(enu.y, speed * t * std::cos(towards), 0.25) << anchor.latitudeDeg << " " << from;
      EXPECT_NEAR(enu.z, -(speed * t) * (speed * t) / (2.0 * 6.37e6), 0.5);
    }
  }
}

TEST(WindDrift, RejectsBadWind)
{
  EXPECT_THROW(WindDrift({ 45.0, 7.0, 0.0 }, { 270.0, -1.0 }), InputError);
  EXPECT_THROW(WindDrift({ 45.0, 7.0, 0.0 }, { 270.0, 151.0 }), InputError);
  EXPECT_THROW(WindDrift({ 45.0, 7.0, 0.0 }, { std::nan(""), 10.0 }), InputError);
  EXPECT_THROW(WindDrift({ 91.0, 7.0, 0.0 }, { 270.0, 10.0 }), InputError);
}

TEST(WindDrift, NormalsRoundTrip)
{
  for (double lat : { -90.0, -45.0, 0.0, 33.3, 89.999, 90.0 })
  {
    for (double lon : { -180.0, -179.0, 0.0, 120.0, 179.9 })
    {
      const GeodeticPosition p = normalToGeodetic(geodeticNormal(lat, lon));
      EXPECT_NEAR(p.latitudeDeg, lat, 1e-12);
      if (std::abs(lat) < 90.0)
      {
        EXPECT_NEAR(p.longitudeDeg, lon, 1e-9);
      }
    }
  }
}
