// Unit tests of cloudlayer/PhaseFunction.h: normalisation (mean 1 over the sphere), the forward
// cone fraction f_gamma (DESIGN.md §2) against quadrature and against reference values, symmetry,
// limits, parse/name round trips and the error cases.
//
// Quadrature: 16-point Gauss-Legendre on panels graded geometrically (ratio 2, 46 panels) toward
// both ends of the interval, where the peaks of every phase function here lie (mu = +-1). On a
// panel [h, 2h] away from the peak the nearest singularity of HG/CS is at least 1.5 panel
// widths from its centre, so each panel converges like 5.8^-32; with HG g = 0.99 (peak 2e4, width
// 1e-4 in mu) the rule reproduces the closed forms to ~1e-15. Tolerances below are 1e-12
// (relative) unless stated.
//
// Reference values were computed with python3's decimal module at 60 digits from the textbook
// (cancellation-prone, harmless at that precision) closed forms, with pi to 60 digits.
#include "cloudlayer/PhaseFunction.h"

#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

using cloudlayer::InputError;
using cloudlayer::PhaseFunction;
using cloudlayer::PhaseKind;

constexpr double PI = std::numbers::pi;
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double INF = std::numeric_limits<double>::infinity();

// ---- quadrature ---------------------------------------------------------------------------------

constexpr int GL_POINTS = 16;
constexpr int GRADED_PANELS = 45; // smallest panel: half the interval times 2^-45

struct GaussLegendre
{
  std::array<double, GL_POINTS> node{};
  std::array<double, GL_POINTS> weight{};
};

