#pragma once
// A cloud of a field made ready for a renderer: its particles, built by CloudBuilder in the
// cloud's own frame (metres, x y horizontal, z up, origin at the base centre), and the rigid
// transform that puts them into the floating origin's render frame (FloatingOrigin.h; float,
// metres, east-north-up at the current origin). The transform comes from the cloud's ECEF place
// and axes (CloudField.h), so a cloud far from the origin is tilted by the Earth's curvature
// (0.9 degrees at 100 km) and sits lower, as it should.
//
// Precision: the translation is the base centre's render coordinate, rounded once to float
// (FloatingOrigin::toRender: an error of |c| 2^-24, 3 mm at 50 km); the rotation is rounded to
// float (6e-8), which moves a particle 10 km from its base by under 1 mm.
//
// After the origin re-centres (FloatingOrigin::rebaseCount changes), recompute the transform
// with renderTransform; the particles do not change.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudField.h"
#include "cloudlayer/FloatingOrigin.h"

namespace cloudlayer
{

/// render = rotation * cloudFrame + translationM.
struct CloudRenderTransform
{
  glm::mat3 rotation{ 1.0f };
  glm::vec3 translationM{ 0.0f };
  std::uint64_t rebaseCount = 0; ///< the FloatingOrigin::rebaseCount it was made at

  glm::vec3 apply(const glm::vec3& cloudFrameM) const
  {
    return rotation * cloudFrameM + translationM;
  }
};

/// The transform of `cloud` into `origin`'s current render frame.
CloudRenderTransform renderTransform(const FieldCloud& cloud, const FloatingOrigin& origin);

struct CloudInstance
{
  FieldCloud cloud;
  Particles particles; ///< cloud frame (CloudBuilder's)
  CloudRenderTransform transform;

  /// The particles with their centres in render coordinates (radii, optical depths, albedos
  /// and colours as they are; a rigid motion changes none of them).
  Particles renderParticles() const;
};

/// Builds the particles of `cloud` (CloudBuilder, from cloud.build; `particleCount` 0 means the
/// type's default) and its transform into `origin`'s render frame.
CloudInstance makeCloudInstance(const FieldCloud& cloud,
  const FloatingOrigin& origin,
  std::size_t particleCount = 0);

/// makeCloudInstance for each cloud, in order.
std::vector<CloudInstance> makeCloudInstances(const std::vector<FieldCloud>& clouds,
  const FloatingOrigin& origin,
  std::size_t particleCount = 0);

} // namespace cloudlayer
