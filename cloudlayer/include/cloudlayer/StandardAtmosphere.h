#pragma once
// The International Standard Atmosphere (ISO 2533:1975, the same as the ICAO and 1976 US
// standard atmospheres below 50 km): temperature and pressure at a height, the default
// weather for atmospheric refraction of the sun and moon.
namespace cloudlayer
{

/// Geometric heights (metres above mean sea level) covered: the layers from the troposphere
/// (extended 2 km below sea level, as ISO 2533 tabulates it) to the stratopause.
inline constexpr double STANDARD_ATMOSPHERE_MIN_HEIGHT_M = -2000.0;
inline constexpr double STANDARD_ATMOSPHERE_MAX_HEIGHT_M = 50000.0;

/// Temperature and pressure of the standard atmosphere.
struct AtmosphereState
{
  double temperatureC = 15.0;
  double pressureHpa = 1013.25;
};

/// Geopotential height (m') of a geometric height (m), with ISO 2533's Earth radius 6356766 m.
double geopotentialHeightM(double geometricHeightM);

/// The standard atmosphere at geometric height `heightM` (metres above mean sea level), clamped
/// to [STANDARD_ATMOSPHERE_MIN_HEIGHT_M, STANDARD_ATMOSPHERE_MAX_HEIGHT_M]; NaN gives NaN.
AtmosphereState standardAtmosphere(double heightM);

} // namespace cloudlayer