// Nodes and weights on [-1, 1] by Newton iteration on the Legendre polynomial.
GaussLegendre makeGaussLegendre()
{
  GaussLegendre rule;
  constexpr int n = GL_POINTS;
  for (int i = 0; i < n; ++i)
  {
    double x = std::cos(PI * (i + 0.75) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration)
    {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k)
      {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16)
      {
        break;
      }
    }
    rule.node[static_cast<std::size_t>(i)] = x;
    rule.weight[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

const GaussLegendre& gaussLegendre()
{
  static const GaussLegendre rule = makeGaussLegendre();
  return rule;
}

// Integral of f(u) over u in [lo, hi] by offsets d from an end: f(end -+ d) for d in [d0, d1].
template <typename F>
double panel(F&& f, double d0, double d1)
{
  const GaussLegendre& rule = gaussLegendre();
  const double centre = 0.5 * (d0 + d1);
  const double halfWidth = 0.5 * (d1 - d0);
  double sum = 0.0;
  for (int i = 0; i < GL_POINTS; ++i)
  {
    const auto k = static_cast<std::size_t>(i);
    sum += rule.weight[k] * f(centre + halfWidth * rule.node[k]);
  }
  return sum * halfWidth;
}

// Integral over [lo, hi], graded toward both ends.
template <typename F>
double integrate(F&& f, double lo, double hi)
{
  const double half = 0.5 * (hi - lo);
  auto fromLo = [&](double d) { return f(lo + d); };
  auto fromHi = [&](double d) { return f(hi - d); };
  double sum = 0.0;
  double outer = half;
  for (int k = 0; k < GRADED_PANELS; ++k)
  {
    const double inner = 0.5 * outer;
    sum += panel(fromLo, inner, outer) + panel(fromHi, inner, outer);
    outer = inner;
  }
  return sum + panel(fromLo, 0.0, outer) + panel(fromHi, 0.0, outer);
}

// (1 / 4 pi) * integral of p over the sphere.
double sphereMean(const PhaseFunction& p)
{
  return 0.5 * integrate([&](double mu) { return p(mu); }, -1.0, 1.0);
}

// Mean cosine (1 / 4 pi) * integral of mu p over the sphere.
double meanCosine(const PhaseFunction& p)
{
  return 0.5 * integrate([&](double mu) { return mu * p(mu); }, -1.0, 1.0);
}

// f_gamma by quadrature in t = 1 - cos(theta) over [0, gamma / (2 pi)].
double coneFractionByQuadrature(const PhaseFunction& p, double gammaSr)
{
  const double x = gammaSr / (2.0 * PI);
  return 0.5 * integrate([&](double t) { return p(1.0 - t); }, 0.0, x);
}

// ---- the table of phase functions ---------------------------------------------------------------

struct PhaseCase
{
  std::string label;
  PhaseFunction phase;
  double meanCosine; // expected asymmetry <cos theta>
};

void PrintTo(const PhaseCase& c, std::ostream* os)
{
  *os << c.label;
}

double csMeanCosine(double g)
{
  return 3.0 * g * (4.0 + g * g) / (5.0 * (2.0 + g * g));
}

std::vector<PhaseCase> allCases()
{
  std::vector<PhaseCase> cases;
  cases.push_back({ "isotropic", PhaseFunction::isotropic(), 0.0 });
  cases.push_back({ "rayleigh", PhaseFunction::rayleigh(), 0.0 });
  const double gs[] = { -0.9, -0.5, 0.0, 0.3, 0.85, 0.95, 0.99 };
  for (double g : gs)
  {
    cases.push_back({ "hg:" + std::to_string(g), PhaseFunction::henyeyGreenstein(g), g });
    cases.push_back(
      { "cs:" + std::to_string(g), PhaseFunction::cornetteShanks(g), csMeanCosine(g) });
  }
  struct Lobes
  {
    double g1, g2, w;
  };
  const Lobes lobes[] = { { 0.85, -0.3, 0.9 }, { 0.99, -0.9, 0.5 }, { 0.95, 0.3, 0.0 },
    { -0.5, 0.99, 1.0 }, { 0.0, 0.0, 0.25 }, { 0.824, -0.55, 0.9724 } };
  for (const Lobes& l : lobes)
  {
    cases.push_back({ "twolobe:" + std::to_string(l.g1) + ":" + std::to_string(l.g2) + ":" +
        std::to_string(l.w),
      PhaseFunction::twoLobe(l.g1, l.g2, l.w), l.w * l.g1 + (1.0 - l.w) * l.g2 });
  }
  cases.push_back({ "cloudDroplets", PhaseFunction::cloudDroplets(),
    0.9724 * 0.824 + (1.0 - 0.9724) * -0.55 });
  return cases;
}

class PhaseTable : public testing::TestWithParam<PhaseCase>
{
};

INSTANTIATE_TEST_SUITE_P(PhaseAllKinds, PhaseTable, testing::ValuesIn(allCases()),
  [](const testing::TestParamInfo<PhaseCase>& param)
  { return "case" + std::to_string(param.index); });

TEST_P(PhaseTable, MeanOverSphereIsOne)
{
  EXPECT_NEAR(sphereMean(GetParam().phase), 1.0, 1e-12);
}

TEST_P(PhaseTable, MeanCosineMatchesAsymmetry)
{
  EXPECT_NEAR(meanCosine(GetParam().phase), GetParam().meanCosine, 1e-12);
}

TEST_P(PhaseTable, ConeFractionMatchesQuadrature)
{
  const PhaseFunction& p = GetParam().phase;
  const double gammas[] = { 1e-8, 1e-6, 0.09, 1.0, 3.0, 2.0 * PI, 10.0, 4.0 * PI };
  for (double gamma : gammas)
  {
    const double expected = coneFractionByQuadrature(p, gamma);
    EXPECT_NEAR(p.forwardConeFraction(gamma), expected, 1e-12 * expected) << "gamma " << gamma;
  }
}

TEST_P(PhaseTable, ConeFractionBoundedMonotoneWithExactEnds)
{
  const PhaseFunction& p = GetParam().phase;
  EXPECT_EQ(p.forwardConeFraction(0.0), 0.0);
  EXPECT_EQ(p.forwardConeFraction(-0.0), 0.0);
  EXPECT_EQ(p.forwardConeFraction(4.0 * PI), 1.0);
  double previous = 0.0;
  constexpr int steps = 300; // log-spaced from 1e-12 sr to 4 pi
  for (int i = 0; i <= steps; ++i)
  {
    const double gamma = std::min(4.0 * PI, 1e-12 * std::pow(4.0 * PI / 1e-12, double(i) / steps));
    const double f = p.forwardConeFraction(gamma);
    ASSERT_TRUE(f >= 0.0 && f <= 1.0) << "gamma " << gamma << ": " << f;
    ASSERT_GE(f, previous) << "gamma " << gamma;
    previous = f;
  }
  EXPECT_EQ(previous, 1.0);
  // Just inside the ends.
  EXPECT_GT(p.forwardConeFraction(std::numeric_limits<double>::denorm_min()), -1e-300);
  EXPECT_LE(p.forwardConeFraction(std::nextafter(4.0 * PI, 0.0)), 1.0);
  EXPECT_GT(p.forwardConeFraction(std::nextafter(4.0 * PI, 0.0)), 1.0 - 1e-12);
}

TEST_P(PhaseTable, TinyConeIsForwardValueTimesSolidAngle)
{
  // f ~ p(0) gamma / (4 pi) as gamma -> 0, with a relative correction of order
  // |d ln p / d mu| * gamma / (4 pi): below 1e-7 at gamma = 1e-12 for HG 0.99.
  const PhaseFunction& p = GetParam().phase;
  const double gamma = 1e-12;
  const double expected = p(1.0) * gamma / (4.0 * PI);
  EXPECT_NEAR(p.forwardConeFraction(gamma), expected, 1e-7 * expected);
}

TEST_P(PhaseTable, NameRoundTrips)
{
  const PhaseFunction& p = GetParam().phase;
  const PhaseFunction q = PhaseFunction::parse(p.name());
  EXPECT_EQ(q.kind(), p.kind());
  EXPECT_EQ(q.g(), p.g());
  EXPECT_EQ(q.g2(), p.g2());
  EXPECT_EQ(q.weight(), p.weight());
  EXPECT_EQ(q.name(), p.name());
}

TEST_P(PhaseTable, ClampsCosine)
{
  const PhaseFunction& p = GetParam().phase;
  EXPECT_EQ(p(1.5), p(1.0));
  EXPECT_EQ(p(INF), p(1.0));
  EXPECT_EQ(p(-7.0), p(-1.0));
  EXPECT_EQ(p(-INF), p(-1.0));
  EXPECT_TRUE(std::isfinite(p(1.0)) && p(1.0) > 0.0);
  EXPECT_TRUE(std::isfinite(p(-1.0)) && p(-1.0) > 0.0);
}

// ---- reference values (DESIGN.md §2) -----------------------------------------------------------

TEST(PhaseReference, RayleighAtSkyWorksCone)
{
  const double f = PhaseFunction::rayleigh().forwardConeFraction(0.09);
  EXPECT_NEAR(f, 0.011, 5e-4); // DESIGN.md: "about 0.011"
  EXPECT_NEAR(f, 0.010666385250008938, 1e-15);
}

TEST(PhaseReference, HenyeyGreensteinAtSkyWorksCone)
{
  const double f085 = PhaseFunction::henyeyGreenstein(0.85).forwardConeFraction(0.09);
  EXPECT_NEAR(f085, 1.0 / 3.0, 0.01); // DESIGN.md: "about a third"
  EXPECT_NEAR(f085, 0.33408831651634215, 1e-15);
  EXPECT_NEAR(PhaseFunction::henyeyGreenstein(0.99).forwardConeFraction(0.09),
    0.94547610549713842, 1e-15);
  // HG 0.99 at 1e-8 sr: 1.5835542573352164e-5 (p(0) gamma / 4 pi would be 1.58359e-5).
  EXPECT_NEAR(PhaseFunction::henyeyGreenstein(0.99).forwardConeFraction(1e-8),
    1.5835542573352164e-5, 1e-13 * 1.6e-5);
}

TEST(PhaseReference, CornetteShanksAndDropletsAtSkyWorksCone)
{
  EXPECT_NEAR(PhaseFunction::cornetteShanks(0.85).forwardConeFraction(0.09),
    0.36599225988248665, 1e-15);
  const double droplets = PhaseFunction::cloudDroplets().forwardConeFraction(0.09);
  EXPECT_NEAR(droplets, 0.26550939694910163, 1e-15);
  EXPECT_GT(droplets, 0.2); // a sizeable fraction, unlike Rayleigh's 0.011
}

TEST(PhaseReference, ConeFractionKeepsPrecisionAtExtremeG)
{
  // Reference values from the exact binary values of g and gamma (60 digits): the closed forms
  // must not lose digits to 1 - g^2, 1/g^3 or 1 - cos cancellation.
  struct Case
  {
    PhaseFunction phase;
    double gammaSr;
    double expected;
  };
  const Case cases[] = {
    { PhaseFunction::henyeyGreenstein(0.999999), 1e-8, 0.98227872728011023 },
    { PhaseFunction::henyeyGreenstein(0.999999), 0.09, 0.99999459181508876 },
    { PhaseFunction::henyeyGreenstein(-0.999999), 12.5, 6.3799838729707182e-06 },
    { PhaseFunction::henyeyGreenstein(-0.999999), 1e-8, 1.9894387793315389e-16 },
    { PhaseFunction::henyeyGreenstein(1e-8), 0.09, 0.0071619726524556511 },
    { PhaseFunction::cornetteShanks(0.999999), 1e-8, 0.98227938210548149 },
    { PhaseFunction::cornetteShanks(0.999999), 12.5, 0.99999999868132905 },
    { PhaseFunction::cornetteShanks(-0.999999), 6.0, 1.2198303742247337e-07 },
    { PhaseFunction::cornetteShanks(1e-8), 0.09, 0.010666385567714201 },
    { PhaseFunction::cornetteShanks(1e-8), 12.5, 0.99211928742717947 },
  };
  for (const Case& c : cases)
  {
    EXPECT_NEAR(c.phase.forwardConeFraction(c.gammaSr), c.expected, 1e-14 * c.expected)
      << c.phase.name() << " at " << c.gammaSr;
  }
}

TEST(PhaseReference, HenyeyGreensteinPeaks)
{
  for (double g : { -0.9, -0.5, 0.3, 0.85, 0.95, 0.99 })
  {
    const PhaseFunction p = PhaseFunction::henyeyGreenstein(g);
    const double forward = (1.0 + g) / ((1.0 - g) * (1.0 - g));
    const double backward = (1.0 - g) / ((1.0 + g) * (1.0 + g));
    EXPECT_NEAR(p(1.0), forward, 1e-14 * forward) << g;
    EXPECT_NEAR(p(-1.0), backward, 1e-14 * backward) << g;
  }
  EXPECT_NEAR(PhaseFunction::henyeyGreenstein(0.99)(1.0), 19900.0, 1e-9);
}

// ---- symmetries and special cases ---------------------------------------------------------------

TEST(PhaseSymmetry, RayleighIsSymmetricAndExact)
{
  const PhaseFunction p = PhaseFunction::rayleigh();
  for (int i = 0; i <= 100; ++i)
  {
    const double mu = -1.0 + 0.02 * i;
    EXPECT_EQ(p(mu), p(-mu)) << mu;
    EXPECT_NEAR(p(mu), 0.75 * (1.0 + mu * mu), 1e-15) << mu;
  }
  EXPECT_EQ(p(0.0), 0.75);
  EXPECT_EQ(p(1.0), 1.5);
}

TEST(PhaseSymmetry, HenyeyGreensteinMirrorsWithMinusG)
{
  for (double g : { 0.3, 0.85, 0.99 })
  {
    const PhaseFunction plus = PhaseFunction::henyeyGreenstein(g);
    const PhaseFunction minus = PhaseFunction::henyeyGreenstein(-g);
    for (int i = 0; i <= 50; ++i)
    {
      const double mu = -1.0 + 0.04 * i;
      EXPECT_EQ(plus(mu), minus(-mu)) << g << " " << mu;
    }
  }
}

TEST(PhaseSymmetry, HenyeyGreensteinZeroIsIsotropic)
{
  const PhaseFunction hg = PhaseFunction::henyeyGreenstein(0.0);
  const PhaseFunction iso = PhaseFunction::isotropic();
  for (int i = 0; i <= 20; ++i)
  {
    const double mu = -1.0 + 0.1 * i;
    EXPECT_EQ(hg(mu), 1.0);
    EXPECT_EQ(iso(mu), 1.0);
  }
  for (double gamma : { 1e-8, 0.09, 1.0, 2.0 * PI, 12.0 })
  {
    EXPECT_EQ(hg.forwardConeFraction(gamma), iso.forwardConeFraction(gamma));
    EXPECT_NEAR(iso.forwardConeFraction(gamma), gamma / (4.0 * PI), 1e-16);
  }
}

TEST(PhaseSymmetry, CornetteShanksZeroIsRayleigh)
{
  const PhaseFunction cs = PhaseFunction::cornetteShanks(0.0);
  const PhaseFunction rayleigh = PhaseFunction::rayleigh();
  for (int i = 0; i <= 20; ++i)
  {
    const double mu = -1.0 + 0.1 * i;
    EXPECT_NEAR(cs(mu), rayleigh(mu), 1e-15);
  }
  for (double gamma : { 1e-8, 0.09, 1.0, 2.0 * PI, 12.0 })
  {
    EXPECT_NEAR(cs.forwardConeFraction(gamma), rayleigh.forwardConeFraction(gamma),
      1e-15 * std::max(1e-8, gamma));
  }
}

TEST(PhaseSymmetry, TwoLobeIsLinearInItsLobes)
{
  const PhaseFunction a = PhaseFunction::henyeyGreenstein(0.9);
  const PhaseFunction b = PhaseFunction::henyeyGreenstein(-0.4);
  const PhaseFunction mix = PhaseFunction::twoLobe(0.9, -0.4, 0.7);
  for (int i = 0; i <= 20; ++i)
  {
    const double mu = -1.0 + 0.1 * i;
    EXPECT_NEAR(mix(mu), 0.7 * a(mu) + 0.3 * b(mu), 1e-13 * mix(mu));
    EXPECT_EQ(PhaseFunction::twoLobe(0.9, -0.4, 1.0)(mu), a(mu));
    EXPECT_EQ(PhaseFunction::twoLobe(0.9, -0.4, 0.0)(mu), b(mu));
  }
  for (double gamma : { 1e-6, 0.09, 3.0 })
  {
    EXPECT_NEAR(mix.forwardConeFraction(gamma),
      0.7 * a.forwardConeFraction(gamma) + 0.3 * b.forwardConeFraction(gamma), 1e-15);
  }
}

TEST(PhaseFactory, Accessors)
{
  const PhaseFunction iso = PhaseFunction::isotropic();
  EXPECT_EQ(iso.kind(), PhaseKind::Isotropic);
  EXPECT_EQ(PhaseFunction::rayleigh().kind(), PhaseKind::Rayleigh);
  const PhaseFunction hg = PhaseFunction::henyeyGreenstein(0.85);
  EXPECT_EQ(hg.kind(), PhaseKind::HenyeyGreenstein);
  EXPECT_EQ(hg.g(), 0.85);
  const PhaseFunction cs = PhaseFunction::cornetteShanks(-0.3);
  EXPECT_EQ(cs.kind(), PhaseKind::CornetteShanks);
  EXPECT_EQ(cs.g(), -0.3);
  const PhaseFunction two = PhaseFunction::twoLobe(0.9, -0.2, 0.75);
  EXPECT_EQ(two.kind(), PhaseKind::TwoLobeHG);
  EXPECT_EQ(two.g(), 0.9);
  EXPECT_EQ(two.g2(), -0.2);
  EXPECT_EQ(two.weight(), 0.75);
  const PhaseFunction droplets = PhaseFunction::cloudDroplets();
  EXPECT_EQ(droplets.kind(), PhaseKind::TwoLobeHG);
  EXPECT_EQ(droplets.g(), 0.824);
  EXPECT_EQ(droplets.g2(), -0.55);
  EXPECT_EQ(droplets.weight(), 0.9724);
  // Near the ends of the open range.
  EXPECT_NO_THROW(PhaseFunction::henyeyGreenstein(std::nextafter(1.0, 0.0)));
  EXPECT_NO_THROW(PhaseFunction::cornetteShanks(std::nextafter(-1.0, 0.0)));
}

TEST(PhaseFactory, RejectsInvalidArguments)
{
  for (double g : { 1.0, -1.0, 1.5, -2.0, NaN, INF, -INF })
  {
    EXPECT_THROW(PhaseFunction::henyeyGreenstein(g), std::invalid_argument) << g;
    EXPECT_THROW(PhaseFunction::cornetteShanks(g), std::invalid_argument) << g;
    EXPECT_THROW(PhaseFunction::twoLobe(g, 0.0, 0.5), std::invalid_argument) << g;
    EXPECT_THROW(PhaseFunction::twoLobe(0.0, g, 0.5), std::invalid_argument) << g;
  }
  for (double w : { -0.01, 1.01, NaN, INF, -INF })
  {
    EXPECT_THROW(PhaseFunction::twoLobe(0.5, 0.0, w), std::invalid_argument) << w;
  }
  try
  {
    PhaseFunction::henyeyGreenstein(NaN);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()),
      "PhaseFunction::henyeyGreenstein: g must be in (-1, 1), got nan");
  }
}

