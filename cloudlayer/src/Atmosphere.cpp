#include "cloudlayer/Atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <limits>
#include <string>

#include <glm/exponential.hpp>
#include <glm/common.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Parallel.h"

namespace cloudlayer
{

namespace
{
constexpr double DEG = std::numbers::pi / 180.0;

// Rayleigh optical depth of the whole atmosphere at sea-level pressure 1013.25 hPa, Hansen &
// Travis (1974, Space Sci. Rev. 16, eq. 2.29, as remembered; lambda in micrometres):
//   tau_R = 0.008569 lambda^-4 (1 + 0.0113 lambda^-2 + 0.00013 lambda^-4)
// giving 0.0411, 0.0973 and 0.2428 at 680, 550 and 440 nm. A check from first principles
// (n - 1 = 2.78e-4 at 550 nm and 15 C, N = 2.547e25 m^-3, King factor 1.048, column
// 2.15e29 molecules m^-2) gives 0.097 at 550 nm. The sea-level coefficient is tau_R / H_R with
// H_R = 8 km, so the column is right; it is 6 % above the true sea-level value (1.15e-5 per m at
// 550 nm) because the real density falls off with an equivalent scale height of 8.4 km.
// For comparison, Bruneton & Neyret (2008) use 5.8, 13.5, 33.1 (x 1e-6 per m) at the same
// wavelengths, 11 % above these.
double rayleighOpticalDepth(double wavelengthNm)
{
  const double um = wavelengthNm / 1000.0;
  const double inv2 = 1.0 / (um * um);
  const double inv4 = inv2 * inv2;
  return 0.008569 * inv4 * (1.0 + 0.0113 * inv2 + 0.00013 * inv4);
}

// Aerosol: optical depth 0.1 at 550 nm (a clear continental day; about 40 km visibility at sea
// level with the Rayleigh term), Angstrom exponent 1.3 (Angstrom's 1929 typical value),
// single-scattering albedo 0.9 (as in Bruneton & Neyret 2008, who use scattering / 0.9 for
// extinction). Bruneton & Neyret's own Mie coefficient (2.1e-5 per m, H 1.2 km) is an aerosol
// optical depth of 0.028: a very clean day.
constexpr double AEROSOL_OPTICAL_DEPTH_550 = 0.1;
constexpr double ANGSTROM_EXPONENT = 1.3;
constexpr double AEROSOL_SINGLE_SCATTERING_ALBEDO = 0.9;

// Ozone: a column of 300 Dobson units (2.6867e20 molecules m^-2 each; a mid-latitude mean) in a
// tent from 10 to 40 km. Absorption cross sections in the Chappuis band at 680, 550 and 440 nm,
// about 1.2e-25, 3.5e-25 and 1.6e-26 m^2 (values of the order of Serdyuchenko et al. 2014 at
// 293 K, stated from memory: uncertain by perhaps 15 %). They give ozone optical depths of 0.010,
// 0.028 and 0.0013: what makes the zenith sky at twilight blue rather than grey.
constexpr double OZONE_COLUMN_DU = 300.0;
constexpr double DOBSON_UNIT_PER_M2 = 2.6867e20;
constexpr std::array<double, 3> OZONE_CROSS_SECTION_M2{ 1.2e-25, 3.5e-25, 1.6e-26 };

// Column densities along a ray: integral of the Rayleigh, Mie and ozone density profiles
// (each 1 at its reference height), in metres.
using Columns = glm::dvec3;

struct Profiles
{
  double earthRadius;
  double invRayleighH;
  double invMieH;
  double ozonePeak;
  double invOzoneHalfWidth;

