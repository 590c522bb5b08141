#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudField.h"
#include "cloudlayer/CloudInstance.h"
#include "cloudlayer/FloatingOrigin.h"

namespace
{
using namespace cloudlayer;

CloudFieldLayer smallLayer()
{
  CloudFieldLayer layer;
  layer.type = CloudType::CumulusHumilis;
  layer.coverage = 0.4;
  layer.baseMslM = 1000.0;
  layer.topMslM = 1800.0;
  layer.region = GeoCircle{ 52.0, 4.0, 4000.0 };
  layer.seed = 9;
  return layer;
}
} // namespace

// The instance's particles are CloudBuilder's for the cloud's options, and the transform puts
// each one where the cloud's ECEF place and axes say: within 2 mm of FloatingOrigin::toRender of
// the particle's ECEF position (float rounding: clouds are within 5 km of the origin here, so
// |c| 2^-24 < 0.3 mm for the translation, 6e-8 * 2 km for the rotation, plus the comparison's own
// rounding).
TEST(CloudInstance, ParticlesLandWhereTheFieldSays)
{
  const CloudField field(smallLayer());
  const auto clouds = field.cloudsInRegion(0.0);
  ASSERT_FALSE(clouds.empty());
  const FloatingOrigin origin({ 52.0, 4.0, 1500.0 });
  const auto instances = makeCloudInstances(clouds, origin, 500);
  ASSERT_EQ(instances.size(), clouds.size());
  for (const CloudInstance& instance : instances)
  {
    CloudBuildOptions options = instance.cloud.build;
    options.particleCount = 500;
    const Particles expected = buildCloud(options);
    ASSERT_EQ(instance.particles.size(), expected.size());
    EXPECT_EQ(instance.particles.centre, expected.centre);
    EXPECT_EQ(instance.transform.translationM, origin.toRender(instance.cloud.ecefM));
    const Particles render = instance.renderParticles();
    EXPECT_EQ(render.radiusM, expected.radiusM);
    EXPECT_EQ(render.tau, expected.tau);
    for (std::size_t k = 0; k < render.size(); k += 50)
    {
      const glm::dvec3 local(expected.centre[k]);
      const glm::dvec3 ecef = instance.cloud.ecefM + instance.cloud.cloudToEcef * local;
      EXPECT_LT(
        glm::length(glm::dvec3(render.centre[k]) - glm::dvec3(origin.toRender(ecef))), 2e-3);
    }
  }
}

// After the origin re-centres, a recomputed transform puts the base centre at the same ECEF
// point (to float rounding within 8 km: 0.5 mm; tolerance 1 mm), and "up" in the cloud's frame is
// the ellipsoid's normal at the cloud in either frame.
TEST(CloudInstance, TransformFollowsARebase)
{
  const CloudField field(smallLayer());
  const auto clouds = field.cloudsInRegion(0.0);
  ASSERT_FALSE(clouds.empty());
  FloatingOrigin origin({ 52.0, 4.0, 1500.0 }, 1000.0);
  const FieldCloud& cloud = clouds.front();
  const CloudRenderTransform before = renderTransform(cloud, origin);
  ASSERT_TRUE(origin.update(origin.frame().enuToEcef(glm::dvec3(3000.0, 0.0, 0.0))).has_value());
  const CloudRenderTransform after = renderTransform(cloud, origin);
  EXPECT_EQ(after.rebaseCount, before.rebaseCount + 1);
  EXPECT_LT(glm::length(origin.fromRender(after.translationM) - cloud.ecefM), 1e-3);
  const glm::dvec3 upEcef = cloud.cloudToEcef[2];
  const glm::vec3 upRender = after.rotation * glm::vec3(0.0f, 0.0f, 1.0f);
  EXPECT_LT(glm::length(glm::dvec3(upRender) - glm::dvec3(origin.toRenderDirection(upEcef))), 1e-6);
}