TEST(PhaseFactory, ConeFractionRejectsSolidAngleOutsideSphere)
{
  const PhaseFunction p = PhaseFunction::henyeyGreenstein(0.5);
  for (double gamma : { NaN, -1.0, -1e-300, std::nextafter(4.0 * PI, INF), 13.0, INF, -INF })
  {
    EXPECT_THROW(p.forwardConeFraction(gamma), std::invalid_argument) << gamma;
  }
}

// ---- parse and name -----------------------------------------------------------------------------

TEST(PhaseParse, AcceptsEveryForm)
{
  EXPECT_EQ(PhaseFunction::parse("isotropic").kind(), PhaseKind::Isotropic);
  EXPECT_EQ(PhaseFunction::parse("rayleigh").kind(), PhaseKind::Rayleigh);
  const PhaseFunction hg = PhaseFunction::parse("hg:0.85");
  EXPECT_EQ(hg.kind(), PhaseKind::HenyeyGreenstein);
  EXPECT_EQ(hg.g(), 0.85);
  EXPECT_EQ(PhaseFunction::parse("hg:-0.5").g(), -0.5);
  EXPECT_EQ(PhaseFunction::parse("hg:1e-3").g(), 1e-3);
  const PhaseFunction cs = PhaseFunction::parse("cs:0.7");
  EXPECT_EQ(cs.kind(), PhaseKind::CornetteShanks);
  EXPECT_EQ(cs.g(), 0.7);
  const PhaseFunction two = PhaseFunction::parse("twolobe:0.9:-0.3:0.8");
  EXPECT_EQ(two.kind(), PhaseKind::TwoLobeHG);
  EXPECT_EQ(two.g(), 0.9);
  EXPECT_EQ(two.g2(), -0.3);
  EXPECT_EQ(two.weight(), 0.8);
  EXPECT_EQ(PhaseFunction::parse("twolobe:0.9:-0.3:0").weight(), 0.0);
  EXPECT_EQ(PhaseFunction::parse("twolobe:0.9:-0.3:1").weight(), 1.0);
  const PhaseFunction droplets = PhaseFunction::parse("twolobe");
  const PhaseFunction expected = PhaseFunction::cloudDroplets();
  EXPECT_EQ(droplets.kind(), expected.kind());
  EXPECT_EQ(droplets.g(), expected.g());
  EXPECT_EQ(droplets.g2(), expected.g2());
  EXPECT_EQ(droplets.weight(), expected.weight());
}

