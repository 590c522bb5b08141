#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cloudlayer/Atmosphere.h"
#include "cloudlayer/Errors.h"

namespace
{
using cloudlayer::Atmosphere;
using cloudlayer::AtmosphereParameters;

constexpr double DEG = std::numbers::pi / 180.0;

const Atmosphere& earth()
{
  return Atmosphere::earth();
}

// Kasten & Young (1989), Applied Optics 28, 4735: relative optical air mass at sea level.
double kastenYoung(double zenithDeg)
{
  return 1.0 / (std::cos(zenithDeg * DEG) + 0.50572 * std::pow(96.07995 - zenithDeg, -1.6364));
}
} // namespace

// At the zenith the sphere plays no part: the Rayleigh column is H (1 - exp(-top / H)) and the
// ozone tent's is its half width. Tolerance 1e-9 relative: Simpson's rule with 256 steps on
// smooth integrands (Rayleigh 1e-8, Mie 1e-6: its 1.2 km scale against a 100 km path); the
// ozone tent's kinks fall between nodes, 1e-4.
TEST(Atmosphere, ZenithColumnsMatchClosedForms)
{
  const AtmosphereParameters& p = earth().parameters();
  const Atmosphere::OpticalDepths d = earth().opticalDepthByConstituent(0.0, 1.0);
  for (int c = 0; c < 3; ++c)
  {
    const double rayleigh = p.rayleighScatteringPerM[c] * p.rayleighScaleHeightM *
                            (1.0 - std::exp(-p.topAltitudeM / p.rayleighScaleHeightM));
    EXPECT_NEAR(d.rayleigh[c] / rayleigh, 1.0, 1e-8) << c;
    const double mie = p.mieExtinctionPerM[c] * p.mieScaleHeightM *
                       (1.0 - std::exp(-p.topAltitudeM / p.mieScaleHeightM));
    EXPECT_NEAR(d.mie[c] / mie, 1.0, 1e-6) << c;
    EXPECT_NEAR(d.ozone[c] / (p.ozoneAbsorptionPerM[c] * p.ozoneHalfWidthM), 1.0, 1e-4) << c;
  }
}

// Published zenith optical depths of a clear atmosphere at sea level, 550 nm: Rayleigh 0.0973
// (Bucholtz 1995 and Hansen & Travis 1974 agree to 0.5 %; tolerance 0.002 covers both and the
// 100 km top); aerosol the chosen 0.1; ozone about 0.03 for 300 DU (0.025 - 0.035 covers the
// cross sections' uncertainty). Blue is scattered more than red (lambda^-4).
TEST(Atmosphere, ZenithOpticalDepthsAt550nm)
{
  const Atmosphere::OpticalDepths d = earth().opticalDepthByConstituent(0.0, 1.0);
  EXPECT_NEAR(d.rayleigh.y, 0.0973, 0.002);
  EXPECT_NEAR(d.mie.y, 0.1, 1e-6);
  EXPECT_GT(d.ozone.y, 0.025);
  EXPECT_LT(d.ozone.y, 0.035);
  EXPECT_GT(d.rayleigh.z, d.rayleigh.y);
  EXPECT_GT(d.rayleigh.y, d.rayleigh.x);
  // lambda^-4 with Hansen & Travis's small correction: 440 vs 680 nm is (680/440)^4 = 5.70
  // times 1.036; tolerance 2 %.
  EXPECT_NEAR(d.rayleigh.z / d.rayleigh.x, std::pow(680.0 / 440.0, 4.0) * 1.036, 0.02 * 5.9);
}

