#include "cloudlayer/CloudShadowMap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{

/// A particle's stencil reaches 3 s: exp(-4.5) = 1.1 % of its peak column, the rest of its
/// shadow is folded back in by the renormalisation.
constexpr double STENCIL_SIGMAS = 3.0;
/// The entry depth of a cloud in a cell: its mean depth minus this many standard deviations.
constexpr double ENTRY_SIGMAS = 2.0;
/// Floor of a depth standard deviation (metres), so that Phi never divides by zero.
constexpr double MIN_DEPTH_SD_M = 1e-3;

std::string number(double value)
{
  if (std::isnan(value))
  {
    return "nan";
  }
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

double standardNormalCdf(double x)
{
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

struct CellEntry
{
  std::uint32_t cellIndex = 0;
  CloudShadowMap::Entry entry;
};

} // namespace

void validateCloudShadowMapSettings(const CloudShadowMapSettings& settings)
{
  if (!(settings.cellSizeM >= 1.0 && settings.cellSizeM <= 10000.0))
  {
    throw InputError("cloud shadow map: cellSizeM: expected a number in [1, 10000], found " +
                     number(settings.cellSizeM));
  }
  if (settings.maxCells < 1 || settings.maxCells > 100'000'000)
  {
    throw InputError("cloud shadow map: maxCells: expected an integer in [1, 100000000], found " +
                     std::to_string(settings.maxCells));
  }
  if (!(settings.extinctionScale > 0.0 && settings.extinctionScale <= 1.0))
  {
    throw InputError("cloud shadow map: extinctionScale: expected a number in (0, 1], found " +
                     number(settings.extinctionScale));
  }
}

CloudShadowMap::CloudShadowMap(std::span<const Particles> clouds,
  const glm::dvec3& directionToSun,
  const CloudShadowMapSettings& settings)
{
  std::vector<const Particles*> pointers;
  pointers.reserve(clouds.size());
  for (const Particles& particles : clouds)
  {
    pointers.push_back(&particles);
  }
  build(pointers, {}, directionToSun, settings);
}

CloudShadowMap::CloudShadowMap(std::span<const CloudInstance> instances,
  const glm::dvec3& directionToSun,
  const CloudShadowMapSettings& settings)
{
  std::vector<const Particles*> pointers;
  std::vector<CloudRenderTransform> transforms;
  pointers.reserve(instances.size());
  transforms.reserve(instances.size());
  for (const CloudInstance& instance : instances)
  {
    pointers.push_back(&instance.particles);
    transforms.push_back(instance.transform);
  }
  build(pointers, transforms, directionToSun, settings);
}

void CloudShadowMap::build(std::span<const Particles* const> clouds,
  std::span<const CloudRenderTransform> transforms,
  const glm::dvec3& directionToSun,
  const CloudShadowMapSettings& settings)
{
  mSettings = settings;
  mCloudCount = clouds.size();
  validateCloudShadowMapSettings(settings);
  const double length = glm::length(directionToSun);
  if (!std::isfinite(directionToSun.x) || !std::isfinite(directionToSun.y) ||
      !std::isfinite(directionToSun.z) || !(length > 0.0) || !std::isfinite(length))
  {
    throw InputError(
      "cloud shadow map: directionToSun: expected a finite non-zero vector, found (" +
      number(directionToSun.x) + ", " + number(directionToSun.y) + ", " + number(directionToSun.z) +
      ")");
  }
  if (clouds.size() >= std::numeric_limits<std::uint32_t>::max())
  {
    throw InputError("cloud shadow map: clouds: expected fewer than 4294967295, found " +
                     std::to_string(clouds.size()));
  }
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    try
    {
      validateParticles(*clouds[i]);
    }
    catch (const InputError& error)
    {
      std::string message = error.what();
      const std::string prefix = "error: ";
      if (message.rfind(prefix, 0) == 0)
      {
        message.erase(0, prefix.size());
      }
      throw InputError("cloud shadow map: cloud " + std::to_string(i) + ": " + message);
    }
  }
  mFrame = makeLightFrame(-directionToSun / length);
  mTransmittance.assign(clouds.size(), 1.0);

  // Particle centres in the common frame: as they are, or through each cloud's transform.
  std::vector<glm::dmat3> rotations;
  std::vector<glm::dvec3> translations;
  for (const CloudRenderTransform& t : transforms)
  {
    rotations.emplace_back(t.rotation);
    translations.emplace_back(t.translationM);
  }
  const auto centreOf = [&](std::size_t i, std::size_t k) -> glm::dvec3
  {
    const glm::dvec3 c(clouds[i]->centre[k]);
    return rotations.empty() ? c : rotations[i] * c + translations[i];
  };

  // Light-space extent of every particle's 3 s disc (per cloud and in all), and the depth
  // origin.
  const double infinity = std::numeric_limits<double>::infinity();
  struct Extent
  {
    double uMin, uMax, vMin, vMax;
  };
  std::vector<Extent> extents(clouds.size(), Extent{ infinity, -infinity, infinity, -infinity });
  double uMin = infinity;
  double uMax = -infinity;
  double vMin = infinity;
  double vMax = -infinity;
  double depth0 = infinity;
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    const Particles& particles = *clouds[i];
    Extent& e = extents[i];
    for (std::size_t k = 0; k < particles.size(); ++k)
    {
      const glm::dvec3 c = centreOf(i, k);
      const double reach = STENCIL_SIGMAS * SIGMA_PER_RADIUS * double(particles.radiusM[k]);
      const double u = glm::dot(c, mFrame.u);
      const double v = glm::dot(c, mFrame.v);
      e.uMin = std::min(e.uMin, u - reach);
      e.uMax = std::max(e.uMax, u + reach);
      e.vMin = std::min(e.vMin, v - reach);
      e.vMax = std::max(e.vMax, v + reach);
      depth0 = std::min(depth0, glm::dot(c, mFrame.travel));
    }
    uMin = std::min(uMin, e.uMin);
    uMax = std::max(uMax, e.uMax);
    vMin = std::min(vMin, e.vMin);
    vMax = std::max(vMax, e.vMax);
  }
  if (!(uMin <= uMax))
  {
    // No particles at all: an empty map.
    mCellStart.assign(1, 0);
    return;
  }
  const double cellM = settings.cellSizeM;
  const double widthD = std::max(1.0, std::ceil((uMax - uMin) / cellM));
  const double heightD = std::max(1.0, std::ceil((vMax - vMin) / cellM));
  if (widthD * heightD > double(settings.maxCells))
  {
    throw InputError(
      "cloud shadow map: cells: expected at most maxCells = " + std::to_string(settings.maxCells) +
      " (raise cellSizeM), found " + number(widthD) + " x " + number(heightD) + " for cells of " +
      number(cellM) + " m");
  }
  mWidth = int(widthD);
  mHeight = int(heightD);
  mU0 = uMin;
  mV0 = vMin;
  const double cellArea = cellM * cellM;

  // Per cloud: accumulate into a dense scratch grid over the cloud's own cell rectangle, then
  // keep the non-empty cells as entries.
  std::vector<CellEntry> entries;
  std::vector<std::size_t> cloudEntryStart(clouds.size() + 1, 0);
  std::vector<double> sumTau;
  std::vector<double> sumTauD;
  std::vector<double> sumTauD2;
  std::vector<double> weightsX;
  std::vector<double> weightsY;
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    cloudEntryStart[i] = entries.size();
    const Particles& particles = *clouds[i];
    if (particles.empty())
    {
      continue;
    }
    const Extent& extent = extents[i];
    const int x0 = std::clamp(int(std::floor((extent.uMin - mU0) / cellM)), 0, mWidth - 1);
    const int x1 = std::clamp(int(std::floor((extent.uMax - mU0) / cellM)), 0, mWidth - 1);
    const int y0 = std::clamp(int(std::floor((extent.vMin - mV0) / cellM)), 0, mHeight - 1);
    const int y1 = std::clamp(int(std::floor((extent.vMax - mV0) / cellM)), 0, mHeight - 1);
    const int w = x1 - x0 + 1;
    const int h = y1 - y0 + 1;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    sumTau.assign(n, 0.0);
    sumTauD.assign(n, 0.0);
    sumTauD2.assign(n, 0.0);
    for (std::size_t k = 0; k < particles.size(); ++k)
    {
      const double tau = particles.tau[k];
      if (tau <= 0.0)
      {
        continue;
      }
      const glm::dvec3 c = centreOf(i, k);
      const double s = SIGMA_PER_RADIUS * double(particles.radiusM[k]);
      const double reach = STENCIL_SIGMAS * s;
      const double u = glm::dot(c, mFrame.u) - mU0;
      const double v = glm::dot(c, mFrame.v) - mV0;
      const double d = glm::dot(c, mFrame.travel) - depth0;
      // Cells whose centres lie within `reach` on each axis (a square stencil, Gaussian
      // weighted; the corners weigh under exp(-9)).
      int cx0 = std::max(x0, int(std::ceil((u - reach) / cellM - 0.5)));
      int cx1 = std::min(x1, int(std::floor((u + reach) / cellM - 0.5)));
      int cy0 = std::max(y0, int(std::ceil((v - reach) / cellM - 0.5)));
      int cy1 = std::min(y1, int(std::floor((v + reach) / cellM - 0.5)));
      if (cx0 > cx1)
      {
        cx0 = cx1 = std::clamp(int(std::floor(u / cellM)), x0, x1);
      }
      if (cy0 > cy1)
      {
        cy0 = cy1 = std::clamp(int(std::floor(v / cellM)), y0, y1);
      }
      // The Gaussian is separable: exp(-(dx^2 + dy^2) / (2 s^2)) = gx(dx) gy(dy).
      const double inv2s2 = 1.0 / (2.0 * s * s);
      weightsX.resize(std::size_t(cx1 - cx0 + 1));
      weightsY.resize(std::size_t(cy1 - cy0 + 1));
      double sumX = 0.0;
      double sumY = 0.0;
      for (int x = cx0; x <= cx1; ++x)
      {
        const double dx = (x + 0.5) * cellM - u;
        sumX += weightsX[std::size_t(x - cx0)] = std::exp(-dx * dx * inv2s2);
      }
      for (int y = cy0; y <= cy1; ++y)
      {
        const double dy = (y + 0.5) * cellM - v;
        sumY += weightsY[std::size_t(y - cy0)] = std::exp(-dy * dy * inv2s2);
      }
      if (!(sumX > 0.0))
      {
        // A particle far smaller than a cell, off every stencil centre: all in its cell.
        const int x = std::clamp(int(std::floor(u / cellM)), cx0, cx1);
        std::fill(weightsX.begin(), weightsX.end(), 0.0);
        weightsX[std::size_t(x - cx0)] = sumX = 1.0;
      }
      if (!(sumY > 0.0))
      {
        const int y = std::clamp(int(std::floor(v / cellM)), cy0, cy1);
        std::fill(weightsY.begin(), weightsY.end(), 0.0);
        weightsY[std::size_t(y - cy0)] = sumY = 1.0;
      }
      // The exact area integral of the particle's column: 2 pi s^2 tau_k.
      const double scale = 2.0 * std::numbers::pi * s * s * tau / (cellArea * sumX * sumY);
      const double d2 = d * d + s * s;
      for (int y = cy0; y <= cy1; ++y)
      {
        const double rowScale = scale * weightsY[std::size_t(y - cy0)];
        if (rowScale == 0.0)
        {
          continue;
        }
        const std::size_t row = std::size_t(y - y0) * std::size_t(w);
        for (int x = cx0; x <= cx1; ++x)
        {
          const double t = rowScale * weightsX[std::size_t(x - cx0)];
          const std::size_t j = row + std::size_t(x - x0);
          sumTau[j] += t;
          sumTauD[j] += t * d;
          sumTauD2[j] += t * d2;
        }
      }
    }
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const std::size_t j = std::size_t(y) * std::size_t(w) + std::size_t(x);
        if (!(sumTau[j] > 0.0))
        {
          continue;
        }
        const double mean = sumTauD[j] / sumTau[j];
        const double variance = sumTauD2[j] / sumTau[j] - mean * mean;
        CellEntry e;
        e.cellIndex =
          std::uint32_t(std::size_t(y + y0) * std::size_t(mWidth) + std::size_t(x + x0));
        e.entry.cloud = std::uint32_t(i);
        e.entry.tau = float(sumTau[j]);
        e.entry.meanDepthM = float(mean);
        e.entry.depthSdM = float(std::sqrt(std::max(variance, MIN_DEPTH_SD_M * MIN_DEPTH_SD_M)));
        entries.push_back(e);
      }
    }
  }
  cloudEntryStart[clouds.size()] = entries.size();
  if (entries.size() >= std::numeric_limits<std::uint32_t>::max())
  {
    throw InputError("cloud shadow map: entries: expected fewer than 4294967295 (raise "
                     "cellSizeM), found " +
                     std::to_string(entries.size()));
  }

  // Counting sort of the entries by cell (stable: by cloud within a cell).
  const std::size_t cellCount = std::size_t(mWidth) * std::size_t(mHeight);
  mCellStart.assign(cellCount + 1, 0);
  for (const CellEntry& e : entries)
  {
    ++mCellStart[e.cellIndex + 1];
  }
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    mCellStart[c + 1] += mCellStart[c];
  }
  mEntries.resize(entries.size());
  {
    std::vector<std::uint32_t> next(mCellStart.begin(), mCellStart.end() - 1);
    for (const CellEntry& e : entries)
    {
      mEntries[next[e.cellIndex]++] = e.entry;
    }
  }

  // Each cloud's transmittance: over its own cells, weighted by its opacity there.
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    double weightSum = 0.0;
    double transmittedSum = 0.0;
    for (std::size_t j = cloudEntryStart[i]; j < cloudEntryStart[i + 1]; ++j)
    {
      const CellEntry& e = entries[j];
      const double weight = -std::expm1(-double(e.entry.tau));
      const double entryDepth =
        double(e.entry.meanDepthM) - ENTRY_SIGMAS * double(e.entry.depthSdM);
      const int x = int(e.cellIndex % std::uint32_t(mWidth));
      const int y = int(e.cellIndex / std::uint32_t(mWidth));
      const double other = settings.extinctionScale * upstreamTauInCell(x, y, entryDepth, i);
      weightSum += weight;
      transmittedSum += weight * std::exp(-other);
    }
    mTransmittance[i] = weightSum > 0.0 ? std::clamp(transmittedSum / weightSum, 0.0, 1.0) : 1.0;
  }
  mDepth0 = depth0;
}