TEST(PhaseParse, NamesAreShortest)
{
  EXPECT_EQ(PhaseFunction::isotropic().name(), "isotropic");
  EXPECT_EQ(PhaseFunction::rayleigh().name(), "rayleigh");
  EXPECT_EQ(PhaseFunction::henyeyGreenstein(0.85).name(), "hg:0.85");
  EXPECT_EQ(PhaseFunction::cornetteShanks(-0.5).name(), "cs:-0.5");
  EXPECT_EQ(PhaseFunction::twoLobe(0.9, -0.3, 1.0).name(), "twolobe:0.9:-0.3:1");
  EXPECT_EQ(PhaseFunction::cloudDroplets().name(), "twolobe:0.824:-0.55:0.9724");
}

TEST(PhaseParse, RoundTripsAtFullPrecision)
{
  const double awkward[] = { 0.1 + 0.2, 1.0 / 3.0, -2.0 / 3.0, std::nextafter(1.0, 0.0),
    std::nextafter(-1.0, 0.0), 1e-300, -0.0, std::numeric_limits<double>::denorm_min(),
    0.8500000000000001 };
  for (double g : awkward)
  {
    for (const PhaseFunction& p : { PhaseFunction::henyeyGreenstein(g),
           PhaseFunction::cornetteShanks(g), PhaseFunction::twoLobe(g, -g, 1.0 / 3.0),
           PhaseFunction::twoLobe(0.5, g, std::abs(g)) })
    {
      const PhaseFunction q = PhaseFunction::parse(p.name());
      EXPECT_EQ(q.kind(), p.kind()) << p.name();
      EXPECT_EQ(q.g(), p.g()) << p.name();
      EXPECT_EQ(std::signbit(q.g()), std::signbit(p.g())) << p.name();
      EXPECT_EQ(q.g2(), p.g2()) << p.name();
      EXPECT_EQ(q.weight(), p.weight()) << p.name();
    }
  }
}

