#include "cloudlayer/GeoFrame.h"

#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

#include <GeographicLib/Geocentric.hpp>
#include <glm/matrix.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
[[noreturn]] void throwRange(std::string_view what, std::string_view expected, double found)
{
  char buffer[200];
  std::snprintf(buffer,
    sizeof buffer,
    "geographic frame: %.*s: expected %.*s, found %g",
    static_cast<int>(what.size()),
    what.data(),
    static_cast<int>(expected.size()),
    expected.data(),
    found);
  throw InputError(buffer);
}

// Written so that NaN fails.
void checkRange(std::string_view what, double value, double min, double max)
{
  if (!(value >= min && value <= max))
  {
    char expected[80];
    std::snprintf(expected, sizeof expected, "metres in [%g, %g]", min, max);
    throwRange(what, expected, value);
  }
}

void checkFinite(std::string_view what, double value)
{
  if (!std::isfinite(value))
  {
    throwRange(what, "a finite number", value);
  }
}
} // namespace

double normalizeLongitudeDeg(double longitudeDeg)
{
  checkFinite("longitude (degrees)", longitudeDeg);
  // std::remainder is exact and gives [-180, 180]; the half-open range puts 180 at -180.
  const double reduced = std::remainder(longitudeDeg, 360.0);
  return reduced == 180.0 ? -180.0 : reduced;
}

namespace
{
// `position` with its ranges checked and its longitude normalised.
GeodeticPosition checkedGeodetic(const GeodeticPosition& position)
{
  if (!(position.latitudeDeg >= -90.0 && position.latitudeDeg <= 90.0))
  {
    throwRange("latitude", "degrees in [-90, 90]", position.latitudeDeg);
  }
  checkRange("height", position.heightM, GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M);
  return { position.latitudeDeg, normalizeLongitudeDeg(position.longitudeDeg), position.heightM };
}
} // namespace

glm::dvec3 geodeticToEcef(const GeodeticPosition& position)
{
  const GeodeticPosition p = checkedGeodetic(position);
  glm::dvec3 ecef(0.0);
  GeographicLib::Geocentric::WGS84().Forward(
    p.latitudeDeg, p.longitudeDeg, p.heightM, ecef.x, ecef.y, ecef.z);
  return ecef;
}

GeodeticPosition ecefToGeodetic(const glm::dvec3& ecefM)
{
  checkFinite("ECEF x (metres)", ecefM.x);
  checkFinite("ECEF y (metres)", ecefM.y);
  checkFinite("ECEF z (metres)", ecefM.z);
  GeodeticPosition out;
  GeographicLib::Geocentric::WGS84().Reverse(
    ecefM.x, ecefM.y, ecefM.z, out.latitudeDeg, out.longitudeDeg, out.heightM);
  checkRange("height of the ECEF point", out.heightM, GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M);
  out.longitudeDeg = normalizeLongitudeDeg(out.longitudeDeg);
  return out;
}

GeoFrame::GeoFrame(const GeodeticPosition& origin)
  : mOrigin(checkedGeodetic(origin))
{
  // GeographicLib's rotation (row-major, ECEF = M * ENU). Its sincosd makes cos(90) exactly 0,
  // so at a pole the frame is the limit along the origin's meridian.
  std::vector<double> m(9, 0.0);
  GeographicLib::Geocentric::WGS84().Forward(mOrigin.latitudeDeg,
    mOrigin.longitudeDeg,
    mOrigin.heightM,
    mOriginEcefM.x,
    mOriginEcefM.y,
    mOriginEcefM.z,
    m);
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 3; ++col)
    {
      mEnuToEcef[col][row] = m[static_cast<std::size_t>(row * 3 + col)]; // glm: [column][row]
    }
  }
}

glm::dvec3 GeoFrame::ecefToEnu(const glm::dvec3& ecefM) const
{
  return glm::transpose(mEnuToEcef) * (ecefM - mOriginEcefM);
}

glm::dvec3 GeoFrame::enuToEcef(const glm::dvec3& enuM) const
{
  return mOriginEcefM + mEnuToEcef * enuM;
}

glm::dvec3 GeoFrame::ecefToEnuDirection(const glm::dvec3& ecef) const
{
  return glm::transpose(mEnuToEcef) * ecef;
}

glm::dvec3 GeoFrame::enuToEcefDirection(const glm::dvec3& enu) const
{
  return mEnuToEcef * enu;
}

glm::dvec3 GeoFrame::geodeticToEnu(const GeodeticPosition& position) const
{
  return ecefToEnu(geodeticToEcef(position));
}

GeodeticPosition GeoFrame::enuToGeodetic(const glm::dvec3& enuM) const
{
  return ecefToGeodetic(enuToEcef(enuM));
}

glm::dvec3 transportDirection(const GeoFrame& from, const GeoFrame& to, const glm::dvec3& enu)
{
  return to.ecefToEnuDirection(from.enuToEcefDirection(enu));
}

} // namespace cloudlayer
