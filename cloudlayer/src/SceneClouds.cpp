#include "cloudlayer/SceneClouds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>

#include "cloudlayer/CloudShadowMap.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ForwardScattering.h"

namespace cloudlayer
{

double typicalLayerThicknessM(CloudType type)
{
  switch (type)
  {
    case CloudType::CumulusHumilis:
      return 500.0;
    case CloudType::CumulusMediocris:
      return 1000.0;
    case CloudType::CumulusCongestus:
      return 3000.0;
    case CloudType::Cumulonimbus:
      return 8000.0;
    case CloudType::Stratocumulus:
      return 500.0;
    case CloudType::Stratus:
      return 300.0;
    case CloudType::Altocumulus:
      return 500.0;
    case CloudType::Cirrus:
      return 1000.0;
  }
  return 1000.0;
}

namespace
{
std::string layerName(std::size_t index)
{
  return "cloud layer " + std::to_string(index + 1);
}

double toMsl(const LayerHeight& height, double elevationM)
{
  return height.aboveGround ? height.metres + elevationM : height.metres;
}
} // namespace

CloudFieldLayer cloudFieldLayer(const CloudLayer& layer,
  double elevationM,
  const GeodeticPosition& windAnchor,
  std::size_t layerIndex)
{
  if (!std::isfinite(elevationM))
  {
    throw InputError("" + layerName(layerIndex) + ": the scene elevation is not finite");
  }
  CloudFieldLayer out;
  out.type = layer.type;
  out.coverage = layer.coverage;
  if (layer.base)
  {
    out.baseMslM = toMsl(*layer.base, elevationM);
  }
  else if (layer.estimatedBaseAglM)
  {
    out.baseMslM = *layer.estimatedBaseAglM + elevationM;
  }
  else
  {
    throw InputError(
      "" + layerName(layerIndex) +
      ": no base: the weather gives neither a base nor an estimated convective base");
  }
  out.topMslM =
    layer.top ? toMsl(*layer.top, elevationM) : out.baseMslM + typicalLayerThicknessM(layer.type);
  if (!(out.topMslM > out.baseMslM))
  {
    std::ostringstream message;
    message << layerName(layerIndex) << ": top " << out.topMslM << " m MSL is not above the base "
            << out.baseMslM << " m MSL";
    throw InputError(message.str());
  }
  switch (layer.region.shape)
  {
    case LayerRegion::Shape::Everywhere:
      out.region = AroundObserver{ EVERYWHERE_REGION_RADIUS_M };
      break;
    case LayerRegion::Shape::Box:
      out.region = LatLonBox{ layer.region.latSouthDeg,
        layer.region.latNorthDeg,
        layer.region.lonWestDeg,
        layer.region.lonEastDeg };
      break;
    case LayerRegion::Shape::Circle:
      out.region =
        GeoCircle{ layer.region.centreLatDeg, layer.region.centreLonDeg, layer.region.radiusM };
      break;
  }
  out.seed = layer.seed;
  out.densityScale = layer.densityScale;
  out.particleSizeScale = layer.particleSizeScale;
  if (layer.wind)
  {
    out.wind = FieldWind{ layer.wind->fromDeg, layer.wind->speedMps };
  }
  out.windAnchor = GeodeticPosition{ windAnchor.latitudeDeg, windAnchor.longitudeDeg, 0.0 };
  return out;
}

std::vector<CloudFieldLayer> cloudFieldLayers(const Weather& weather,
  double elevationM,
  const GeodeticPosition& windAnchor)
{
  std::vector<CloudFieldLayer> out;
  out.reserve(weather.layers.size());
  for (std::size_t i = 0; i < weather.layers.size(); ++i)
  {
    out.push_back(cloudFieldLayer(weather.layers[i], elevationM, windAnchor, i));
  }
  return out;
}

void validateSceneCloudBudget(const SceneCloudBudget& budget)
{
  if (!(budget.drawRadiusM > 0.0 && budget.drawRadiusM <= 2.0e6))
  {
    std::ostringstream message;
    message << "scene cloud budget: draw radius: expected metres in (0, 2000000], found "
            << budget.drawRadiusM;
    throw InputError(message.str());
  }
  if (budget.maxClouds < 1)
  {
    throw InputError("scene cloud budget: max clouds: expected at least 1, found 0");
  }
  if (budget.particlesPerCloud < 1 || budget.particlesPerCloud > 5'000'000)
  {
    throw InputError("scene cloud budget: particles per cloud: expected an integer in "
                     "[1, 5000000], found " +
                     std::to_string(budget.particlesPerCloud));
  }
}

std::vector<SceneCloud> selectSceneClouds(const std::vector<CloudField>& fields,
  const std::vector<GeodeticPosition>& track,
  double timeS,
  const SceneCloudBudget& budget)
{
  validateSceneCloudBudget(budget);
  if (track.empty())
  {
    throw InputError("scene clouds: the camera track has no point");
  }
  std::vector<glm::dvec3> trackEcef;
  trackEcef.reserve(track.size());
  for (const GeodeticPosition& p : track)
  {
    trackEcef.push_back(geodeticToEcef(p));
  }
  // (layer, cell) -> the cloud with its nearest track distance.
  std::map<std::pair<std::size_t, std::int64_t>, SceneCloud> found;
  for (std::size_t layer = 0; layer < fields.size(); ++layer)
  {
    for (const GeodeticPosition& point : track)
    {
      for (FieldCloud& cloud : fields[layer].cloudsNear(point, budget.drawRadiusM, timeS))
      {
        const auto key = std::make_pair(layer, cloud.cellId);
        if (found.count(key) != 0)
        {
          continue;
        }
        double nearest = std::numeric_limits<double>::infinity();
        for (const glm::dvec3& t : trackEcef)
        {
          nearest = std::min(nearest, glm::length(cloud.ecefM - t));
        }
        found.emplace(key, SceneCloud{ layer, std::move(cloud), nearest });
      }
    }
  }
  std::vector<SceneCloud> out;
  out.reserve(found.size());
  for (auto& entry : found)
  {
    out.push_back(std::move(entry.second));
  }
  // The map's order is (layer, cell id): a stable sort by distance keeps it for ties.
  std::stable_sort(out.begin(),
    out.end(),
    [](const SceneCloud& a, const SceneCloud& b) { return a.trackDistanceM < b.trackDistanceM; });
  if (out.size() > budget.maxClouds)
  {
    out.resize(budget.maxClouds);
  }
  return out;
}

std::vector<ShadedCloud> shadeSceneClouds(const std::vector<SceneCloud>& clouds,
  const FloatingOrigin& origin,
  const SceneSun& sun,
  const SceneCloudBudget& budget,
  const PhaseFunction& phase,
  std::size_t shadeFrom)
{
  validateSceneCloudBudget(budget);
  if (shadeFrom > clouds.size())
  {
    throw InputError("scene clouds: shade from cloud " + std::to_string(shadeFrom) +
      ": expected at most " + std::to_string(clouds.size()));
  }
  std::vector<CloudInstance> instances;
  instances.reserve(clouds.size());
  for (const SceneCloud& c : clouds)
  {
    instances.push_back(makeCloudInstance(c.cloud, origin, budget.particlesPerCloud));
  }
  std::vector<ShadedCloud> out;
  out.reserve(clouds.size() - shadeFrom);
  if (clouds.size() == shadeFrom)
  {
    return out;
  }
  // One map for the field along the light of the first cloud: every cloud of a scene is lit by
  // the same body (the sun and moon are far), only the colour changes with altitude.
  const CloudLight reference = lightForCloud(
    sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction, clouds.front().cloud.position.heightM);
  const CloudShadowMap shadows(instances, reference.directionToLight);
  for (std::size_t i = shadeFrom; i < clouds.size(); ++i)
  {
    ShadedCloud shaded;
    shaded.source = clouds[i];
    shaded.light = lightForCloud(
      sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction, clouds[i].cloud.position.heightM);
    shaded.transmittance = shadows.transmittance(i);
    shaded.sunlight = shaded.light.direct * shaded.transmittance;
    shaded.particles = instances[i].renderParticles();
    ForwardScatteringSettings settings;
    settings.phase = phase;
    settings.sunlight = glm::vec3(shaded.sunlight);
    shaded.incident =
      computeForwardScattering(shaded.particles, shaded.light.directionToLight, settings).incident;
    shaded.eye = sceneEyeSettings(shaded.light, shaded.sunlight, phase);
    out.push_back(std::move(shaded));
  }
  return out;
}

EyeScatteringSettings sceneEyeSettings(
  const CloudLight& light, const glm::dvec3& sunlight, const PhaseFunction& phase)
{
  EyeScatteringSettings eye;
  eye.phase = phase;
  eye.multipleScattering = MultipleScatteringOctaves{};
  eye.sunlight = glm::vec3(sunlight);
  eye.ambientRadiance = glm::vec3(light.sky.meanRadiance);
  return eye;
}

} // namespace cloudlayer