  Columns densities(double altitudeM) const
  {
    const double h = std::max(altitudeM, 0.0);
    return { std::exp(-h * invRayleighH),
      std::exp(-h * invMieH),
      std::max(0.0, 1.0 - std::abs(h - ozonePeak) * invOzoneHalfWidth) };
  }
};

Profiles profilesOf(const AtmosphereParameters& p)
{
  return { p.earthRadiusM,
    1.0 / p.rayleighScaleHeightM,
    1.0 / p.mieScaleHeightM,
    p.ozonePeakAltitudeM,
    1.0 / p.ozoneHalfWidthM };
}

// Altitude at distance t along a ray from radius r with zenith cosine mu.
inline double altitudeAlong(double r, double mu, double t, double earthRadius)
{
  return std::sqrt(std::max(r * r + t * t + 2.0 * r * t * mu, 0.0)) - earthRadius;
}

// Simpson's rule for the columns over t in [t0, t1], after the substitution
// t = t0 + L u^2 (samples crowd at t0) or t = t1 - L (1 - u)^2 (crowd at t1), u in [0, 1]:
// the air is densest at one end of each segment.
Columns integrateSegment(const Profiles& prof,
  double r,
  double mu,
  double t0,
  double t1,
  int steps,
  bool denseAtStart)
{
  const double length = t1 - t0;
  if (!(length > 0.0))
    return Columns(0.0);
  const int n = std::max(2, steps + (steps & 1));
  const double du = 1.0 / n;
  Columns sum(0.0);
  for (int i = 0; i <= n; ++i)
  {
    const double u = i * du;
    double t;
    double dtdu;
    if (denseAtStart)
    {
      t = t0 + length * u * u;
      dtdu = 2.0 * length * u;
    }
    else
    {
      const double v = 1.0 - u;
      t = t1 - length * v * v;
      dtdu = 2.0 * length * v;
    }
    const double w = (i == 0 || i == n) ? 1.0 : ((i & 1) ? 4.0 : 2.0);
    sum += (w * dtdu) * prof.densities(altitudeAlong(r, mu, t, prof.earthRadius));
  }
  return sum * (du / 3.0);
}

void require(bool ok, const std::string& what)
{
  if (!ok)
    throw InputError("Atmosphere: " + what);
}

bool finiteNonNegative(const glm::dvec3& v)
{
  for (int c = 0; c < 3; ++c)
    if (!(v[c] >= 0.0 && std::isfinite(v[c])))
      return false;
  return true;
}

// cos and sin of a small angle x (|x| <= 0.09 rad): Taylor series, error below 1e-11.
inline void smallCosSin(double x, double& c, double& s)
{
  const double x2 = x * x;
  c = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
  s = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
}

constexpr int DISC_STRIPS = 12;
// Simpson steps per segment for the table nodes: 64 against 160 moves the table's worst error
// against 256-step integration from 1.05e-3 to 1.25e-3 (it is the interpolation's) and builds in
// 0.2 s instead of 0.55.
constexpr int TABLE_STEPS = 64;
// The table interpolates log(column + offset): columns near the horizon change exponentially
// with the tangent altitude, so their logarithm is close to linear between nodes. The offset
// (metres) keeps the log finite where a column is 0 (ozone above 40 km).
constexpr double TABLE_LOG_OFFSET_M = 1e-3;

// Gauss-Chebyshev nodes of the second kind: y_k = cos(k pi / (n + 1)), weights sin^2, the
// weights normalised to sum 1.
template<std::size_t N>
struct DiscNodes
{
  std::array<double, N> y{};
  std::array<double, N> w{};

