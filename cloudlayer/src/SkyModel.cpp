#include "cloudlayer/SkyModel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Parallel.h"
#include "cloudlayer/PhaseFunction.h"

namespace cloudlayer
{

namespace
{
constexpr double PI = std::numbers::pi;
constexpr double FOUR_PI = 4.0 * std::numbers::pi;
constexpr double DEG = PI / 180.0;
// Beyond this much (cosine) above the horizon the sun's disc is treated as a point: the disc
// average differs from the centre only in second order there, and costs 12 table lookups.
constexpr double DISC_BAND = 0.012;
// Offset inside the logarithm of the irradiance table (relative irradiance); far below the
// faintest value the table holds at -20 degrees.
constexpr double TABLE_LOG_OFFSET = 1e-14;

constexpr int FINE_ELEVATION_NODES = 40; // -20 .. 19 degrees, 1 degree apart
constexpr double COARSE_ELEVATION_STEP_DEG = 2.5;

double elevationOfNode(int j)
{
  return j < FINE_ELEVATION_NODES ? SkyModel::TABLE_MIN_SUN_ELEVATION_DEG + j
                                  : SkyModel::TABLE_MIN_SUN_ELEVATION_DEG + FINE_ELEVATION_NODES +
                                      COARSE_ELEVATION_STEP_DEG * (j - FINE_ELEVATION_NODES);
}

double nodeOfElevation(double elevationDeg)
{
  const double x = elevationDeg - SkyModel::TABLE_MIN_SUN_ELEVATION_DEG;
  return x < FINE_ELEVATION_NODES
           ? x
           : FINE_ELEVATION_NODES + (x - FINE_ELEVATION_NODES) / COARSE_ELEVATION_STEP_DEG;
}

glm::dvec3 normalised(const glm::dvec3& v)
{
  const double n = glm::length(v);
  return n > 0.0 ? v / n : glm::dvec3(std::numeric_limits<double>::quiet_NaN());
}

// Gauss-Legendre nodes and weights on [0, 1].
void gaussLegendre01(int n, std::vector<double>& x, std::vector<double>& w)
{
  x.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
  {
    double z = std::cos(PI * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration)
    {
      double p0 = 1.0;
      double p1 = z;
      for (int k = 2; k <= n; ++k)
      {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15)
        break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (1.0 - z);
    w[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - z * z) * dp * dp);
  }
}
} // namespace

SkyModel::SkyModel(const Atmosphere& atmosphere, const Settings& settings)
  : mAtmosphere(atmosphere)
  , mSettings(settings)
{
  if (!(settings.viewSteps >= 4 && settings.viewSteps <= 4096))
    throw InputError("SkyModel: viewSteps must be in [4, 4096]");
  if (!(settings.groundAlbedo >= 0.0 && settings.groundAlbedo <= 1.0))
    throw InputError("SkyModel: groundAlbedo must be in [0, 1]");
  buildTable();
}

const SkyModel& SkyModel::earth()
{
  static const SkyModel instance;
  return instance;
}

glm::dvec3 SkyModel::sunTransmittance(double altitudeM, double sunCosZenith) const
{
  if (sunCosZenith - mAtmosphere.horizonCosZenith(altitudeM) > DISC_BAND)
    return mAtmosphere.transmittanceToTop(altitudeM, sunCosZenith);
  return mAtmosphere.discTransmittance(altitudeM, sunCosZenith);
}

ScatteringAlongRay SkyModel::scatteringAlongRay(double altitudeM,
  const glm::dvec3& viewDir,
  const glm::dvec3& sunDir,
  double maxDistanceM,
  int steps) const
{
  const AtmosphereParameters& p = mAtmosphere.parameters();
  const glm::dvec3 v = normalised(viewDir);
  const glm::dvec3 s = normalised(sunDir);
  const int n = steps > 0 ? steps : mSettings.viewSteps;
  const double h0 = mAtmosphere.clampAltitude(altitudeM);
  const double r0 = p.earthRadiusM + h0;
  const RayExit exit = mAtmosphere.rayExit(h0, v.z);
  ScatteringAlongRay result;
  const double maxD = std::isnan(maxDistanceM) ? maxDistanceM : std::max(maxDistanceM, 0.0);
  const double end = std::min(exit.distanceM, maxD);
  result.lengthM = end;
  result.hitsGround = exit.hitsGround && !(maxD < exit.distanceM);
  if (!(end > 0.0))
    return result;

  const double cosTheta = glm::dot(v, s);
  const double rayleighPhase = PhaseFunction::rayleigh()(cosTheta) / FOUR_PI;
  const double miePhase = PhaseFunction::cornetteShanks(p.mieG)(cosTheta) / FOUR_PI;
  const glm::dvec3 origin(0.0, 0.0, r0);

  // Segments, each with `n` samples: looking up, crowded at the observer (the air is densest
  // there); looking down past the horizon, uniform to the tangent point (the air thickens while
  // the view transmittance falls: crowding at the tangent starved the near part, 17 % low at 16
  // samples) and crowded at the tangent beyond it; looking at the ground, uniform.
  struct Segment
  {
    double t0;
    double t1;
    bool denseAtStart;
    bool uniform = false;
  };
  Segment segments[2];
  int segmentCount = 0;
  const double tangent = -r0 * v.z;
  if (v.z >= 0.0)
    segments[segmentCount++] = { 0.0, end, true };
  else if (exit.hitsGround)
    segments[segmentCount++] = { 0.0, end, true, true };
  else
  {
    segments[segmentCount++] = { 0.0, std::min(tangent, end), false, true };
    if (end > tangent)
      segments[segmentCount++] = { tangent, end, true };
  }
  const int perSegment = std::max(2, n);

  glm::dvec3 transmittance(1.0);
  glm::dvec3 light(0.0);
  for (int k = 0; k < segmentCount; ++k)
  {
    const Segment& seg = segments[k];
    const double length = seg.t1 - seg.t0;
    const auto at = [&](double u)
    {
      if (seg.uniform)
        return seg.t0 + length * u;
      return seg.denseAtStart ? seg.t0 + length * u * u : seg.t1 - length * (1.0 - u) * (1.0 - u);
    };
    for (int i = 0; i < perSegment; ++i)
    {
      const double ta = at(static_cast<double>(i) / perSegment);
      const double tb = at(static_cast<double>(i + 1) / perSegment);
      const double tm = at((i + 0.5) / perSegment);
      const double ds = tb - ta;
      const glm::dvec3 x = origin + tm * v;
      const double r = glm::length(x);
      const double h = r - p.earthRadiusM;
      const double muSun = glm::dot(x, s) / r;
      const Atmosphere::Coefficients coef = mAtmosphere.coefficients(h);
      const glm::dvec3& extinction = coef.extinction;
      const glm::dvec3 scattering =
        coef.rayleighScattering * rayleighPhase + coef.mieScattering * miePhase;
      const glm::dvec3 source = sunTransmittance(h, muSun) * scattering;
      // Exact over the step for constant coefficients (no overshoot for long steps):
      // integral of exp(-sigma t) over [0, ds] = (1 - exp(-sigma ds)) / sigma.
      glm::dvec3 stepT;
      glm::dvec3 weight;
      for (int c = 0; c < 3; ++c)
      {
        const double od = extinction[c] * ds;
        stepT[c] = std::exp(-od);
        weight[c] = od > 1e-9 ? (1.0 - stepT[c]) / extinction[c] : ds;
      }
      light += transmittance * source * weight;
      transmittance *= stepT;
    }
  }
  result.transmittance = transmittance;
  result.inScattered = light;
  return result;
}

glm::dvec3 SkyModel::skyRadiance(const glm::dvec3& viewDir,
  const glm::dvec3& sunDir,
  double observerAltitudeM,
  int steps) const
{
  const ScatteringAlongRay ray = scatteringAlongRay(
    observerAltitudeM, viewDir, sunDir, std::numeric_limits<double>::infinity(), steps);
  glm::dvec3 radiance = ray.inScattered;
  if (ray.hitsGround && mSettings.groundAlbedo > 0.0)
  {
    const AtmosphereParameters& p = mAtmosphere.parameters();
    const glm::dvec3 x =
      glm::dvec3(0.0, 0.0, p.earthRadiusM + mAtmosphere.clampAltitude(observerAltitudeM)) +
      ray.lengthM * normalised(viewDir);
    const double muSun = glm::dot(x, normalised(sunDir)) / glm::length(x);
    if (muSun > 0.0)
      radiance +=
        ray.transmittance * sunTransmittance(0.0, muSun) * (mSettings.groundAlbedo * muSun / PI);
  }
  return radiance;
}

SkyIrradiance SkyModel::skyIrradianceQuadrature(double altitudeM,
  double sunCosZenith,
  int zenithNodes,
  int azimuthNodes,
  int steps) const
{
  std::vector<double> x;
  std::vector<double> w;
  gaussLegendre01(std::max(1, zenithNodes), x, w);
  const int na = std::max(1, azimuthNodes);
  const double muS = std::clamp(sunCosZenith, -1.0, 1.0);
  const glm::dvec3 sun(std::sqrt(std::max(0.0, 1.0 - muS * muS)), 0.0, muS);
  SkyIrradiance e;
  glm::dvec3 fluence(0.0);
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    const double mu = x[i];
    const double sinZ = std::sqrt(std::max(0.0, 1.0 - mu * mu));
    for (int j = 0; j < na; ++j)
    {
      // Half circle, doubled: the sky is symmetric about the sun's vertical plane.
      const double phi = PI * (j + 0.5) / na;
      const double dw = w[i] * 2.0 * PI / na;
      const glm::dvec3 up(sinZ * std::cos(phi), sinZ * std::sin(phi), mu);
      const glm::dvec3 down(up.x, up.y, -mu);
      const glm::dvec3 la = skyRadiance(up, sun, altitudeM, steps);
      const glm::dvec3 lb = skyRadiance(down, sun, altitudeM, steps);
      e.fromAbove += la * (mu * dw);
      e.fromBelow += lb * (mu * dw);
      fluence += (la + lb) * dw;
    }
  }
  e.meanRadiance = fluence / FOUR_PI;
  return e;
}

