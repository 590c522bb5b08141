#include "cloudlayer/EyeScattering.h"

#include <cmath>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Parallel.h"

namespace cloudlayer
{

namespace
{
glm::dvec3 checkedUnit(const glm::dvec3& v, const char* what)
{
  const double length = glm::length(v);
  if (!(length > 0.0 && std::isfinite(length)))
  {
    throw InputError(std::string("eye scattering: ") + what + ": expected a finite non-zero vector");
  }
  return v / length;
}

// Validates what both entry points take; returns the unit direction to the sun.
glm::dvec3 checkInputs(const Particles& particles, std::span<const glm::vec3> incident,
  const glm::dvec3& directionToSun)
{
  validateParticles(particles);
  if (incident.size() != particles.size())
  {
    throw InputError("eye scattering: expected one incident light per particle (" +
      std::to_string(particles.size()) + "), found " + std::to_string(incident.size()));
  }
  return checkedUnit(directionToSun, "sun direction");
}

// The factor that multiplies I_k for a given cos(theta).
template <typename DirectionToEye>
std::vector<glm::vec3> shade(const Particles& particles, std::span<const glm::vec3> incident,
  const glm::dvec3& travel, const EyeScatteringSettings& settings, DirectionToEye directionToEye)
{
  std::vector<glm::vec3> colours(particles.size());
  const bool paper = settings.mode == ScatteringMode::Paper;
  constexpr double INV_4PI = 1.0 / (4.0 * M_PI);
  parallelFor(particles.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
    {
      const double cosTheta = glm::dot(travel, directionToEye(k));
      const double factor = settings.phase(cosTheta) * INV_4PI * particles.albedo[k];
      if (!paper)
      {
        colours[k] = float(factor) * particles.colour[k] * incident[k];
        continue;
      }
      // The paper's linear form grows with tau (any finite float) and I_k (up to
      // PAPER_MODE_LIMIT): formed in double and clamped at PAPER_MODE_LIMIT, as pass 1's raster
      // is, so that it never overflows float to inf (and inf * 0 to NaN in the splats).
      const glm::dvec3 c = factor * double(particles.tau[k]) * glm::dvec3(particles.colour[k]) *
        glm::dvec3(incident[k]);
      colours[k] = glm::vec3(glm::min(c, glm::dvec3(PAPER_MODE_LIMIT)));
    }
  });
  return colours;
}
} // namespace

std::vector<glm::vec3> computeEyeScattering(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& eyePosition, const EyeScatteringSettings& settings)
{
  const glm::dvec3 toSun = checkInputs(particles, incident, directionToSun);
  if (!(std::isfinite(eyePosition.x) && std::isfinite(eyePosition.y) && std::isfinite(eyePosition.z)))
  {
    throw InputError("eye scattering: eye position: expected finite coordinates");
  }
  return shade(particles, incident, -toSun, settings, [&](std::size_t k) {
    const glm::dvec3 d = eyePosition - glm::dvec3(particles.centre[k]);
    const double length = glm::length(d);
    return length > 0.0 ? d / length : -toSun;
  });
}

std::vector<glm::vec3> computeEyeScatteringForDirection(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& directionToEye, const EyeScatteringSettings& settings)
{
  const glm::dvec3 toSun = checkInputs(particles, incident, directionToSun);
  const glm::dvec3 toEye = checkedUnit(directionToEye, "eye direction");
  return shade(particles, incident, -toSun, settings, [&](std::size_t) { return toEye; });
}

} // namespace cloudlayer
