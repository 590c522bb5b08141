#pragma once
// Atmospheric refraction of a celestial body's elevation: Saemundsson's formula (Sky & Telescope
// 72, 70, 1986; Meeus, Astronomical Algorithms, 2nd ed., eq. 16.4) scaled for pressure and
// temperature, exactly as NREL's SPA applies it (Reda & Andreas 2004, eq. 42), including SPA's
// rule of no refraction once the body is below the horizon by more than the sun's radius plus
// the refraction at the horizon (so that our apparent elevations match SPA's everywhere).
namespace cloudlayer
{

/// Below this geometric elevation (degrees) no refraction is applied: SPA's
/// -(0.26667 + 0.5667), the sun's semi-diameter plus the refraction at the horizon. The
/// formula itself diverges near -5 degrees.
inline constexpr double REFRACTION_CUTOFF_ELEVATION_DEG = -(0.26667 + 0.5667);

/// Refraction (degrees, >= 0) to add to a geometric (airless) elevation `elevationDeg`
/// (degrees, in [-90, 90]) for station pressure `pressureHpa` (hPa, >= 0; 0 means no air) and
/// temperature `temperatureC` (degrees Celsius, > -273.15):
/// `(P / 1010) (283 / (273 + T)) 1.02 / (60 tan(h + 10.3 / (h + 5.11)))`, arguments in degrees.
/// 0 below REFRACTION_CUTOFF_ELEVATION_DEG. A NaN argument gives NaN.
double refractionDeg(double elevationDeg, double pressureHpa, double temperatureC);

/// `elevationDeg + refractionDeg(...)`, capped at 90 degrees.
double apparentElevationDeg(double elevationDeg, double pressureHpa, double temperatureC);

} // namespace cloudlayer