double CloudShadowMap::upstreamTauInCell(int x,
  int y,
  double depthM,
  std::size_t excludeCloud) const
{
  const std::size_t c = std::size_t(y) * std::size_t(mWidth) + std::size_t(x);
  double tau = 0.0;
  for (std::uint32_t j = mCellStart[c]; j < mCellStart[c + 1]; ++j)
  {
    const Entry& e = mEntries[j];
    if (e.cloud == excludeCloud)
    {
      continue;
    }
    tau += double(e.tau) * standardNormalCdf((depthM - double(e.meanDepthM)) / double(e.depthSdM));
  }
  return tau;
}

double CloudShadowMap::opticalDepthToSun(const glm::dvec3& point, std::size_t excludeCloud) const
{
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
  {
    throw InputError("cloud shadow map: point: expected finite coordinates, found (" +
                     number(point.x) + ", " + number(point.y) + ", " + number(point.z) + ")");
  }
  if (excludeCloud != NO_CLOUD && excludeCloud >= mCloudCount)
  {
    throw InputError("cloud shadow map: cloud: expected an index below " +
                     std::to_string(mCloudCount) + ", found " + std::to_string(excludeCloud));
  }
  if (mWidth == 0)
  {
    return 0.0;
  }
  const double cellM = mSettings.cellSizeM;
  const double fx = (glm::dot(point, mFrame.u) - mU0) / cellM - 0.5;
  const double fy = (glm::dot(point, mFrame.v) - mV0) / cellM - 0.5;
  const double depth = glm::dot(point, mFrame.travel) - mDepth0;
  if (!(fx > -1.0 && fx < double(mWidth) && fy > -1.0 && fy < double(mHeight)))
  {
    return 0.0;
  }
  const int x0 = int(std::floor(fx));
  const int y0 = int(std::floor(fy));
  const double ax = fx - x0;
  const double ay = fy - y0;
  double tau = 0.0;
  for (int dy = 0; dy <= 1; ++dy)
  {
    for (int dx = 0; dx <= 1; ++dx)
    {
      const int x = x0 + dx;
      const int y = y0 + dy;
      if (x < 0 || y < 0 || x >= mWidth || y >= mHeight)
      {
        continue;
      }
      const double weight = (dx ? ax : 1.0 - ax) * (dy ? ay : 1.0 - ay);
      tau += weight * upstreamTauInCell(x, y, depth, excludeCloud);
    }
  }
  return mSettings.extinctionScale * tau;
}