TEST(PhaseParse, RejectsEverythingElse)
{
  const char* invalid[] = { "", "iso", "isotropic ", " isotropic", "Isotropic", "RAYLEIGH",
    "isotropic:", "rayleigh:0", "hg", "hg:", "hg:1", "hg:-1", "hg:1.0", "hg:2", "hg:nan",
    "hg:NaN", "hg:inf", "hg:-inf", "hg:0.5x", "hg:0.5 ", "hg: 0.5", "hg:0.5:0.3", "hg::0.5",
    "hg:0x1p-1", "hg:1e999", "HG:0.5", "hg0.5", "cs", "cs:", "cs:1", "cs:-1.5", "cs:nan",
    "cs:0.5x", "twolobe:", "twolobe:0.8", "twolobe:0.8:-0.5", "twolobe:0.8:-0.5:",
    "twolobe:0.8:-0.5:1.5", "twolobe:0.8:-0.5:-0.1", "twolobe:0.8:-0.5:nan",
    "twolobe:1:-0.5:0.5", "twolobe:0.8:-1:0.5", "twolobe:0.8:-0.5:0.9:1", "twolobe:0.8::0.9",
    "twolobe:0.8:-0.5:0.9x", "twolobes", "twolobe ", "mie", "hg:0.5\n" };
  for (const char* text : invalid)
  {
    try
    {
      PhaseFunction::parse(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    }
    catch (const InputError& e)
    {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("error: phase function '", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_NE(message.find("expected isotropic, rayleigh, hg:G, cs:G, twolobe or "
                             "twolobe:G1:G2:W"),
        std::string::npos)
        << message;
    }
  }
}

TEST(PhaseParse, ErrorMessageNamesTheInputAndTheForms)
{
  try
  {
    PhaseFunction::parse("hg:1");
    FAIL() << "no exception";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(std::string(e.what()),
      "error: phase function 'hg:1': expected isotropic, rayleigh, hg:G, cs:G, twolobe or "
      "twolobe:G1:G2:W with G in (-1, 1) and W in [0, 1]");
  }
}

// ---- sampling ------------------------------------------------------------------------------------

// Sampled cos(theta) against the density p(mu) / 2: 60 bins graded toward both ends (edges
// sin(pi/2 sin(pi/2 x)) for x uniform: the end bins are 1e-6 wide, so HG 0.99's forward peak,
// 1e-4 wide, is resolved), 200000 draws per case. Each bin's count is Poisson-like: within 5 of
// its standard deviations (+3 for the smallest bins), and chi^2 over bins expecting >= 10 within
// dof + 6 sqrt(2 dof).
TEST(PhaseSample, SampledCosineMatchesThePdfForEveryKind)
{
  constexpr int BINS = 60;
  constexpr int DRAWS = 200000;
  std::array<double, BINS + 1> edges{};
  for (int i = 0; i <= BINS; ++i)
  {
    const double x = -1.0 + 2.0 * i / BINS;
    edges[static_cast<std::size_t>(i)] = std::sin(0.5 * PI * std::sin(0.5 * PI * x));
  }
  edges[0] = -1.0;
  edges[BINS] = 1.0;
  std::uint64_t seed = 1;
  for (const PhaseCase& c : allCases())
  {
    cloudlayer::Random rng(seed++);
    std::array<int, BINS> counts{};
    double sumMu = 0.0;
    for (int i = 0; i < DRAWS; ++i)
    {
      const double mu = c.phase.sampleCosTheta(rng);
      ASSERT_TRUE(mu >= -1.0 && mu <= 1.0) << c.label;
      sumMu += mu;
      const auto bin = std::upper_bound(edges.begin(), edges.end(), mu) - edges.begin() - 1;
      ++counts[static_cast<std::size_t>(std::clamp<long>(bin, 0, BINS - 1))];
    }
    double chi2 = 0.0;
    int dof = 0;
    for (int b = 0; b < BINS; ++b)
    {
      const auto k = static_cast<std::size_t>(b);
      const double expected =
        DRAWS * 0.5 * integrate([&](double mu) { return c.phase(mu); }, edges[k], edges[k + 1]);
      const double observed = counts[k];
      EXPECT_LE(std::abs(observed - expected), 5.0 * std::sqrt(expected) + 3.0)
        << c.label << " bin " << b << " [" << edges[k] << ", " << edges[k + 1] << "]";
      if (expected >= 10.0)
      {
        chi2 += (observed - expected) * (observed - expected) / expected;
        ++dof;
      }
    }
    EXPECT_LE(chi2, dof + 6.0 * std::sqrt(2.0 * dof)) << c.label << " dof " << dof;
    // The mean cosine: within 5 standard errors (the variance of mu is at most 1).
    EXPECT_NEAR(sumMu / DRAWS, c.meanCosine, 5.0 / std::sqrt(double(DRAWS))) << c.label;
  }
}

TEST(PhaseSample, SampledDirectionsHaveTheCosineAndAUniformAzimuth)
{
  // Around a few axes (z, -z: the frame's two branches; a skew one): unit length, the mean
  // cosine to the axis, and no preferred azimuth (the mean of the perpendicular part is 0).
  const PhaseFunction p = PhaseFunction::henyeyGreenstein(0.6);
  const glm::dvec3 axes[] = { { 0.0, 0.0, 1.0 }, { 0.0, 0.0, -1.0 },
    glm::normalize(glm::dvec3(0.3, -0.8, 0.2)) };
  cloudlayer::Random rng(99);
  constexpr int DRAWS = 100000;
  for (const glm::dvec3& axis : axes)
  {
    double sumMu = 0.0;
    glm::dvec3 sumPerp(0.0);
    for (int i = 0; i < DRAWS; ++i)
    {
      const glm::dvec3 d = p.sample(axis, rng);
      ASSERT_NEAR(glm::length(d), 1.0, 1e-12);
      const double mu = glm::dot(d, axis);
      sumMu += mu;
      sumPerp += d - mu * axis;
    }
    EXPECT_NEAR(sumMu / DRAWS, 0.6, 5.0 / std::sqrt(double(DRAWS)));
    EXPECT_LT(glm::length(sumPerp / double(DRAWS)), 5.0 / std::sqrt(double(DRAWS)));
  }
}

} // namespace
