#pragma once
// The geographic frame: geodetic coordinates on the WGS84 ellipsoid <-> Earth-centred,
// Earth-fixed (ECEF) Cartesian coordinates <-> a local east-north-up (ENU) frame at a scene
// origin. Built on GeographicLib (Karney): GeographicLib::Geocentric::WGS84() for the exact
// geodetic <-> ECEF conversions and its ENU-to-ECEF rotation, which this frame uses as it is, so
// ENU coordinates agree with GeographicLib::LocalCartesian.
//
// Heights: the project takes an altitude above mean sea level as a height above the WGS84
// ellipsoid. No geoid model is applied; the geoid departs from the ellipsoid by up to about
// 100 m (-106 m to +85 m for EGM2008), which moves a cloud layer as a whole, not its shape.
//
// At a pole the ENU frame is GeographicLib's limit along the origin's meridian: up is the
// axis, east points along the meridian lon + 90, north along lon + 180 at the north pole and
// along lon at the south pole. So the longitude given at a pole still picks the frame.
//
// Precision: everything here is double. ECEF positions are of order 6.4e6 m, so their spacing
// is about 1e-9 m; float render coordinates are FloatingOrigin's business.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace cloudlayer
{

/// Valid range of ellipsoidal heights (metres, inclusive): from below the deepest point of the
/// ocean floor to far above any cloud.
inline constexpr double GEODETIC_MIN_HEIGHT_M = -12000.0;
inline constexpr double GEODETIC_MAX_HEIGHT_M = 1.0e6;

/// A place on or above the Earth (WGS84).
struct GeodeticPosition
{
  double latitudeDeg = 0.0;  ///< geodetic latitude (degrees), in [-90, 90]
  double longitudeDeg = 0.0; ///< longitude (degrees, east positive), any finite value
  /// Height above the WGS84 ellipsoid (metres), in [GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M].
  /// An altitude above mean sea level is taken as this height (no geoid, see above).
  double heightM = 0.0;
};

/// `longitudeDeg` reduced to [-180, 180) exactly (180 maps to -180). Throws InputError when it
/// is not finite.
double normalizeLongitudeDeg(double longitudeDeg);

/// The ECEF position (metres, WGS84) of `position`. Throws InputError, naming the input and its
/// range, when a coordinate is NaN, infinite or out of its range.
glm::dvec3 geodeticToEcef(const GeodeticPosition& position);

/// The geodetic position of ECEF point `ecefM` (metres), longitude in [-180, 180). On the polar
/// axis the longitude is 0. Throws InputError when a coordinate is not finite or when the
/// point's height is outside [GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M] (so the Earth's
/// centre, where latitude is undefined, is refused).
GeodeticPosition ecefToGeodetic(const glm::dvec3& ecefM);

/// An east-north-up frame at a fixed origin on or above the ellipsoid. Cheap to copy (120
/// bytes). The point and direction conversions are pure arithmetic, meant for per-frame
/// use: they do not throw, and a NaN or infinite input gives a non-finite output.
class GeoFrame
{
public:
  /// The frame at `origin`. Throws InputError when `origin` is out of range (geodeticToEcef).
  /// The longitude is normalised to [-180, 180).
  explicit GeoFrame(const GeodeticPosition& origin);

  /// The origin, longitude normalised to [-180, 180).
  const GeodeticPosition& origin() const { return mOrigin; }
  /// The origin in ECEF (metres).
  const glm::dvec3& originEcefM() const { return mOriginEcefM; }
  /// Rotation from ENU to ECEF: its columns are east, north and up as ECEF unit vectors.
  const glm::dmat3& enuToEcefRotation() const { return mEnuToEcef; }

  /// ENU coordinates (metres) of ECEF point `ecefM`.
  glm::dvec3 ecefToEnu(const glm::dvec3& ecefM) const;
  /// ECEF position (metres) of ENU point `enuM`.
  glm::dvec3 enuToEcef(const glm::dvec3& enuM) const;
  /// A direction (any length, not only unit) from ECEF axes to this frame's ENU axes.
  glm::dvec3 ecefToEnuDirection(const glm::dvec3& ecef) const;
  /// A direction from this frame's ENU axes to ECEF axes.
  glm::dvec3 enuToEcefDirection(const glm::dvec3& enu) const;

  /// ENU coordinates (metres) of a geodetic position; throws as geodeticToEcef.
  glm::dvec3 geodeticToEnu(const GeodeticPosition& position) const;
  /// Geodetic position of ENU point `enuM`; throws as ecefToGeodetic.
  GeodeticPosition enuToGeodetic(const glm::dvec3& enuM) const;

private:
  GeodeticPosition mOrigin;
  glm::dvec3 mOriginEcefM{ 0.0 };
  glm::dmat3 mEnuToEcef{ 1.0 };
};

/// Transports direction `enu`, given in the ENU axes of `from`, to the ENU axes of `to` (through
/// ECEF). A pure rotation: the length is kept to rounding (about 1e-16 relative).
glm::dvec3 transportDirection(const GeoFrame& from, const GeoFrame& to, const glm::dvec3& enu);

} // namespace cloudlayer
