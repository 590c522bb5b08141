#include "cloudlayer/WindDrift.h"

#include <cmath>
#include <cstdio>

#include <GeographicLib/Constants.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;
constexpr double MAX_WIND_SPEED_MPS = 150.0;
} // namespace

glm::dvec3 geodeticNormal(double latitudeDeg, double longitudeDeg)
{
  const double phi = latitudeDeg * DEG;
  const double lambda = longitudeDeg * DEG;
  // cos(90 deg) in double is 6e-17, not 0: exact at the poles so that a pole is the axis.
  const double c = std::abs(latitudeDeg) == 90.0 ? 0.0 : std::cos(phi);
  return { c * std::cos(lambda), c * std::sin(lambda), std::sin(phi) };
}

GeodeticPosition normalToGeodetic(const glm::dvec3& n)
{
  GeodeticPosition p;
  const double horizontal = std::hypot(n.x, n.y);
  p.latitudeDeg = std::atan2(n.z, horizontal) / DEG;
  p.longitudeDeg = horizontal > 0.0 ? normalizeLongitudeDeg(std::atan2(n.y, n.x) / DEG) : 0.0;
  p.heightM = 0.0;
  return p;
}

WindDrift::WindDrift(const GeodeticPosition& anchor, const FieldWind& wind)
{
  char buffer[160];
  if (!std::isfinite(wind.fromDeg))
  {
    std::snprintf(buffer,
      sizeof buffer,
      "wind: direction (from, degrees): expected a finite number, found %g",
      wind.fromDeg);
    throw InputError(buffer);
  }
  if (!(wind.speedMps >= 0.0 && wind.speedMps <= MAX_WIND_SPEED_MPS))
  {
    std::snprintf(buffer,
      sizeof buffer,
      "wind: speed: expected m/s in [0, %g], found %g",
      MAX_WIND_SPEED_MPS,
      wind.speedMps);
    throw InputError(buffer);
  }
  const GeoFrame frame(anchor); // checks the anchor's ranges
  if (wind.speedMps == 0.0)
  {
    return;
  }
  // The wind blows towards fromDeg + 180, clockwise from north: (east, north) components.
  const double towards = (wind.fromDeg + 180.0) * DEG;
  const double vEast = wind.speedMps * std::sin(towards);
  const double vNorth = wind.speedMps * std::cos(towards);
  // The principal radii of curvature at the anchor (east: N, north: M), at its height: moving
  // at v, the normal turns at vEast / (N + h) about north and vNorth / (M + h) about east.
  const double a = GeographicLib::Constants::WGS84_a();
  const double f = GeographicLib::Constants::WGS84_f();
  const double e2 = f * (2.0 - f);
  const double s = std::sin(frame.origin().latitudeDeg * DEG);
  const double w = 1.0 - e2 * s * s;
  const double h = frame.origin().heightM;
  const double meridional = a * (1.0 - e2) / (w * std::sqrt(w)) + h;
  const double primeVertical = a / std::sqrt(w) + h;
  const glm::dvec3 east = frame.enuToEcefDirection(glm::dvec3(1.0, 0.0, 0.0));
  const glm::dvec3 north = frame.enuToEcefDirection(glm::dvec3(0.0, 1.0, 0.0));
  const glm::dvec3 up = frame.enuToEcefDirection(glm::dvec3(0.0, 0.0, 1.0));
  const glm::dvec3 normalRate = (vEast / primeVertical) * east + (vNorth / meridional) * north;
  // The rotation whose omega x up is that rate: omega = up x rate (rate is perpendicular to up).
  const glm::dvec3 omega = glm::cross(up, normalRate);
  mRateRadPerS = glm::length(omega);
  mAxis = omega / mRateRadPerS;
}

glm::dmat3 WindDrift::toEarth(double timeS) const
{
  const double theta = mRateRadPerS * timeS;
  if (theta == 0.0)
  {
    return glm::dmat3(1.0);
  }
  // Rodrigues: R = cos I + sin [k]x + (1 - cos) k k^T (glm: m[column][row]).
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const glm::dvec3& k = mAxis;
  glm::dmat3 r(0.0);
  for (int col = 0; col < 3; ++col)
  {
    for (int row = 0; row < 3; ++row)
    {
      r[col][row] = (1.0 - c) * k[row] * k[col] + (row == col ? c : 0.0);
    }
  }
  // [k]x: column x: (0, k.z, -k.y); column y: (-k.z, 0, k.x); column z: (k.y, -k.x, 0).
  r[0][1] += s * k.z;
  r[0][2] -= s * k.y;
  r[1][0] -= s * k.z;
  r[1][2] += s * k.x;
  r[2][0] += s * k.y;
  r[2][1] -= s * k.x;
  return r;
}

} // namespace cloudlayer