double CloudShadowMap::transmittance(std::size_t cloud) const
{
  if (cloud >= mCloudCount)
  {
    throw InputError("cloud shadow map: cloud: expected an index below " +
                     std::to_string(mCloudCount) + ", found " + std::to_string(cloud));
  }
  return mTransmittance[cloud];
}

glm::dvec3 CloudShadowMap::sunlight(std::size_t cloud, const glm::dvec3& sunlightAboveClouds) const
{
  for (int c = 0; c < 3; ++c)
  {
    if (!(sunlightAboveClouds[c] >= 0.0) || !std::isfinite(sunlightAboveClouds[c]))
    {
      throw InputError("cloud shadow map: sunlight: expected finite numbers >= 0, found (" +
                       number(sunlightAboveClouds.x) + ", " + number(sunlightAboveClouds.y) + ", " +
                       number(sunlightAboveClouds.z) + ")");
    }
  }
  return sunlightAboveClouds * transmittance(cloud);
}

std::size_t CloudShadowMap::bytes() const
{
  return mCellStart.capacity() * sizeof(std::uint32_t) + mEntries.capacity() * sizeof(Entry) +
         mTransmittance.capacity() * sizeof(double);
}

std::span<const CloudShadowMap::Entry> CloudShadowMap::cell(int x, int y) const
{
  if (x < 0 || y < 0 || x >= mWidth || y >= mHeight)
  {
    throw InputError("cloud shadow map: cell: expected x in [0, " + std::to_string(mWidth) +
                     ") and y in [0, " + std::to_string(mHeight) + "), found (" +
                     std::to_string(x) + ", " + std::to_string(y) + ")");
  }
  const std::size_t c = std::size_t(y) * std::size_t(mWidth) + std::size_t(x);
  return std::span<const Entry>(mEntries.data() + mCellStart[c], mCellStart[c + 1] - mCellStart[c]);
}

} // namespace cloudlayer
