#pragma once
// The wind frame of a cloud field: the frame its cells are fixed in, which has drifted with the
// layer's wind since the layer's epoch. The drift is a rotation of the whole globe (a
// solid-body rotation of the ellipsoid's normal directions) about the axis that carries the
// wind's anchor point along the wind: at the anchor the clouds move exactly downwind at the
// wind's speed; elsewhere they follow the great circles parallel to that motion, at a speed
// that falls off as cos(d / R) with the distance d from the anchor's great circle (1 - 3e-5 at
// 50 km, 1 - 1.2e-4 at 100 km), which is how a uniform wind over a region looks on a globe.
// A rotation keeps every distance and area, so the field's pattern, its cloud density and every
// cloud's id stay as they were; only where they are changes.
//
// Why a rotation and not a shift in latitude and longitude: a shift in degrees is not a motion
// of fixed ground speed (it shrinks to nothing at a pole, and a northerly wind would push the
// field over the pole in a tangle); a rotation is the same everywhere, poles included.
//
// Directions are unit vectors in Earth-centred axes (CubeSphereGrid.h); up at a point is the
// ellipsoid's normal there, so a unit vector is a (geodetic latitude, longitude).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "cloudlayer/GeoFrame.h"

namespace cloudlayer
{

/// A wind as weather reports give it: where it blows from, and how fast.
struct FieldWind
{
  double fromDeg =
    0.0; ///< direction the wind blows from (degrees clockwise from true north), finite
  double speedMps = 0.0; ///< speed (m/s), in [0, 150]
};

/// The unit normal of the WGS84 ellipsoid at geodetic (latitudeDeg, longitudeDeg).
glm::dvec3 geodeticNormal(double latitudeDeg, double longitudeDeg);
/// The geodetic latitude and longitude (degrees, longitude in [-180, 180)) of unit normal `n`;
/// the height is left 0. On the polar axis the longitude is 0.
GeodeticPosition normalToGeodetic(const glm::dvec3& n);

class WindDrift
{
public:
  /// No drift (identity at every time).
  WindDrift() = default;

  /// The drift of `wind` blowing at `anchor` (its height: where the wind blows, e.g. the layer's
  /// base, which sets the arc radius). Throws InputError when the anchor is out of range
  /// (GeoFrame.h) or the wind's direction is not finite or its speed outside [0, 150] m/s.
  WindDrift(const GeodeticPosition& anchor, const FieldWind& wind);

  /// Rotation (radians per second) of the globe. Chosen so that the anchor's surface point moves
  /// at the wind's velocity exactly: the normal turns at vEast / (N + h) and vNorth / (M + h),
  /// M and N the ellipsoid's principal radii of curvature at the anchor, h its height (so the
  /// rate is speed / (the radius of curvature along the wind + h)).
  double rateRadPerS() const { return mRateRadPerS; }
  /// The unit rotation axis (Earth-centred); any unit vector when there is no wind.
  const glm::dvec3& axis() const { return mAxis; }

  /// The rotation from the wind frame to the Earth at `timeS` (seconds since the layer's epoch,
  /// finite; negative goes back in time): Earth direction = rotation * wind-frame direction.
  glm::dmat3 toEarth(double timeS) const;

private:
  glm::dvec3 mAxis{ 0.0, 0.0, 1.0 };
  double mRateRadPerS = 0.0;
};

} // namespace cloudlayer
