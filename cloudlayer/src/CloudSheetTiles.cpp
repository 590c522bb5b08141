#include "cloudlayer/CloudSheetTiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
std::string numberText(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

void checkContrast(double c)
{
  if (!(c > 0.0 && c < 1.0))
  {
    throw InputError(
      "sheet fog: contrast threshold: expected a number in (0, 1), found " + numberText(c));
  }
}
} // namespace

std::vector<SheetTile> tileSheet(const Particles& particles,
  double tileSizeM,
  const glm::dvec2& gridOriginM)
{
  if (!(tileSizeM >= 10.0 && tileSizeM <= 1e6))
  {
    throw InputError(
      "sheet tiles: tile size: expected metres in [10, 1e6], found " + numberText(tileSizeM));
  }
  if (!(std::isfinite(gridOriginM.x) && std::isfinite(gridOriginM.y)))
  {
    throw InputError("sheet tiles: grid origin: expected finite metres");
  }
  validateParticles(particles);
  std::map<std::pair<int, int>, std::size_t> index; // (iy, ix) -> tile
  std::vector<SheetTile> tiles;
  for (std::size_t i = 0; i < particles.size(); ++i)
  {
    const glm::dvec3 c(particles.centre[i]);
    const double fx = std::floor((c.x - gridOriginM.x) / tileSizeM);
    const double fy = std::floor((c.y - gridOriginM.y) / tileSizeM);
    if (!(std::abs(fx) < 2e9 && std::abs(fy) < 2e9))
    {
      throw InputError("sheet tiles: particle " + std::to_string(i) +
                       ": more than 2e9 tiles from the grid origin");
    }
    const auto key = std::make_pair(int(fy), int(fx));
    auto [it, added] = index.try_emplace(key, tiles.size());
    if (added)
    {
      SheetTile t;
      t.ix = int(fx);
      t.iy = int(fy);
      tiles.push_back(std::move(t));
    }
    tiles[it->second].particles.push_back(std::uint32_t(i));
  }
  std::vector<SheetTile> ordered;
  ordered.reserve(tiles.size());
  for (const auto& [key, at] : index)
  {
    SheetTile& t = tiles[at];
    glm::dvec3 lo(std::numeric_limits<double>::infinity());
    glm::dvec3 hi(-std::numeric_limits<double>::infinity());
    for (std::uint32_t i : t.particles)
    {
      const glm::dvec3 c(particles.centre[i]);
      const double r = particles.radiusM[i];
      lo = glm::min(lo, c - glm::dvec3(r));
      hi = glm::max(hi, c + glm::dvec3(r));
    }
    t.bounds.axes = glm::dmat3(1.0);
    t.bounds.centre = 0.5 * (lo + hi);
    t.bounds.halfExtentsM = 0.5 * (hi - lo);
    ordered.push_back(std::move(t));
  }
  return ordered;
}

OrientedBox rigidlyMoved(const OrientedBox& box,
  const glm::dmat3& rotation,
  const glm::dvec3& translationM)
{
  OrientedBox out;
  out.centre = rotation * box.centre + translationM;
  out.axes = rotation * box.axes;
  out.halfExtentsM = box.halfExtentsM;
  return out;
}

Particles tileParticles(const Particles& particles, const SheetTile& tile)
{
  Particles out;
  out.reserve(tile.particles.size());
  for (std::uint32_t i : tile.particles)
  {
    out.push_back(particles[i]);
  }
  return out;
}

void validateSheetLayerBand(const SheetLayerBand& band)
{
  if (!std::isfinite(band.baseM))
  {
    throw InputError(
      "sheet layer: baseM: expected a finite height, found " + numberText(band.baseM));
  }
  if (!(band.topM > band.baseM && std::isfinite(band.topM)))
  {
    throw InputError(
      "sheet layer: topM: expected a finite height above baseM, found " + numberText(band.topM));
  }
  if (!(band.inCloudVisibilityM > 0.0 && std::isfinite(band.inCloudVisibilityM)))
  {
    throw InputError("sheet layer: inCloudVisibilityM: expected finite metres > 0, found " +
                     numberText(band.inCloudVisibilityM));
  }
}

double extinctionForVisibility(double visibilityM, double contrastThreshold)
{
  checkContrast(contrastThreshold);
  if (!(visibilityM > 0.0 && std::isfinite(visibilityM)))
  {
    throw InputError(
      "sheet fog: visibility: expected finite metres > 0, found " + numberText(visibilityM));
  }
  return -std::log(contrastThreshold) / visibilityM;
}

bool cameraInsideLayer(double cameraZM, const SheetLayerBand& band)
{
  return cameraZM >= band.baseM && cameraZM <= band.topM;
}

double inLayerPathLengthM(double cameraZM,
  double directionZ,
  double distanceM,
  const SheetLayerBand& band)
{
  if (!(distanceM > 0.0))
  {
    return 0.0;
  }
  if (directionZ == 0.0)
  {
    return cameraInsideLayer(cameraZM, band) ? distanceM : 0.0;
  }
  // z(t) = cameraZ + directionZ t: the parameters where it crosses base and top.
  const double t0 = (band.baseM - cameraZM) / directionZ;
  const double t1 = (band.topM - cameraZM) / directionZ;
  const double lo = std::max(0.0, std::min(t0, t1));
  const double hi = std::min(distanceM, std::max(t0, t1));
  return std::max(0.0, hi - lo);
}

