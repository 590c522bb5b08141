#include "cloudlayer/PhaseFunction.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <system_error>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"

namespace cloudlayer
{

namespace
{
constexpr double TWO_PI = 2.0 * std::numbers::pi;
constexpr double FOUR_PI = 4.0 * std::numbers::pi;

// Water droplets: Kattawar's (1975) two-term Henyey-Greenstein fit to Deirmendjian's cloud C.1
// Mie phase function (G. W. Kattawar, "A three-parameter analytic phase function for multiple
// scattering calculations", JQSRT 15, 839-849): a forward lobe g1 = 0.824 with weight 0.9724 and
// a back lobe g2 = -0.55 (the glory/backscatter side). Mean cosine 0.786, f_gamma(0.09 sr) 0.266.
// Like every HG fit it flattens the diffraction peak: a Mie computation of C.1 at 0.7 um gives
// p(0) ~ 1600 (this fit 57) and f_gamma(0.09 sr) ~ 0.5, while the side and back lobes match.
constexpr double DROPLET_G1 = 0.824;
constexpr double DROPLET_G2 = -0.55;
constexpr double DROPLET_WEIGHT = 0.9724;

constexpr const char* EXPECTED_FORMS = "expected isotropic, rayleigh, hg:G, cs:G, twolobe or "
                                       "twolobe:G1:G2:W with G in (-1, 1) and W in [0, 1]";

// Shortest decimal spelling that reads back as the same double.
std::string formatNumber(double value)
{
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

void requireG(double g, const char* function, const char* name)
{
  if (!(g > -1.0 && g < 1.0))
  {
    throw std::invalid_argument(std::string(function) + ": " + name + " must be in (-1, 1), got " +
      formatNumber(g));
  }
}

// 1 + g^2 - 2 g mu, written as a sum of two non-negative terms so that the peak (mu = 1 for
// g >= 0, mu = -1 for g < 0) has no cancellation (the plain form loses 4 digits at g = 0.99).
inline double hgDenominator(double g, double mu)
{
  return g >= 0.0 ? (1.0 - g) * (1.0 - g) + 2.0 * g * (1.0 - mu)
                  : (1.0 + g) * (1.0 + g) - 2.0 * g * (1.0 + mu);
}

// 1 - g^2 as (1 - g)(1 + g): the plain form loses 5 digits at g = 0.999999.
inline double oneMinusSquare(double g)
{
  return (1.0 - g) * (1.0 + g);
}

inline double hgValue(double g, double mu)
{
  const double d = hgDenominator(g, mu);
  return oneMinusSquare(g) / (d * std::sqrt(d));
}

// Cornette-Shanks normalisation K = 3/2 (1 - g^2) / (2 + g^2): mean 1 over the sphere (checked
// with the closed form below at gamma = 4 pi, and by quadrature in the tests).
inline double csScale(double g)
{
  return 1.5 * oneMinusSquare(g) / (2.0 + g * g);
}

// The cone is cos(theta) in [1 - x, 1] with x = 1 - cos(theta_c) = gamma / (2 pi) and
// y = 1 + cos(theta_c) = (4 pi - gamma) / (2 pi), both formed from gamma without cancellation.
// r1 = sqrt(D(1)) = 1 - g and s = sqrt(D(cos theta_c)), D(mu) = 1 + g^2 - 2 g mu, s^2 summed from
// non-negative terms as in hgDenominator.
struct ConeTerms
{
  double r1;
  double s;
};

inline ConeTerms coneTerms(double g, double x, double y)
{
  const double s2 =
    g >= 0.0 ? (1.0 - g) * (1.0 - g) + 2.0 * g * x : (1.0 + g) * (1.0 + g) - 2.0 * g * y;
  return { 1.0 - g, std::sqrt(s2) };
}

// HG: 1/2 * integral of HG over [1 - x, 1] = (1 - g^2) / (2 g) * (1 / r1 - 1 / s); with
// s - r1 = 2 g x / (s + r1) this is (1 + g) x / ((s + r1) s), which has no 0/0 at g = 0 and no
// subtraction anywhere (relative error a few ulp for every g in (-1, 1) and every x).
double hgCone(double g, double x, double y)
{
  const ConeTerms t = coneTerms(g, x, y);
  return (1.0 + g) * x / ((t.s + t.r1) * t.s);
}

// Cornette-Shanks: p = K (1 + mu^2) / D^(3/2), K = 3/2 (1 - g^2) / (2 + g^2). With mu = 1 - t,
// 1 + mu^2 = 2 - 2t + t^2 and the moments J_n = integral over t in [0, x] of t^n D^(-3/2) dt,
// after substituting sigma = sqrt(D) and S = s + r1 (so that s - r1 = 2 g x / S):
//   J0 = 2x / (S r1 s),  J1 = 2x^2 / (S^2 s),  J2 = 2x^3 (3 r1 + s) / (3 s S^3),
// free of the 1/g^3 cancellation of the textbook antiderivative. f = K/2 (2 J0 - 2 J1 + J2); as
// 2 - 2t + t^2 >= 1 and J1 <= 2 J0, J2 <= 4 J0, the one subtraction loses at most a factor 10:
// relative error below 1e-14 for every g in (-1, 1) and gamma (checked against 60-digit decimal
// arithmetic for g = 1e-8, 0.85, +-0.999999 and against quadrature to 1e-12 in the tests).
double csCone(double g, double x, double y)
{
  const ConeTerms t = coneTerms(g, x, y);
  const double S = t.s + t.r1;
  const double k = csScale(g);
  const double bracket =
    2.0 / t.r1 - 2.0 * x / S + x * x * (3.0 * t.r1 + t.s) / (3.0 * S * S);
  return k * x / (S * t.s) * bracket;
}

// The numbers of a "name:N1:...:Nk" spelling, exactly N of them; false on anything else
// (empty fields, spaces, '+', trailing characters, out-of-range exponents). NaN and inf parse and
// are left to the range checks.
template <std::size_t N>
bool parseNumbers(std::string_view text, std::array<double, N>& values)
{
  for (std::size_t i = 0; i < N; ++i)
  {
    const std::size_t end = i + 1 < N ? text.find(':') : text.size();
    if (end == std::string_view::npos)
    {
      return false;
    }
    const std::string_view field = text.substr(0, end);
    const auto result = std::from_chars(field.data(), field.data() + field.size(), values[i]);
    if (field.empty() || result.ec != std::errc() || result.ptr != field.data() + field.size())
    {
      return false;
    }
    text.remove_prefix(std::min(text.size(), end + 1));
  }
  return true;
}

// HG's inverse CDF: mu = (1 + g^2 - ((1 - g^2) / (1 - g + 2 g u))^2) / (2 g); isotropic near
// g = 0, where the closed form cancels (|g| < 1e-4: the HG density differs from 1 by < 3e-4).
double sampleHg(double g, double u)
{
  if (std::abs(g) < 1e-4)
  {
    return 1.0 - 2.0 * u;
  }
  const double q = oneMinusSquare(g) / (1.0 - g + 2.0 * g * u);
  return std::clamp((1.0 + g * g - q * q) / (2.0 * g), -1.0, 1.0);
}

bool inOpenUnit(double g)
{
  return g > -1.0 && g < 1.0;
}
} // namespace

PhaseFunction PhaseFunction::isotropic()
{
  return PhaseFunction();
}

PhaseFunction PhaseFunction::rayleigh()
{
  PhaseFunction p;
  p.mKind = PhaseKind::Rayleigh;
  return p;
}

PhaseFunction PhaseFunction::henyeyGreenstein(double g)
{
  requireG(g, "PhaseFunction::henyeyGreenstein", "g");
  PhaseFunction p;
  p.mKind = PhaseKind::HenyeyGreenstein;
  p.mG1 = g;
  return p;
}

PhaseFunction PhaseFunction::cornetteShanks(double g)
{
  requireG(g, "PhaseFunction::cornetteShanks", "g");
  PhaseFunction p;
  p.mKind = PhaseKind::CornetteShanks;
  p.mG1 = g;
  return p;
}

PhaseFunction PhaseFunction::twoLobe(double g1, double g2, double w)
{
  requireG(g1, "PhaseFunction::twoLobe", "g1");
  requireG(g2, "PhaseFunction::twoLobe", "g2");
  if (!(w >= 0.0 && w <= 1.0))
  {
    throw std::invalid_argument(
      "PhaseFunction::twoLobe: w must be in [0, 1], got " + formatNumber(w));
  }
  PhaseFunction p;
  p.mKind = PhaseKind::TwoLobeHG;
  p.mG1 = g1;
  p.mG2 = g2;
  p.mWeight = w;
  return p;
}

PhaseFunction PhaseFunction::cloudDroplets()
{
  return twoLobe(DROPLET_G1, DROPLET_G2, DROPLET_WEIGHT);
}

PhaseFunction PhaseFunction::parse(std::string_view text)
{
  if (text == "isotropic")
  {
    return isotropic();
  }
  if (text == "rayleigh")
  {
    return rayleigh();
  }
  if (text == "twolobe")
  {
    return cloudDroplets();
  }
  std::array<double, 1> one{};
  std::array<double, 3> three{};
  if (text.starts_with("hg:") && parseNumbers(text.substr(3), one) && inOpenUnit(one[0]))
  {
    return henyeyGreenstein(one[0]);
  }
  if (text.starts_with("cs:") && parseNumbers(text.substr(3), one) && inOpenUnit(one[0]))
  {
    return cornetteShanks(one[0]);
  }
  if (text.starts_with("twolobe:") && parseNumbers(text.substr(8), three) &&
    inOpenUnit(three[0]) && inOpenUnit(three[1]) && three[2] >= 0.0 && three[2] <= 1.0)
  {
    return twoLobe(three[0], three[1], three[2]);
  }
  throw InputError("phase function '" + std::string(text) + "': " + EXPECTED_FORMS);
}

std::string PhaseFunction::name() const
{
  switch (mKind)
  {
    case PhaseKind::Isotropic:
      return "isotropic";
    case PhaseKind::Rayleigh:
      return "rayleigh";
    case PhaseKind::HenyeyGreenstein:
      return "hg:" + formatNumber(mG1);
    case PhaseKind::CornetteShanks:
      return "cs:" + formatNumber(mG1);
    case PhaseKind::TwoLobeHG:
      // Always the explicit form (also for cloudDroplets()), so that a stored name does not
      // change meaning if the droplet default is ever refitted.
      return "twolobe:" + formatNumber(mG1) + ":" + formatNumber(mG2) + ":" +
        formatNumber(mWeight);
  }
  return "isotropic";
}

double PhaseFunction::operator()(double cosTheta) const
{
  // Per particle per frame: no throw, no pow; NaN passes through as NaN.
  const double mu = std::clamp(cosTheta, -1.0, 1.0);
  switch (mKind)
  {
    case PhaseKind::Isotropic:
      return 1.0;
    case PhaseKind::Rayleigh:
      return 0.75 * (1.0 + mu * mu);
    case PhaseKind::HenyeyGreenstein:
      return hgValue(mG1, mu);
    case PhaseKind::CornetteShanks:
    {
      const double d = hgDenominator(mG1, mu);
      return csScale(mG1) * (1.0 + mu * mu) / (d * std::sqrt(d));
    }
    case PhaseKind::TwoLobeHG:
      return mWeight * hgValue(mG1, mu) + (1.0 - mWeight) * hgValue(mG2, mu);
  }
  return 1.0;
}

double PhaseFunction::forwardConeFraction(double gammaSr) const
{
  if (!(gammaSr >= 0.0 && gammaSr <= FOUR_PI))
  {
    throw std::invalid_argument(
      "PhaseFunction::forwardConeFraction: gammaSr must be in [0, 4 pi], got " +
      formatNumber(gammaSr));
  }
  if (gammaSr == 0.0)
  {
    return 0.0;
  }
  if (gammaSr == FOUR_PI)
  {
    return 1.0;
  }
  // gamma = 2 pi (1 - cos theta_c): x = 1 - cos theta_c directly, never 1 - cos(acos(...)).
  const double x = gammaSr / TWO_PI;
  const double y = (FOUR_PI - gammaSr) / TWO_PI;
  double f = 0.0;
  switch (mKind)
  {
    case PhaseKind::Isotropic:
      f = 0.5 * x;
      break;
    case PhaseKind::Rayleigh:
    {
      // 3/8 [(1 - c) + (1 - c^3) / 3] with 1 - c^3 = (1 - c)(1 + c + c^2).
      const double c = 1.0 - x;
      f = x * (4.0 + c + c * c) / 8.0;
      break;
    }
    case PhaseKind::HenyeyGreenstein:
      f = hgCone(mG1, x, y);
      break;
    case PhaseKind::CornetteShanks:
      f = csCone(mG1, x, y);
      break;
    case PhaseKind::TwoLobeHG:
      f = mWeight * hgCone(mG1, x, y) + (1.0 - mWeight) * hgCone(mG2, x, y);
      break;
  }
  return std::clamp(f, 0.0, 1.0);
}

double PhaseFunction::sampleCosTheta(Random& rng) const
{
  switch (mKind)
  {
    case PhaseKind::Isotropic:
      return 1.0 - 2.0 * rng.uniform();
    case PhaseKind::Rayleigh:
    {
      // CDF (mu^3 + 3 mu + 4) / 8 = u: the depressed cubic mu^3 + 3 mu - z = 0, z = 8u - 4, has
      // the one real root A - 1 / A with A = cbrt(z / 2 + sqrt(z^2 / 4 + 1)) (A >= 0.41).
      const double z = 8.0 * rng.uniform() - 4.0;
      const double a = std::cbrt(0.5 * z + std::sqrt(0.25 * z * z + 1.0));
      return std::clamp(a - 1.0 / a, -1.0, 1.0);
    }
    case PhaseKind::HenyeyGreenstein:
      return sampleHg(mG1, rng.uniform());
    case PhaseKind::CornetteShanks:
      for (;;)
      {
        const double mu = sampleHg(mG1, rng.uniform());
        if (2.0 * rng.uniform() < 1.0 + mu * mu)
        {
          return mu;
        }
      }
    case PhaseKind::TwoLobeHG:
    {
      const bool first = rng.uniform() < mWeight;
      return sampleHg(first ? mG1 : mG2, rng.uniform());
    }
  }
  return 1.0 - 2.0 * rng.uniform();
}

glm::dvec3 PhaseFunction::sample(const glm::dvec3& direction, Random& rng) const
{
  const double mu = sampleCosTheta(rng);
  const double sinTheta = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  double c = 1.0;
  double s = 0.0;
  rng.unitCircle(c, s);
  // An orthonormal frame around `direction` (Duff et al. 2017, branchless).
  const glm::dvec3& n = direction;
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  const glm::dvec3 t1(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  const glm::dvec3 t2(b, sign + n.y * n.y * a, -n.y);
  return glm::normalize(n * mu + (t1 * c + t2 * s) * sinTheta);
}

} // namespace cloudlayer
