#include "cloudlayer/MultipleScatteringAmbient.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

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

MultipleScatteringOctaves seriesFitOctaves()
{
  MultipleScatteringOctaves o;
  o.octaves = 8;
  o.extinctionScale = 0.8;
  o.contributionScale = 0.65;
  o.eccentricityScale = 0.75;
  o.bound = OctaveBound::Series;
  return o;
}

MultipleScatteringOctaves parseOctaves(std::string_view text)
{
  const auto fail = [&]() {
    return InputError("multiple scattering '" + escapeForMessage(text) +
      "': expected octaves[_series] or octaves[_series]:A:B:C:N (0 < A <= 1, 0 <= B <= A, 0 <= C <= 1, N in 1..32)");
  };
  MultipleScatteringOctaves o;
  std::string_view rest = text;
  for (const auto& [prefix, bound] :
    { std::pair{ std::string_view("octaves_series"), OctaveBound::Series },
      std::pair{ std::string_view("octaves"), OctaveBound::LightRemoved } })
  {
    if (rest.starts_with(prefix))
    {
      o.bound = bound;
      rest.remove_prefix(prefix.size());
      break;
    }
  }
  if (rest.size() == text.size())
    throw fail(); // neither prefix
  if (rest.empty())
    return o.bound == OctaveBound::Series ? seriesFitOctaves() : o;
  if (rest.front() != ':')
    throw fail();
  rest.remove_prefix(1);
  std::array<double, 3> scales{};
  for (double& value : scales)
  {
    const std::size_t colon = rest.find(':');
    if (colon == std::string_view::npos)
      throw fail();
    const std::string_view field = rest.substr(0, colon);
    const auto r = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size())
      throw fail();
    rest.remove_prefix(colon + 1);
  }
  int n = 0;
  const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), n);
  if (rest.empty() || r.ec != std::errc() || r.ptr != rest.data() + rest.size())
    throw fail();
  o.extinctionScale = scales[0];
  o.contributionScale = scales[1];
  o.eccentricityScale = scales[2];
  o.octaves = n;
  try
  {
    validateOctaves(o);
  }
  catch (const InputError&)
  {
    throw fail();
  }
  return o;
}

std::string octavesName(const MultipleScatteringOctaves& o)
{
  std::string s = o.bound == OctaveBound::Series ? "octaves_series" : "octaves";
  for (double v : { o.extinctionScale, o.contributionScale, o.eccentricityScale })
  {
    std::array<char, 32> buffer{};
    const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    s += ':';
    s.append(buffer.data(), r.ptr);
  }
  return s + ':' + std::to_string(o.octaves);
}

double higherOrderSourceFromPhases(double tau,
  double albedo,
  std::span<const double> phaseOverFourPi,
  const MultipleScatteringOctaves& o,
  double& integral)
{
  const double t = std::max(tau, 0.0);
  const double w = std::clamp(albedo, 0.0, 1.0);
  const std::size_t n = std::min(std::size_t(std::max(o.octaves, 0)), phaseOverFourPi.size());
  double weight = w * o.contributionScale; // (albedo b)^i, from i = 1
  double extinction = o.extinctionScale;   // a^i
  double sum = 0.0;
  double total = 0.0;
  for (std::size_t i = 1; i < n; ++i)
  {
    const double term = weight * std::exp(-extinction * t);
    sum += term * phaseOverFourPi[i];
    total += term;
    weight *= w * o.contributionScale;
    extinction *= o.extinctionScale;
  }
  integral = w * total;
  return w * sum;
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