// Doubling the number of steps (256 -> 512 per segment) changes the Rayleigh and Mie optical
// depths by less than 1e-6 relative (measured: 1.1e-7), and the total, ozone included, by less
// than 1e-4 (measured 3.5e-5: Simpson's rule converges only as h^2 across the ozone tent's
// kinks), over altitudes and directions that include the horizon and grazing rays.
TEST(Atmosphere, IntegrationConverged)
{
  const double heights[] = { 0.0, 500.0, 1000.0, 5000.0, 10000.0, 30000.0, 99000.0 };
  double worst = 0.0;
  double worstScattering = 0.0;
  for (double h : heights)
  {
    const double muH = earth().horizonCosZenith(h);
    const double mus[] = {
      1.0, 0.5, 0.1, 0.01, 0.0, muH + 1e-6, muH + 1e-3, muH - 1e-3, -0.5, -1.0
    };
    for (double mu : mus)
    {
      const Atmosphere::OpticalDepths a = earth().opticalDepthByConstituent(h, mu, 256);
      const Atmosphere::OpticalDepths b = earth().opticalDepthByConstituent(h, mu, 512);
      for (int c = 0; c < 3; ++c)
      {
        const double totalA = a.rayleigh[c] + a.mie[c] + a.ozone[c];
        const double totalB = b.rayleigh[c] + b.mie[c] + b.ozone[c];
        if (totalB > 0.0)
        {
          worst = std::max(worst, std::abs(totalA - totalB) / totalB);
          worstScattering = std::max({ worstScattering,
            std::abs(a.rayleigh[c] - b.rayleigh[c]) / b.rayleigh[c],
            std::abs(a.mie[c] - b.mie[c]) / b.mie[c] });
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worstScattering, 1e-6);
  RecordProperty("worst_relative_change", std::to_string(worst));
}

// Sea-level air mass of the Rayleigh layer against Kasten & Young within 1 % up to 80 degrees
// and 2 % at 85 (measured: -0.64 % at 80, -1.6 % at 85). Kasten-Young fits the ISA *with
// refraction*, which bends rays toward the ground and lengthens low paths (its 90-degree value
// is 38.1 against 35.4 for straight rays here); the model's rays are straight. The issue asked
// for 1 % up to 85 degrees: not met, for that reason (a larger scale height makes it worse).
TEST(Atmosphere, AirMassMatchesKastenYoung)
{
  const double zenith = earth().opticalDepthByConstituent(0.0, 1.0).rayleigh.y;
  for (double z = 0.0; z <= 85.0; z += 2.5)
  {
    const double airMass =
      earth().opticalDepthByConstituent(0.0, std::cos(z * DEG)).rayleigh.y / zenith;
    EXPECT_NEAR(airMass / kastenYoung(z), 1.0, z <= 80.0 ? 0.01 : 0.02) << z;
  }
}

// A cloud at 10 km sees the sun 3 degrees below the sea-level horizon (its horizon dips 3.2
// degrees); from sea level that sun is behind the Earth.
TEST(Atmosphere, HighPointSeesSunBelowSeaLevelHorizon)
{
  const double mu = std::cos(93.0 * DEG);
  const glm::dvec3 high = earth().transmittanceToTop(10000.0, mu);
  const glm::dvec3 highDirect = earth().transmittanceToTopDirect(10000.0, mu);
  const glm::dvec3 low = earth().transmittanceToTop(0.0, mu);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_GT(high[c], 0.0) << c;
    EXPECT_GT(highDirect[c], 0.0) << c;
    EXPECT_EQ(low[c], 0.0) << c;
  }
  EXPECT_GT(earth().discTransmittance(10000.0, mu).x, 0.0);
  EXPECT_EQ(earth().discTransmittance(0.0, mu).x, 0.0);
  // Horizon dip at 10 km: acos(R / (R + h)), about 3.2 degrees.
  const double R = earth().parameters().earthRadiusM;
  const double dip = std::acos(earth().horizonCosZenith(10000.0)) / DEG - 90.0;
  EXPECT_NEAR(dip, std::acos(R / (R + 10000.0)) / DEG, 1e-9);
  EXPECT_NEAR(dip, 3.2, 0.05);
  // Reddened: red survives the long path better than blue.
  EXPECT_GT(high.x, high.z);
}

// Transmittance never increases as the direction moves from the zenith to the nadir, at every
// altitude, for the table, the disc and the direct integration.
TEST(Atmosphere, MonotoneInZenithAngle)
{
  const double heights[] = { 0.0, 300.0, 1000.0, 5000.0, 10000.0, 20000.0, 60000.0 };
  for (double h : heights)
  {
    glm::dvec3 prevTable(1.0);
    glm::dvec3 prevDisc(1.0);
    for (double z = 0.0; z <= 180.0; z += 0.01)
    {
      const double mu = std::cos(z * DEG);
      const glm::dvec3 t = earth().transmittanceToTop(h, mu);
      const glm::dvec3 d = earth().discTransmittance(h, mu);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_LE(t[c], prevTable[c] + 1e-15) << h << " " << z;
        ASSERT_LE(d[c], prevDisc[c] + 1e-15) << h << " " << z;
      }
      prevTable = t;
      prevDisc = d;
    }
    glm::dvec3 prevDirect(1.0);
    for (double z = 0.0; z <= 180.0; z += 0.5)
    {
      const glm::dvec3 t = earth().transmittanceToTopDirect(h, std::cos(z * DEG));
      for (int c = 0; c < 3; ++c)
        ASSERT_LE(t[c], prevDirect[c] + 1e-15) << h << " " << z;
      prevDirect = t;
    }
  }
}

// Finite and in range everywhere, including exactly 90 degrees, below the horizon, the top of the
// atmosphere, above it and below sea level (clamped to 0: the same as sea level).
TEST(Atmosphere, FiniteEverywhere)
{
  const double top = earth().parameters().topAltitudeM;
  const double heights[] = { -5000.0, -1e-9, 0.0, 1e-9, 10.0, 10000.0, top - 1.0, top, top + 1e4 };
  for (double h : heights)
  {
    const double muH = earth().horizonCosZenith(h);
    const double mus[] = { 1.0,
      0.3,
      1e-12,
      0.0,
      -1e-12,
      muH,
      std::nextafter(muH, 1.0),
      std::nextafter(muH, -1.0),
      -0.3,
      -1.0,
      2.0,
      -2.0 };
    for (double mu : mus)
    {
      const glm::dvec3 tau = earth().opticalDepth(h, mu);
      const glm::dvec3 t = earth().transmittanceToTop(h, mu);
      const glm::dvec3 d = earth().discTransmittance(h, mu);
      const glm::dvec3 direct = earth().transmittanceToTopDirect(h, mu);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_TRUE(std::isfinite(tau[c]) && tau[c] >= 0.0) << h << " " << mu;
        EXPECT_TRUE(t[c] >= 0.0 && t[c] <= 1.0) << h << " " << mu;
        EXPECT_TRUE(d[c] >= 0.0 && d[c] <= 1.0) << h << " " << mu;
        EXPECT_TRUE(direct[c] >= 0.0 && direct[c] <= 1.0) << h << " " << mu;
      }
    }
  }
  // Below sea level is clamped to sea level.
  EXPECT_EQ(earth().transmittanceToTop(-5000.0, 0.5), earth().transmittanceToTop(0.0, 0.5));
  // At the top looking up nothing is in the way.
  EXPECT_EQ(earth().opticalDepth(top, 1.0), glm::dvec3(0.0));
  EXPECT_EQ(earth().transmittanceToTop(top, 0.2), glm::dvec3(1.0));
  // Exactly 90 degrees at sea level is the grazing ray: dim but not blocked.
  EXPECT_GT(earth().transmittanceToTop(0.0, 0.0).x, 0.0);
  EXPECT_EQ(earth().transmittanceToTop(0.0, -1e-12).x, 0.0);
  EXPECT_TRUE(std::isnan(earth().transmittanceToTop(std::nan(""), 0.5).x));
}

