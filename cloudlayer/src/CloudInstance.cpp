#include "cloudlayer/CloudInstance.h"

#include "cloudlayer/CloudBuilder.h"

namespace cloudlayer
{

CloudRenderTransform renderTransform(const FieldCloud& cloud, const FloatingOrigin& origin)
{
  CloudRenderTransform t;
  t.rotation = glm::mat3(cloud.cloudToEnu(origin.frame()));
  t.translationM = origin.toRender(cloud.ecefM);
  t.rebaseCount = origin.rebaseCount();
  return t;
}

Particles CloudInstance::renderParticles() const
{
  Particles out = particles;
  for (glm::vec3& c : out.centre)
  {
    c = transform.apply(c);
  }
  return out;
}

CloudInstance makeCloudInstance(const FieldCloud& cloud,
  const FloatingOrigin& origin,
  std::size_t particleCount)
{
  CloudInstance instance;
  instance.cloud = cloud;
  CloudBuildOptions options = cloud.build;
  options.particleCount = particleCount;
  instance.particles = buildCloud(options);
  instance.transform = renderTransform(cloud, origin);
  return instance;
}

std::vector<CloudInstance> makeCloudInstances(const std::vector<FieldCloud>& clouds,
  const FloatingOrigin& origin,
  std::size_t particleCount)
{
  std::vector<CloudInstance> out;
  out.reserve(clouds.size());
  for (const FieldCloud& c : clouds)
  {
    out.push_back(makeCloudInstance(c, origin, particleCount));
  }
  return out;
}

} // namespace cloudlayer