// Table nodes: altitudes crowd toward the ground (h_i = top (i / (n - 1))^2), sun elevations
// 1 degree apart from -20 to 20, 2.5 degrees from 20 to 90; each value stored as log(value +
// offset), interpolated bilinearly (the irradiance falls by orders of magnitude through twilight).
void SkyModel::buildTable()
{
  mTable.assign(static_cast<std::size_t>(TABLE_ALTITUDES * TABLE_ELEVATIONS), SkyIrradiance{});
  parallelFor(mTable.size(),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const int i = static_cast<int>(k) / TABLE_ELEVATIONS;
        const int j = static_cast<int>(k) % TABLE_ELEVATIONS;
        const double f = static_cast<double>(i) / (TABLE_ALTITUDES - 1);
        const double h = TABLE_MAX_ALTITUDE_M * f * f;
        const double elevation = elevationOfNode(j);
        const SkyIrradiance e = skyIrradianceQuadrature(
          h, std::sin(elevation * DEG), TABLE_ZENITH_NODES, TABLE_AZIMUTH_NODES, TABLE_STEPS);
        mTable[k] = { glm::log(e.fromAbove + TABLE_LOG_OFFSET),
          glm::log(e.fromBelow + TABLE_LOG_OFFSET),
          glm::log(e.meanRadiance + TABLE_LOG_OFFSET) };
      }
    });
}

