#include "cloudlayer/Ephemeris.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <erfa.h>
#include <erfam.h>
#include <GeographicLib/Geocentric.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/DeltaT.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Refraction.h"
#include "cloudlayer/StandardAtmosphere.h"

namespace cloudlayer
{

namespace
{
constexpr double RAD_TO_DEG = 180.0 / std::numbers::pi;
constexpr double SECONDS_PER_DAY = ERFA_DAYSEC;
constexpr double AU_M = ERFA_DAU;
constexpr double C_AU_PER_DAY = ERFA_CMPS * SECONDS_PER_DAY / AU_M;
// Earth's rotation rate (rad/s): the Earth rotation angle's rate, 1.00273781191135448 turns
// per UT1 day.
constexpr double EARTH_ROTATION_RAD_PER_S =
  2.0 * std::numbers::pi * 1.00273781191135448 / SECONDS_PER_DAY;

void checkRange(std::string_view name, double value, double min, double max, std::string_view unit)
{
  if (!(value >= min && value <= max))
  {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "sun and moon: %.*s: expected %.*s in [%g, %g], found %g",
      static_cast<int>(name.size()), name.data(), static_cast<int>(unit.size()), unit.data(), min,
      max, value);
    throw InputError(buffer);
  }
}

glm::dvec3 toGlm(const double v[3])
{
  return { v[0], v[1], v[2] };
}

// r * v for ERFA's row-major matrices.
glm::dvec3 rotate(const double r[3][3], const glm::dvec3& v)
{
  return { r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z,
    r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z, r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z };
}

// transpose(r) * v.
glm::dvec3 rotateBack(const double r[3][3], const glm::dvec3& v)
{
  return { r[0][0] * v.x + r[1][0] * v.y + r[2][0] * v.z,
    r[0][1] * v.x + r[1][1] * v.y + r[2][1] * v.z, r[0][2] * v.x + r[1][2] * v.y + r[2][2] * v.z };
}

// The observer's frame: position in ITRS (metres) and GeographicLib's ENU-to-ITRS rotation.
struct ObserverFrame
{
  glm::dvec3 positionItrsM{ 0.0 };
  std::vector<double> enuToItrs = std::vector<double>(9, 0.0); // row-major
};

SkyDirection skyDirection(const ObserverFrame& frame, const glm::dvec3& directionItrs,
  double distanceM, double pressureHpa, double temperatureC)
{
  const std::vector<double>& m = frame.enuToItrs;
  const glm::dvec3& d = directionItrs;
  // ENU = transpose(M) * ITRS, as GeographicLib's Geocentric::Unrotate.
  const glm::dvec3 enu = glm::normalize(glm::dvec3{ m[0] * d.x + m[3] * d.y + m[6] * d.z,
    m[1] * d.x + m[4] * d.y + m[7] * d.z, m[2] * d.x + m[5] * d.y + m[8] * d.z });
  SkyDirection out;
  out.enu = enu;
  // atan2(0, 0) is 0: a body at the zenith gets azimuth 0, not NaN. fmod maps -0 and -tiny to 0.
  out.azimuthDeg = std::fmod(std::atan2(enu.x, enu.y) * RAD_TO_DEG + 360.0, 360.0);
  out.elevationDeg = std::atan2(enu.z, std::hypot(enu.x, enu.y)) * RAD_TO_DEG;
  out.apparentElevationDeg = apparentElevationDeg(out.elevationDeg, pressureHpa, temperatureC);
  out.distanceM = distanceM;
  return out;
}
} // namespace