// The table against direct integration, over altitudes 0-30 km and every direction above the
// horizon: absolute error below 2e-3 and relative error below 0.5 % where the transmittance is
// above 1e-3 (measured 1.25e-3 and 0.31 %, worst near the ozone peak's kink at 25 km; bilinear
// interpolation of log columns on the 128 x 256 grid).
TEST(Atmosphere, TableMatchesDirectIntegration)
{
  double worstAbs = 0.0;
  double worstRel = 0.0;
  for (double h = 0.0; h <= 30000.0; h += 733.0)
  {
    const double muH = earth().horizonCosZenith(h);
    for (int k = 0; k <= 200; ++k)
    {
      // Directions crowd toward the horizon: mu - muH from 1e-6 up to 1 - muH.
      const double f = k / 200.0;
      const double mu = muH + (1.0 - muH) * std::pow(f, 3.0) + 1e-6 * (1.0 - f);
      const glm::dvec3 table = earth().transmittanceToTop(h, mu);
      const glm::dvec3 direct = earth().transmittanceToTopDirect(h, mu);
      for (int c = 0; c < 3; ++c)
      {
        worstAbs = std::max(worstAbs, std::abs(table[c] - direct[c]));
        if (direct[c] > 1e-3)
          worstRel = std::max(worstRel, std::abs(table[c] / direct[c] - 1.0));
      }
    }
  }
  EXPECT_LT(worstAbs, 2e-3);
  EXPECT_LT(worstRel, 5e-3);
  RecordProperty("worst_abs", std::to_string(worstAbs));
  RecordProperty("worst_rel", std::to_string(worstRel));
}

