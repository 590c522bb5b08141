#include "cloudlayer/EyeScattering.h"

#include <algorithm>
#include <array>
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

void checkSettings(const EyeScatteringSettings& settings)
{
  for (int c = 0; c < 3; ++c)
  {
    if (!(std::isfinite(settings.ambientRadiance[c]) && settings.ambientRadiance[c] >= 0.0f))
    {
      throw InputError("eye scattering: ambient radiance: expected finite components >= 0");
    }
    if (!(settings.airTransmittance[c] >= 0.0f && settings.airTransmittance[c] <= 1.0f))
    {
      throw InputError("eye scattering: air transmittance: expected components in [0, 1]");
    }
    if (!(std::isfinite(settings.airLight[c]) && settings.airLight[c] >= 0.0f))
    {
      throw InputError("eye scattering: air light: expected finite components >= 0");
    }
  }
  if (!settings.multipleScattering)
  {
    return;
  }
  validateOctaves(*settings.multipleScattering);
  for (int c = 0; c < 3; ++c)
  {
    if (!(std::isfinite(settings.sunlight[c]) && settings.sunlight[c] >= 0.0f))
    {
      throw InputError("eye scattering: sunlight: expected finite components >= 0");
    }
  }
}

// Validates what both entry points take; returns the unit direction to the sun.
glm::dvec3 checkInputs(const Particles& particles, std::span<const glm::vec3> incident,
  const glm::dvec3& directionToSun, const EyeScatteringSettings& settings)
{
  validateParticles(particles);
  checkSettings(settings);
  if (incident.size() != particles.size())
  {
    throw InputError("eye scattering: expected one incident light per particle (" +
      std::to_string(particles.size()) + "), found " + std::to_string(incident.size()));
  }
  return checkedUnit(directionToSun, "sun direction");
}

// Octaves 1.. per unit sunlight for one channel, bounded (see the header); `phases` holds
// p_i(theta) / (4 pi).
double higherOrders(double incident, double sunlight, double albedo, std::span<const double> phases,
  const MultipleScatteringOctaves& o)
{
  if (!(sunlight > 0.0) || !(albedo > 0.0))
  {
    return 0.0;
  }
  const double transmittance = std::clamp(incident / sunlight, 0.0, 1.0);
  const double tau = transmittance > 0.0 ? -std::log(transmittance) : 745.0; // exp(-745) = 0
  double integral = 0.0;
  const double h = higherOrderSourceFromPhases(tau, albedo, phases, o, integral);
  if (o.bound == OctaveBound::Series)
  {
    return h; // bounded by the series itself (validateOctaves: b <= a)
  }
  const double allowed = std::clamp(albedo, 0.0, 1.0) * (1.0 - transmittance);
  return integral > allowed ? h * (allowed / integral) : h;
}

// Sky light scattered once toward the eye, one channel (see the header): a (1 - T) L_sky with T
// the transmittance toward the sun that pass 1 implies (0 where the sunlight is 0).
double skyAmbient(double incident, double sunlight, double albedo, double radiance)
{
  const double transmittance = sunlight > 0.0 ? std::clamp(incident / sunlight, 0.0, 1.0) : 0.0;
  return std::clamp(albedo, 0.0, 1.0) * (1.0 - transmittance) * radiance;
}

// The factor that multiplies I_k for a given cos(theta).
template <typename DirectionToEye>
std::vector<glm::vec3> shade(const Particles& particles, std::span<const glm::vec3> incident,
  const glm::dvec3& travel, const EyeScatteringSettings& settings, DirectionToEye directionToEye)
{
  std::vector<glm::vec3> colours(particles.size());
  const bool paper = settings.mode == ScatteringMode::Paper;
  constexpr double INV_4PI = 1.0 / (4.0 * M_PI);
  const bool ambient = settings.ambientRadiance != glm::vec3(0.0f);
  std::vector<PhaseFunction> octavePhases; // p_i, asymmetry scaled by c^i
  if (settings.multipleScattering)
  {
    double c = 1.0;
    for (int i = 0; i < settings.multipleScattering->octaves; ++i)
    {
      octavePhases.push_back(scaledEccentricity(settings.phase, c));
      c *= settings.multipleScattering->eccentricityScale;
    }
  }
  parallelFor(particles.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
    {
      const double cosTheta = glm::dot(travel, directionToEye(k));
      const double factor = settings.phase(cosTheta) * INV_4PI * particles.albedo[k];
      // The paper's linear form scales everything by tau (any finite float).
      const double scale = paper ? double(particles.tau[k]) : 1.0;
      glm::dvec3 c = factor * scale * glm::dvec3(particles.colour[k]) * glm::dvec3(incident[k]);
      if (settings.multipleScattering)
      {
        std::array<double, 32> phases{}; // N <= 32 (validateOctaves)
        for (std::size_t i = 0; i < octavePhases.size(); ++i)
        {
          phases[i] = octavePhases[i](cosTheta) * INV_4PI;
        }
        const std::span<const double> used(phases.data(), octavePhases.size());
        for (int ch = 0; ch < 3; ++ch)
        {
          c[ch] += scale * double(particles.colour[k][ch]) * double(settings.sunlight[ch]) *
            higherOrders(incident[k][ch], settings.sunlight[ch], particles.albedo[k], used,
              *settings.multipleScattering);
        }
      }
      if (ambient)
      {
        for (int ch = 0; ch < 3; ++ch)
        {
          c[ch] += scale * double(particles.colour[k][ch]) *
            skyAmbient(incident[k][ch], settings.sunlight[ch], particles.albedo[k],
              settings.ambientRadiance[ch]);
        }
      }
      // Paper mode: clamped at PAPER_MODE_LIMIT, as pass 1's raster is, so that it never
      // overflows float to inf (and inf * 0 to NaN in the splats).
      if (paper)
      {
        c = glm::min(c, glm::dvec3(PAPER_MODE_LIMIT));
      }
      // The air in front of the cloud (see the header); T = 1, L = 0 leaves c as it is.
      colours[k] = glm::vec3(c * glm::dvec3(settings.airTransmittance) + glm::dvec3(settings.airLight));
    }
  });
  return colours;
}
} // namespace

std::vector<glm::vec3> computeEyeScattering(const Particles& particles,
  std::span<const glm::vec3> incident, const glm::dvec3& directionToSun,
  const glm::dvec3& eyePosition, const EyeScatteringSettings& settings)
{
  const glm::dvec3 toSun = checkInputs(particles, incident, directionToSun, settings);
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
  const glm::dvec3 toSun = checkInputs(particles, incident, directionToSun, settings);
  const glm::dvec3 toEye = checkedUnit(directionToEye, "eye direction");
  return shade(particles, incident, -toSun, settings, [&](std::size_t) { return toEye; });
}

} // namespace cloudlayer