SkyIrradiance SkyModel::skyIrradiance(double altitudeM, double sunCosZenith) const
{
  if (std::isnan(altitudeM) || std::isnan(sunCosZenith))
  {
    const glm::dvec3 nan(std::numeric_limits<double>::quiet_NaN());
    return { nan, nan, nan };
  }
  const double h = std::clamp(altitudeM, 0.0, TABLE_MAX_ALTITUDE_M);
  const double elevation = std::asin(std::clamp(sunCosZenith, -1.0, 1.0)) / DEG;
  if (elevation < TABLE_MIN_SUN_ELEVATION_DEG)
    return {};
  const double xi = std::sqrt(h / TABLE_MAX_ALTITUDE_M) * (TABLE_ALTITUDES - 1);
  const double xj = std::min(nodeOfElevation(elevation), static_cast<double>(TABLE_ELEVATIONS - 1));
  const int i0 = std::min(static_cast<int>(xi), TABLE_ALTITUDES - 2);
  const int j0 = std::min(static_cast<int>(xj), TABLE_ELEVATIONS - 2);
  const double fi = xi - i0;
  const double fj = xj - j0;
  const auto at = [&](int i, int j) -> const SkyIrradiance&
  { return mTable[static_cast<std::size_t>(i * TABLE_ELEVATIONS + j)]; };
  const double w00 = (1.0 - fi) * (1.0 - fj);
  const double w01 = (1.0 - fi) * fj;
  const double w10 = fi * (1.0 - fj);
  const double w11 = fi * fj;
  const auto blend = [&](glm::dvec3 SkyIrradiance::*member)
  {
    const glm::dvec3 logValue = w00 * (at(i0, j0).*member) + w01 * (at(i0, j0 + 1).*member) +
                                w10 * (at(i0 + 1, j0).*member) + w11 * (at(i0 + 1, j0 + 1).*member);
    return glm::max(glm::exp(logValue) - TABLE_LOG_OFFSET, 0.0);
  };
  return { blend(&SkyIrradiance::fromAbove),
    blend(&SkyIrradiance::fromBelow),
    blend(&SkyIrradiance::meanRadiance) };
}

} // namespace cloudlayer
