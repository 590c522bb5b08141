#include "cloudlayer/MultipleScatteringAmbient.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double FOUR_PI = 4.0 * std::numbers::pi;

double octaveSum(double tau,
  double cosTheta,
  double albedo,
  const PhaseFunction& phase,
  const MultipleScatteringOctaves& o,
  int first)
{
  validateOctaves(o);
  const double t = std::max(tau, 0.0);
  const double w = std::clamp(albedo, 0.0, 1.0);
  double weight = 1.0;       // (albedo b)^i
  double extinction = 1.0;   // a^i
  double eccentricity = 1.0; // c^i
  double sum = 0.0;
  for (int i = 0; i < o.octaves; ++i)
  {
    if (i >= first)
      sum += weight * std::exp(-extinction * t) * scaledEccentricity(phase, eccentricity)(cosTheta);
    weight *= w * o.contributionScale;
    extinction *= o.extinctionScale;
    eccentricity *= o.eccentricityScale;
  }
  return w * sum / FOUR_PI;
}
} // namespace

void validateOctaves(const MultipleScatteringOctaves& o)
{
  if (!(o.octaves >= 1 && o.octaves <= 32))
    throw InputError("multiple scattering: octaves must be in [1, 32]");
  if (!(o.extinctionScale > 0.0 && o.extinctionScale <= 1.0))
    throw InputError("multiple scattering: extinctionScale must be in (0, 1]");
  if (!(o.contributionScale >= 0.0 && o.contributionScale <= o.extinctionScale))
    throw InputError(
      "multiple scattering: contributionScale must be in [0, extinctionScale] (energy)");
  if (!(o.eccentricityScale >= 0.0 && o.eccentricityScale <= 1.0))
    throw InputError("multiple scattering: eccentricityScale must be in [0, 1]");
}

PhaseFunction scaledEccentricity(const PhaseFunction& phase, double factor)
{
  const double f = std::clamp(factor, 0.0, 1.0);
  switch (phase.kind())
  {
    case PhaseKind::HenyeyGreenstein:
      return PhaseFunction::henyeyGreenstein(phase.g() * f);
    case PhaseKind::CornetteShanks:
      return PhaseFunction::cornetteShanks(phase.g() * f);
    case PhaseKind::TwoLobeHG:
      return PhaseFunction::twoLobe(phase.g() * f, phase.g2() * f, phase.weight());
    case PhaseKind::Isotropic:
    case PhaseKind::Rayleigh:
      break;
  }
  return phase;
}

double multipleScatteringSource(double opticalDepthToSun,
  double cosTheta,
  double albedo,
  const PhaseFunction& phase,
  const MultipleScatteringOctaves& octaves)
{
  return octaveSum(opticalDepthToSun, cosTheta, albedo, phase, octaves, 0);
}

double higherOrderScatteringSource(double opticalDepthToSun,
  double cosTheta,
  double albedo,
  const PhaseFunction& phase,
  const MultipleScatteringOctaves& octaves)
{
  return octaveSum(opticalDepthToSun, cosTheta, albedo, phase, octaves, 1);
}

} // namespace cloudlayer
