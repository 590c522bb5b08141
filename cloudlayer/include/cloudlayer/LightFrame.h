#pragma once
// An orthonormal frame around a light direction: the orthographic view from the sun used by the
// shading preprocess. Defined for every unit direction, including the coordinate axes and the
// zenith (no degenerate cross product).
#include <glm/vec3.hpp>

namespace cloudlayer
{

struct LightFrame
{
  glm::dvec3 u{ 1.0, 0.0, 0.0 };      ///< raster x
  glm::dvec3 v{ 0.0, 1.0, 0.0 };      ///< raster y
  glm::dvec3 travel{ 0.0, 0.0, 1.0 };  ///< the direction sunlight travels; u x v = travel
};

/// The frame for light travelling along `travelDirection` (any non-zero finite vector; it is
/// normalised): u and v span the plane perpendicular to it, (u, v, travel) is right-handed.
/// The helper axis is the world axis least aligned with the direction, so the result is
/// continuous except where that choice switches, and never degenerate.
LightFrame makeLightFrame(const glm::dvec3& travelDirection);

} // namespace cloudlayer