// The Earth's shadow has a soft edge as wide as the sun's disc: the disc transmittance falls
// continuously from its value at the horizon to 0 once the whole disc is below it, with no step
// larger than a strip's share (1/12 of the area at most, weighted by the strip width).
TEST(Atmosphere, SoftShadowEdge)
{
  for (double h : { 0.0, 1000.0, 10000.0 })
  {
    const double horizonZ = std::acos(earth().horizonCosZenith(h)) / DEG;
    const double r = cloudlayer::SUN_ANGULAR_RADIUS_DEG;
    const double above = earth().discTransmittance(h, std::cos((horizonZ - r - 0.01) * DEG)).x;
    const double middle = earth().discTransmittance(h, std::cos(horizonZ * DEG)).x;
    const double below = earth().discTransmittance(h, std::cos((horizonZ + r + 1e-4) * DEG)).x;
    EXPECT_GT(above, middle) << h;
    EXPECT_GT(middle, 0.0) << h;
    EXPECT_EQ(below, 0.0) << h;
    // Half the disc is up when its centre is on the horizon, and it is the dimmer half.
    EXPECT_LT(middle, 0.5 * above) << h;
    double previous = earth().discTransmittance(h, std::cos((horizonZ - r) * DEG)).x;
    double largestStep = 0.0;
    for (double z = horizonZ - r; z <= horizonZ + r; z += 0.001)
    {
      const double t = earth().discTransmittance(h, std::cos(z * DEG)).x;
      largestStep = std::max(largestStep, previous - t);
      previous = t;
    }
    EXPECT_LT(largestStep, 0.2 * above) << h;
  }
}

TEST(Atmosphere, RejectsInvalidParameters)
{
  AtmosphereParameters p = AtmosphereParameters::earth();
  p.earthRadiusM = 0.0;
  EXPECT_THROW(Atmosphere{ p }, cloudlayer::InputError);
  p = AtmosphereParameters::earth();
  p.rayleighScatteringPerM.y = std::nan("");
  EXPECT_THROW(Atmosphere{ p }, cloudlayer::InputError);
  p = AtmosphereParameters::earth();
  p.mieExtinctionPerM = p.mieScatteringPerM * 0.5;
  EXPECT_THROW(Atmosphere{ p }, cloudlayer::InputError);
  p = AtmosphereParameters::earth();
  p.mieG = 1.0;
  EXPECT_THROW(Atmosphere{ p }, cloudlayer::InputError);
}