SunMoonPosition sunAndMoonPosition(
  const UtcTime& utc, const GeodeticObserver& observer, const EphemerisOptions& options)
{
  checkUtcTime(utc, "sun and moon: UTC time");
  checkRange("latitude", observer.latitudeDeg, -90.0, 90.0, "degrees");
  checkRange("longitude", observer.longitudeDeg, -180.0, 180.0, "degrees");
  checkRange("height", observer.heightM, OBSERVER_MIN_HEIGHT_M, OBSERVER_MAX_HEIGHT_M, "metres");
  checkRange("UT1 - UTC", options.dut1S, -DUT1_LIMIT_S, DUT1_LIMIT_S, "seconds");
  if (options.deltaTS)
  {
    checkRange("delta T", *options.deltaTS, DELTA_T_MIN_S, DELTA_T_MAX_S, "seconds");
  }
  if (options.pressureHpa)
  {
    checkRange("pressure", *options.pressureHpa, 0.0, PRESSURE_MAX_HPA, "hPa");
  }
  if (options.temperatureC)
  {
    checkRange(
      "temperature", *options.temperatureC, TEMPERATURE_MIN_C, TEMPERATURE_MAX_C, "degrees C");
  }

  SunMoonPosition result;
  result.deltaTS = options.deltaTS.value_or(defaultDeltaTS(utc, options.dut1S));
  const AtmosphereState standard = standardAtmosphere(observer.heightM);
  result.pressureHpa = options.pressureHpa.value_or(standard.pressureHpa);
  result.temperatureC = options.temperatureC.value_or(standard.temperatureC);

  // Two-part Julian dates: the MJD zero point plus the day, so the fraction keeps microseconds.
  // A leap second (23:59:60) reads as the next day's first second, as ERFA's eraUtcut1 does.
  double jd0 = 0.0;
  double mjd = 0.0;
  eraCal2jd(utc.year, utc.month, utc.day, &jd0, &mjd);
  const double ut1 = mjd + (utc.secondsOfDay() + options.dut1S) / SECONDS_PER_DAY;
  const double tt = ut1 + result.deltaTS / SECONDS_PER_DAY;

  double gcrsToItrs[3][3];
  eraC2t00b(jd0, tt, jd0, ut1, 0.0, 0.0, gcrsToItrs);

  ObserverFrame frame;
  GeographicLib::Geocentric::WGS84().Forward(observer.latitudeDeg, observer.longitudeDeg,
    observer.heightM, frame.positionItrsM.x, frame.positionItrsM.y, frame.positionItrsM.z,
    frame.enuToItrs);
  // The observer's position (au) and velocity (au/day) relative to the geocentre, GCRS axes.
  const glm::dvec3 velocityItrs = EARTH_ROTATION_RAD_PER_S *
    glm::dvec3{ -frame.positionItrsM.y, frame.positionItrsM.x, 0.0 };
  const glm::dvec3 observerAu = rotateBack(gcrsToItrs, frame.positionItrsM) / AU_M;
  const glm::dvec3 observerAuPerDay =
    rotateBack(gcrsToItrs, velocityItrs) * (SECONDS_PER_DAY / AU_M);

  // Sun: geometric direction from the observer, then aberration for the observer's barycentric
  // velocity (annual + diurnal).
  double earthHeliocentric[2][3];
  double earthBarycentric[2][3];
  eraEpv00(jd0, tt, earthHeliocentric, earthBarycentric); // status 1 outside 1900-2100: kept
  const glm::dvec3 toSunAu = -(toGlm(earthHeliocentric[0]) + observerAu);
  const double sunDistanceAu = glm::length(toSunAu);
  const glm::dvec3 natural = toSunAu / sunDistanceAu;
  const glm::dvec3 velocityC = (toGlm(earthBarycentric[1]) + observerAuPerDay) / C_AU_PER_DAY;
  double pnat[3] = { natural.x, natural.y, natural.z };
  double v[3] = { velocityC.x, velocityC.y, velocityC.z };
  double proper[3];
  eraAb(pnat, v, sunDistanceAu, std::sqrt(1.0 - glm::dot(velocityC, velocityC)), proper);
  result.sun = skyDirection(frame, rotate(gcrsToItrs, toGlm(proper)), sunDistanceAu * AU_M,
    result.pressureHpa, result.temperatureC);

  // Moon: its position a light time ago relative to the observer now. To first order that is
  // the relative position minus the relative velocity times the light time, which is the light
  // time and the aberration together (the Earth's barycentric motion cancels).
  double moon[2][3];
  eraMoon98(jd0, tt, moon);
  const glm::dvec3 toMoonGeometricAu = toGlm(moon[0]) - observerAu;
  const double lightTimeDays = glm::length(toMoonGeometricAu) / C_AU_PER_DAY;
  const glm::dvec3 toMoonAu =
    toMoonGeometricAu - (toGlm(moon[1]) - observerAuPerDay) * lightTimeDays;
  const double moonDistanceAu = glm::length(toMoonAu);
  result.moon = skyDirection(frame, rotate(gcrsToItrs, toMoonAu / moonDistanceAu),
    moonDistanceAu * AU_M, result.pressureHpa, result.temperatureC);

  // Phase angle i at the moon between the sun and the observer.
  const glm::dvec3 moonToSun = toSunAu - toMoonAu;
  const double cosPhase =
    glm::dot(glm::normalize(moonToSun), -toMoonAu / moonDistanceAu);
  result.moonIlluminatedFraction = std::clamp(0.5 * (1.0 + cosPhase), 0.0, 1.0);
  return result;
}

} // namespace cloudlayer
