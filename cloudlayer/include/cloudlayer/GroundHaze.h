#pragma once
// Aerial perspective on flat ground around the eye (issue #5 item 5: haze on the terrain):
// AerialPerspective.h's transmittance and air light from the eye to each point of a horizontal
// ground plane, tabulated once per eye height over the horizontal offset from the point under
// the eye, so that a renderer can haze thousands of ground vertices per update (VTK's GL2
// backend has no fog).
//
// Table: absolute azimuth (full circle: the moon's air light need not be symmetric about the
// sun's vertical), uniform nodes; horizontal distance d in [0, maxDistanceM], nodes spaced
// quadratically (d = max (k / (n - 1))^2), dense near the eye where the haze changes fastest
// relative to the distance. Each node is aerialPerspectiveSunAndMoon along the slant ray to the
// ground point (length sqrt(d^2 + h^2)); lookups interpolate bilinearly; beyond maxDistanceM the
// last node is used. A hazed surface of radiance L looks like T L + L_air
// (applyAerialPerspective).
#include <vector>

#include "cloudlayer/AerialPerspective.h"
#include "cloudlayer/SkyDome.h"

namespace cloudlayer
{

struct GroundHazeSettings
{
  int azimuthNodes = 72;  ///< over the full circle (5 degrees apart), in [4, 1024]
  int distanceNodes = 24; ///< from 0 to maxDistanceM, in [2, 1024]
  int steps = 16;         ///< samples per ray (aerialPerspective), in [2, 4096]
};

class GroundHaze
{
public:
  /// `lights.observerAltitudeM` is the eye's altitude above sea level; the ground lies
  /// `eyeHeightAboveGroundM` (>= 0) below it; `maxDistanceM` > 0. Throws InputError for values
  /// out of range, and as SkyDome does for the lights.
  GroundHaze(const SkyDomeLights& lights,
    double eyeHeightAboveGroundM,
    double maxDistanceM,
    const GroundHazeSettings& settings = {},
    const SkyModel& sky = SkyModel::earth());

  /// The air between the eye and the ground point at horizontal offset (east, north) metres from
  /// the point under the eye.
  AerialPerspective at(double eastM, double northM) const;

  double eyeHeightAboveGroundM() const { return mHeight; }
  double maxDistanceM() const { return mMaxDistance; }

private:
  GroundHazeSettings mSettings;
  double mHeight = 0.0;
  double mMaxDistance = 0.0;
  std::vector<AerialPerspective> mTable; // [azimuth node][distance node]
};

} // namespace cloudlayer
