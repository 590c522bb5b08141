#include "cloudlayer/SplatInstances.h"

#include <string>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Splat.h"

namespace cloudlayer
{

SplatInstance makeSplatInstance(
  const Particles& particles, std::size_t k, const glm::vec3& colour, const glm::dvec3& originM)
{
  SplatInstance instance;
  instance.centre = glm::vec3(glm::dvec3(particles.centre[k]) + originM);
  const double sigma = double(particles.radiusM[k]) * SIGMA_PER_RADIUS;
  instance.sigmaM = float(sigma);
  instance.tau = particles.tau[k];
  instance.halfSizeM = float(splatHalfSize(sigma, particles.tau[k]));
  instance.colour = colour;
  return instance;
}

void appendSplatInstances(const Particles& particles, std::span<const glm::vec3> colours,
  std::span<const std::uint32_t> order, const glm::dvec3& originM,
  std::vector<SplatInstance>& out)
{
  const std::size_t n = particles.size();
  if (colours.size() != n)
  {
    throw InputError("splat instances: expected one colour per particle (" + std::to_string(n) +
      "), found " + std::to_string(colours.size()));
  }
  out.reserve(out.size() + order.size());
  for (const std::uint32_t k : order)
  {
    if (!(k < n))
    {
      throw InputError("splat instances: order: expected indices below " + std::to_string(n) +
        ", found " + std::to_string(k));
    }
    out.push_back(makeSplatInstance(particles, k, colours[k], originM));
  }
}

} // namespace cloudlayer
