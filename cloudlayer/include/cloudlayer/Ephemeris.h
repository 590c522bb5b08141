#pragma once
// Sun and moon seen from a place on the Earth at a UTC instant (CONTRACTS.md §5): topocentric
// azimuth and elevation, geometric and refracted, and the moon's illuminated fraction.
//
// Built on ERFA (the BSD-licensed edition of the IAU's SOFA): the Earth's heliocentric and
// barycentric position from eraEpv00 (a fit to VSOP2000, valid 1900-2100), the moon's geocentric
// position from eraMoon98 (Meeus's truncated ELP-2000/82, about 10" over 1900-2100), and the
// celestial-to-terrestrial rotation from eraC2t00b (IAU 2000B precession-nutation, good to 1 mas
// and four times faster than 2000A; Earth rotation angle from UT1; polar motion taken as zero). The sun is corrected for annual and
// diurnal aberration (eraAb, with the observer's barycentric velocity); the moon for light time
// and aberration together, through its velocity relative to the observer. Parallax is exact:
// each direction is from the observer's own position (WGS84, GeographicLib). Light deflection,
// the sun's light time (0.01") and TT - TDB (1.7 ms) are neglected.
//
// Accuracy of the sun against NREL's SPA (Reda & Andreas 2004) with the same ΔT, over 60,000
// random instants and places in 1800-2200 (heights -400 m to 20 km): directions within
// 0.00028 degrees, elevation within 0.00024 degrees; azimuth within 0.00045 degrees below 60
// degrees of elevation (azimuth grows ill-conditioned towards the zenith). SPA omits diurnal
// aberration (up to 0.0001 degrees); the rest is its truncated series. The moon agrees with
// PyEphem's independent theory within 0.0031 degrees. tests/unit/EphemerisTest.cpp holds the
// reference table.
//
// Directions are in GeographicLib's local east-north-up frame at the observer (WGS84 geodetic);
// azimuth is from north, clockwise. At a pole that frame is the limit along the observer's
// meridian: north points along the meridian lon + 180 at the north pole and along lon at the
// south pole, east along lon + 90 at both.
#include <optional>

#include <glm/vec3.hpp>

#include "cloudlayer/UtcTime.h"

namespace cloudlayer
{

/// Valid ranges of the ephemeris inputs (inclusive).
inline constexpr double OBSERVER_MIN_HEIGHT_M = -2000.0;
inline constexpr double OBSERVER_MAX_HEIGHT_M = 50000.0;
inline constexpr double DUT1_LIMIT_S = 120.0;      ///< |UT1 - UTC|
inline constexpr double DELTA_T_MIN_S = -100.0;    ///< TT - UT1
inline constexpr double DELTA_T_MAX_S = 1000.0;
inline constexpr double PRESSURE_MAX_HPA = 1200.0; ///< pressure in [0, PRESSURE_MAX_HPA]
inline constexpr double TEMPERATURE_MIN_C = -100.0;
inline constexpr double TEMPERATURE_MAX_C = 60.0;

/// A place on (or above) the Earth.
struct GeodeticObserver
{
  double latitudeDeg = 0.0;  ///< geodetic latitude (degrees, WGS84), in [-90, 90]
  double longitudeDeg = 0.0; ///< longitude (degrees, east positive), in [-180, 180]
  /// Height (metres) above the WGS84 ellipsoid, in [OBSERVER_MIN_HEIGHT_M, OBSERVER_MAX_HEIGHT_M].
  /// A height above mean sea level may be passed as it is: the geoid's at most 110 m move the
  /// sun by under 0.00001 degrees (they do change the default pressure by 1 %).
  double heightM = 0.0;
};

/// Time scale offsets and weather; each has a documented default.
struct EphemerisOptions
{
  /// UT1 - UTC (seconds), in [-DUT1_LIMIT_S, DUT1_LIMIT_S]; 0 takes UT1 = UTC (error up to
  /// 0.9 s, 0.004 degrees of the sun's hour angle).
  double dut1S = 0.0;
  /// ΔT = TT - UT1 (seconds), in [DELTA_T_MIN_S, DELTA_T_MAX_S]; none: defaultDeltaTS (DeltaT.h).
  std::optional<double> deltaTS;
  /// Station pressure (hPa), in [0, PRESSURE_MAX_HPA]; none: the standard atmosphere at heightM.
  std::optional<double> pressureHpa;
  /// Air temperature (degrees Celsius), in [TEMPERATURE_MIN_C, TEMPERATURE_MAX_C]; none: the
  /// standard atmosphere at heightM.
  std::optional<double> temperatureC;
};

/// Where a body appears from the observer.
struct SkyDirection
{
  double azimuthDeg = 0.0;   ///< from north, clockwise, in [0, 360); 0 at the zenith or nadir
  double elevationDeg = 0.0; ///< geometric (airless) topocentric elevation, in [-90, 90]
  /// elevationDeg plus refraction (Refraction.h) for the options' pressure and temperature.
  double apparentElevationDeg = 0.0;
  glm::dvec3 enu{ 0.0, 0.0, 1.0 }; ///< unit vector [east, north, up] of the geometric direction
  double distanceM = 0.0;          ///< from the observer (metres)
};

struct SunMoonPosition
{
  SkyDirection sun;
  SkyDirection moon;
  /// Fraction of the moon's disc lit by the sun as seen by the observer, in [0, 1]:
  /// (1 + cos i) / 2 with i the phase angle (sun - moon - observer).
  double moonIlluminatedFraction = 0.0;
  double deltaTS = 0.0;      ///< ΔT used (seconds)
  double pressureHpa = 0.0;  ///< pressure used for refraction (hPa)
  double temperatureC = 0.0; ///< temperature used for refraction (degrees Celsius)
};

/// Sun and moon for UTC instant `utc` and `observer`. A pure function: no clock, no state.
/// Throws cloudlayer::InputError, naming the input and its range, when an input is out of its
/// documented range or NaN. Takes about 0.07 ms.
SunMoonPosition sunAndMoonPosition(const UtcTime& utc, const GeodeticObserver& observer,
  const EphemerisOptions& options = {});

} // namespace cloudlayer