SheetFog sheetFog(double cameraZM,
  const SheetLayerBand& band,
  const glm::dvec3& fogColour,
  double contrastThreshold)
{
  validateSheetLayerBand(band);
  SheetFog fog;
  fog.extinctionPerM = extinctionForVisibility(band.inCloudVisibilityM, contrastThreshold);
  fog.colour = fogColour;
  fog.active = cameraInsideLayer(cameraZM, band);
  return fog;
}

double fogTransmittance(double pathLengthM, double extinctionPerM)
{
  return std::exp(-extinctionPerM * std::max(0.0, pathLengthM));
}

glm::dvec3 applySheetFog(const glm::dvec3& radiance,
  const SheetFog& fog,
  const SheetLayerBand& band,
  double cameraZM,
  double directionZ,
  double distanceM)
{
  if (!fog.active)
  {
    return radiance;
  }
  const double t =
    fogTransmittance(inLayerPathLengthM(cameraZM, directionZ, distanceM, band), fog.extinctionPerM);
  return t * radiance + (1.0 - t) * fog.colour;
}

glm::dvec3 sheetFogColour(const Particles& particles,
  std::span<const glm::vec3> eyeSources,
  std::span<const std::uint32_t> indices)
{
  if (eyeSources.size() != particles.size())
  {
    throw InputError("sheet fog colour: expected one eye-pass source per particle, found " +
                     std::to_string(eyeSources.size()) + " for " +
                     std::to_string(particles.size()));
  }
  glm::dvec3 sum(0.0);
  double opacity = 0.0;
  auto add = [&](std::size_t i)
  {
    sum += glm::dvec3(eyeSources[i]);
    opacity += -std::expm1(-double(particles.tau[i]));
  };
  if (indices.empty())
  {
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
      add(i);
    }
  }
  else
  {
    for (std::uint32_t i : indices)
    {
      if (i >= particles.size())
      {
        throw InputError("sheet fog colour: particle index " + std::to_string(i) + " out of range");
      }
      add(i);
    }
  }
  if (!(opacity > 0.0))
  {
    throw InputError("sheet fog colour: expected particles with some opacity (tau > 0)");
  }
  return sum / opacity;
}

double meanExtinctionPerM(const Particles& particles, const OrientedBox& volume)
{
  const double v = 8.0 * volume.halfExtentsM.x * volume.halfExtentsM.y * volume.halfExtentsM.z;
  if (!(v > 0.0 && std::isfinite(v)))
  {
    throw InputError(
      "mean extinction: expected a box of finite volume > 0, found " + numberText(v) + " m^3");
  }
  double mass = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
  {
    const double s = double(particles.radiusM[i]) * double(SIGMA_PER_RADIUS);
    mass += double(particles.tau[i]) * 2.0 * M_PI * s * s;
  }
  return mass / v;
}

double inCloudVisibilityM(const Particles& particles,
  const OrientedBox& volume,
  double contrastThreshold)
{
  checkContrast(contrastThreshold);
  const double beta = meanExtinctionPerM(particles, volume);
  if (!(beta > 0.0))
  {
    throw InputError("in-cloud visibility: the particles have no extinction (every tau is 0)");
  }
  return -std::log(contrastThreshold) / beta;
}

bool cameraInSheet(const glm::dvec3& cameraM,
  const SheetLayerBand& band,
  std::span<const OrientedBox> tileBounds)
{
  validateSheetLayerBand(band);
  if (!cameraInsideLayer(cameraM.z, band))
  {
    return false;
  }
  for (const OrientedBox& box : tileBounds)
  {
    // The camera moved along z to the box's mid-height: inside the box iff over its footprint.
    if (box.contains(glm::dvec3(cameraM.x, cameraM.y, box.centre.z)))
    {
      return true;
    }
  }
  return false;
}

SheetLayerBand sheetLayerBandOf(const Particles& particles, double contrastThreshold)
{
  if (particles.empty())
  {
    throw InputError("sheet layer band: expected at least one particle");
  }
  SheetLayerBand band;
  band.baseM = std::numeric_limits<double>::infinity();
  band.topM = -std::numeric_limits<double>::infinity();
  for (const glm::vec3& c : particles.centre)
  {
    band.baseM = std::min(band.baseM, double(c.z));
    band.topM = std::max(band.topM, double(c.z));
  }
  if (!(band.topM > band.baseM))
  {
    throw InputError("sheet layer band: expected particle centres at more than one height, found "
                     "all at " + numberText(band.baseM) + " m");
  }
  band.inCloudVisibilityM = inCloudVisibilityM(particles, fitBounds(particles), contrastThreshold);
  validateSheetLayerBand(band);
  return band;
}

double sheetTileSizeM(const Particles& particles, double minParticlesPerTile, double baseTileSizeM)
{
  if (!(minParticlesPerTile > 0.0 && std::isfinite(minParticlesPerTile)))
  {
    throw InputError("sheet tile size: minParticlesPerTile: expected a finite number > 0, found " +
                     numberText(minParticlesPerTile));
  }
  if (particles.empty())
  {
    throw InputError("sheet tile size: expected at least one particle");
  }
  double size = baseTileSizeM;
  for (;;)
  {
    const std::size_t tiles = tileSheet(particles, size).size(); // checks the size
    if (tiles <= 1 || double(particles.size()) / double(tiles) >= minParticlesPerTile ||
      2.0 * size > 1.0e6)
    {
      return size;
    }
    size *= 2.0;
  }
}

} // namespace cloudlayer