  DiscNodes()
  {
    double total = 0.0;
    for (std::size_t k = 0; k < N; ++k)
    {
      const double a = static_cast<double>(k + 1) * std::numbers::pi / static_cast<double>(N + 1);
      y[k] = std::cos(a);
      w[k] = std::sin(a) * std::sin(a);
      total += w[k];
    }
    for (double& weight : w)
      weight /= total;
  }
};

// Where the whole disc is more than this many disc radii above the horizon, the transmittance
// is smooth across it and 3 strips (exact for polynomials of degree 5) agree with 12 to about
// 1e-9 relative (measured in the tests through monotonicity at 0.01-degree steps): 4 times
// cheaper, for the many clouds that are not at the shadow's edge.
constexpr double FEW_STRIPS_MARGIN_RADII = 4.0;

template<std::size_t N>
glm::dvec3 discMean(const Atmosphere& atmosphere,
  const DiscNodes<N>& nodes,
  double altitudeM,
  double mu,
  double sinZ,
  double alpha)
{
  glm::dvec3 sum(0.0);
  for (std::size_t k = 0; k < N; ++k)
  {
    double c;
    double s;
    smallCosSin(nodes.y[k] * alpha, c, s);
    // Zenith angle z - y alpha: higher on the sky for y > 0.
    sum += nodes.w[k] * atmosphere.transmittanceToTop(altitudeM, mu * c + sinZ * s);
  }
  return sum;
}
} // namespace

AtmosphereParameters AtmosphereParameters::earth()
{
  AtmosphereParameters p;
  for (int c = 0; c < 3; ++c)
  {
    const double lambda = p.wavelengthNm[c];
    p.rayleighScatteringPerM[c] = rayleighOpticalDepth(lambda) / p.rayleighScaleHeightM;
    const double tauAerosol =
      AEROSOL_OPTICAL_DEPTH_550 * std::pow(lambda / 550.0, -ANGSTROM_EXPONENT);
    p.mieExtinctionPerM[c] = tauAerosol / p.mieScaleHeightM;
    p.mieScatteringPerM[c] = AEROSOL_SINGLE_SCATTERING_ALBEDO * p.mieExtinctionPerM[c];
    // The tent's column is peak density times its half width.
    const double peakDensity = OZONE_COLUMN_DU * DOBSON_UNIT_PER_M2 / p.ozoneHalfWidthM;
    p.ozoneAbsorptionPerM[c] = OZONE_CROSS_SECTION_M2[static_cast<std::size_t>(c)] * peakDensity;
  }
  return p;
}

Atmosphere::Atmosphere(const AtmosphereParameters& parameters)
  : mParameters(parameters)
{
  const AtmosphereParameters& p = mParameters;
  require(
    p.earthRadiusM > 0.0 && std::isfinite(p.earthRadiusM), "earthRadiusM must be finite and > 0");
  require(
    p.topAltitudeM > 0.0 && std::isfinite(p.topAltitudeM), "topAltitudeM must be finite and > 0");
  require(p.rayleighScaleHeightM > 0.0 && std::isfinite(p.rayleighScaleHeightM),
    "rayleighScaleHeightM must be finite and > 0");
  require(p.mieScaleHeightM > 0.0 && std::isfinite(p.mieScaleHeightM),
    "mieScaleHeightM must be finite and > 0");
  require(p.ozoneHalfWidthM > 0.0 && std::isfinite(p.ozoneHalfWidthM),
    "ozoneHalfWidthM must be finite and > 0");
  require(std::isfinite(p.ozonePeakAltitudeM), "ozonePeakAltitudeM must be finite");
  require(p.mieG > -1.0 && p.mieG < 1.0, "mieG must be in (-1, 1)");
  require(finiteNonNegative(p.rayleighScatteringPerM) && finiteNonNegative(p.mieScatteringPerM) &&
            finiteNonNegative(p.mieExtinctionPerM) && finiteNonNegative(p.ozoneAbsorptionPerM),
    "coefficients must be finite and >= 0");
  for (int c = 0; c < 3; ++c)
    require(p.mieExtinctionPerM[c] >= p.mieScatteringPerM[c],
      "mieExtinctionPerM must be >= mieScatteringPerM");
  buildTable();
}

const Atmosphere& Atmosphere::earth()
{
  static const Atmosphere instance;
  return instance;
}

double Atmosphere::clampAltitude(double altitudeM) const
{
  if (std::isnan(altitudeM))
    return altitudeM;
  return std::clamp(altitudeM, 0.0, mParameters.topAltitudeM);
}

glm::dvec3 Atmosphere::rayleighScatteringPerM(double altitudeM) const
{
  const double h = clampAltitude(altitudeM);
  return mParameters.rayleighScatteringPerM * std::exp(-h / mParameters.rayleighScaleHeightM);
}

glm::dvec3 Atmosphere::mieScatteringPerM(double altitudeM) const
{
  const double h = clampAltitude(altitudeM);
  return mParameters.mieScatteringPerM * std::exp(-h / mParameters.mieScaleHeightM);
}

Atmosphere::Coefficients Atmosphere::coefficients(double altitudeM) const
{
  const Columns d = profilesOf(mParameters).densities(clampAltitude(altitudeM));
  Coefficients c;
  c.rayleighScattering = mParameters.rayleighScatteringPerM * d.x;
  c.mieScattering = mParameters.mieScatteringPerM * d.y;
  c.extinction = c.rayleighScattering + mParameters.mieExtinctionPerM * d.y +
                 mParameters.ozoneAbsorptionPerM * d.z;
  return c;
}

glm::dvec3 Atmosphere::extinctionPerM(double altitudeM) const
{
  const Columns d = profilesOf(mParameters).densities(clampAltitude(altitudeM));
  return mParameters.rayleighScatteringPerM * d.x + mParameters.mieExtinctionPerM * d.y +
         mParameters.ozoneAbsorptionPerM * d.z;
}

double Atmosphere::horizonCosZenith(double altitudeM) const
{
  const double r = mParameters.earthRadiusM + clampAltitude(altitudeM);
  const double q = mParameters.earthRadiusM / r;
  return -std::sqrt(std::max(0.0, (1.0 - q) * (1.0 + q)));
}

RayExit Atmosphere::rayExit(double altitudeM, double cosZenith) const
{
  const double R = mParameters.earthRadiusM;
  const double r = R + clampAltitude(altitudeM);
  const double mu = std::clamp(cosZenith, -1.0, 1.0);
  RayExit exit;
  exit.hitsGround = mu < horizonCosZenith(altitudeM);
  const double sin2 = std::max(0.0, (1.0 - mu) * (1.0 + mu));
  if (exit.hitsGround)
  {
    // r^2 sin^2 <= R^2 here; the nearer root of |p + t v| = R.
    const double disc = std::max(0.0, (R - r) * (R + r) + r * r * mu * mu);
    exit.distanceM = std::max(0.0, -r * mu - std::sqrt(disc));
  }
  else
  {
    const double rt = topRadius();
    const double disc = std::max(0.0, rt * rt - r * r * sin2);
    exit.distanceM = std::max(0.0, -r * mu + std::sqrt(disc));
  }
  return exit;
}

Atmosphere::OpticalDepths Atmosphere::opticalDepthByConstituent(double altitudeM,
  double cosZenith,
  int stepsPerSegment) const
{
  const Profiles prof = profilesOf(mParameters);
  const double r = mParameters.earthRadiusM + clampAltitude(altitudeM);
  const double mu = std::clamp(cosZenith, -1.0, 1.0);
  const RayExit exit = rayExit(altitudeM, mu);
  Columns columns(0.0);
  if (exit.hitsGround)
  {
    columns = integrateSegment(prof, r, mu, 0.0, exit.distanceM, stepsPerSegment, false);
  }
  else if (mu >= 0.0)
  {
    columns = integrateSegment(prof, r, mu, 0.0, exit.distanceM, stepsPerSegment, true);
  }
  else
  {
    // Down to the tangent point (air thickens), then up and out (air thins).
    const double tangent = std::min(-r * mu, exit.distanceM);
    columns = integrateSegment(prof, r, mu, 0.0, tangent, stepsPerSegment, false) +
              integrateSegment(prof, r, mu, tangent, exit.distanceM, stepsPerSegment, true);
  }
  OpticalDepths depths;
  depths.rayleigh = mParameters.rayleighScatteringPerM * columns.x;
  depths.mie = mParameters.mieExtinctionPerM * columns.y;
  depths.ozone = mParameters.ozoneAbsorptionPerM * columns.z;
  return depths;
}

glm::dvec3 Atmosphere::opticalDepth(double altitudeM, double cosZenith, int stepsPerSegment) const
{
  const OpticalDepths d = opticalDepthByConstituent(altitudeM, cosZenith, stepsPerSegment);
  return d.rayleigh + d.mie + d.ozone;
}

glm::dvec3 Atmosphere::transmittanceToTopDirect(double altitudeM, double cosZenith) const
{
  if (rayExit(altitudeM, cosZenith).hitsGround)
    return glm::dvec3(0.0);
  const glm::dvec3 tau = opticalDepth(altitudeM, cosZenith);
  return { std::exp(-tau.x), std::exp(-tau.y), std::exp(-tau.z) };
}

// Table over the rays that reach the top (Bruneton & Neyret's 2017 parameterisation, rebuilt
// from its geometry): with rho = sqrt(r^2 - R^2) (distance to the horizon) and
// H = sqrt(Rt^2 - R^2), x_r = rho / H; with d the distance to the top along the ray, which runs
// from Rt - r (zenith) to rho + H (the horizon), x_mu = (d - dmin) / (dmax - dmin). Nodes crowd
// near the ground and the horizon, where the optical depth changes fastest. The table holds
// column densities (linear in the coefficients), their logarithms interpolated bilinearly.
void Atmosphere::buildTable()
{
  const Profiles prof = profilesOf(mParameters);
  const double R = mParameters.earthRadiusM;
  const double rt = topRadius();
  const double bigH = std::sqrt(rt * rt - R * R);
  mOpticalDepthTable.assign(
    static_cast<std::size_t>(TABLE_ALTITUDES * TABLE_DIRECTIONS), glm::dvec3(0.0));
  parallelFor(static_cast<std::size_t>(TABLE_ALTITUDES * TABLE_DIRECTIONS),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const int i = static_cast<int>(k) / TABLE_DIRECTIONS;
        const int j = static_cast<int>(k) % TABLE_DIRECTIONS;
        const double rho = bigH * i / (TABLE_ALTITUDES - 1);
        const double r = std::sqrt(rho * rho + R * R);
        const double dMin = rt - r;
        const double dMax = rho + bigH;
        const double d = dMin + (dMax - dMin) * j / (TABLE_DIRECTIONS - 1);
        const double mu =
          d <= 0.0 ? 1.0 : std::clamp((rt * rt - r * r - d * d) / (2.0 * r * d), -1.0, 1.0);
        Columns columns;
        if (mu >= 0.0)
        {
          columns = integrateSegment(prof, r, mu, 0.0, d, TABLE_STEPS, true);
        }
        else
        {
          const double tangent = std::min(-r * mu, d);
          columns = integrateSegment(prof, r, mu, 0.0, tangent, TABLE_STEPS, false) +
                    integrateSegment(prof, r, mu, tangent, d, TABLE_STEPS, true);
        }
        mOpticalDepthTable[k] = glm::log(columns + TABLE_LOG_OFFSET_M);
      }
    });
}

glm::dvec3 Atmosphere::transmittanceToTop(double altitudeM, double cosZenith) const
{
  const double h = clampAltitude(altitudeM);
  const double mu = std::clamp(cosZenith, -1.0, 1.0);
  if (std::isnan(h) || std::isnan(mu))
    return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
  if (mu < horizonCosZenith(h))
    return glm::dvec3(0.0);
  const double R = mParameters.earthRadiusM;
  const double rt = topRadius();
  const double r = R + h;
  const double bigH = std::sqrt(rt * rt - R * R);
  const double rho = std::sqrt(std::max(0.0, r * r - R * R));
  const double dMin = rt - r;
  const double dMax = rho + bigH;
  const double d = -r * mu + std::sqrt(std::max(0.0, rt * rt - r * r * (1.0 - mu) * (1.0 + mu)));
  const double xr = std::clamp(rho / bigH, 0.0, 1.0) * (TABLE_ALTITUDES - 1);
  const double xm =
    (dMax > dMin ? std::clamp((d - dMin) / (dMax - dMin), 0.0, 1.0) : 0.0) * (TABLE_DIRECTIONS - 1);
  const int i0 = std::min(static_cast<int>(xr), TABLE_ALTITUDES - 2);
  const int j0 = std::min(static_cast<int>(xm), TABLE_DIRECTIONS - 2);
  const double fr = xr - i0;
  const double fm = xm - j0;
  const auto at = [&](int i, int j)
  { return mOpticalDepthTable[static_cast<std::size_t>(i * TABLE_DIRECTIONS + j)]; };
  const Columns c =
    glm::max(glm::exp((1.0 - fr) * ((1.0 - fm) * at(i0, j0) + fm * at(i0, j0 + 1)) +
                      fr * ((1.0 - fm) * at(i0 + 1, j0) + fm * at(i0 + 1, j0 + 1))) -
               TABLE_LOG_OFFSET_M,
      0.0);
  const glm::dvec3 tau = mParameters.rayleighScatteringPerM * c.x +
                         mParameters.mieExtinctionPerM * c.y +
                         mParameters.ozoneAbsorptionPerM * c.z;
  return { std::exp(-tau.x), std::exp(-tau.y), std::exp(-tau.z) };
}

glm::dvec3 Atmosphere::discTransmittance(double altitudeM,
  double cosZenith,
  double discRadiusDeg) const
{
  const double mu = std::clamp(cosZenith, -1.0, 1.0);
  const double sinZ = std::sqrt(std::max(0.0, (1.0 - mu) * (1.0 + mu)));
  const double alpha = std::clamp(discRadiusDeg, 0.0, 5.0) * DEG;
  // Gauss-Chebyshev of the second kind: integral of f(y) sqrt(1 - y^2) over [-1, 1], i.e. the
  // disc's area cut into horizontal strips at height y (in disc radii above its centre).
  static const DiscNodes<DISC_STRIPS> fine;
  static const DiscNodes<3> coarse;
  double c;
  double s;
  smallCosSin((1.0 + FEW_STRIPS_MARGIN_RADII) * alpha, c, s);
  // Cosine of the zenith angle (1 + margin) radii below the centre, against the horizon's.
  const double lowest = mu * c - sinZ * s;
  if (lowest > horizonCosZenith(altitudeM))
    return discMean(*this, coarse, altitudeM, mu, sinZ, alpha);
  return discMean(*this, fine, altitudeM, mu, sinZ, alpha);
}

} // namespace cloudlayer
