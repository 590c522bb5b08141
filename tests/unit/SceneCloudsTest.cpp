// Scene clouds: weather layers -> field layers (heights, region, wind, scales), the budget rules
// of the cloud selection, and the shading step's light and I_0.
#include <algorithm>
#include <cmath>
#include <set>
#include <variant>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/SceneClouds.h"

namespace
{
using namespace cloudlayer;

const GeodeticPosition ORIGIN{ 47.26, 11.34, 581.0 };

CloudLayer aglLayer()
{
  CloudLayer layer;
  layer.type = CloudType::CumulusMediocris;
  layer.coverage = 0.4375;
  layer.base = LayerHeight{ 900.0, true };
  layer.top = LayerHeight{ 2500.0, false };
  layer.seed = 7;
  layer.densityScale = 1.5;
  layer.particleSizeScale = 0.8;
  layer.wind = LayerWind{ 250.0, 5.0 };
  return layer;
}

TEST(SceneClouds, HeightsAglAreRaisedByTheSceneElevationMslKept)
{
  const CloudFieldLayer out = cloudFieldLayer(aglLayer(), 581.0, ORIGIN);
  EXPECT_DOUBLE_EQ(out.baseMslM, 900.0 + 581.0);
  EXPECT_DOUBLE_EQ(out.topMslM, 2500.0);
  EXPECT_EQ(out.type, CloudType::CumulusMediocris);
  EXPECT_DOUBLE_EQ(out.coverage, 0.4375);
  EXPECT_EQ(out.seed, 7u);
  EXPECT_DOUBLE_EQ(out.densityScale, 1.5);
  EXPECT_DOUBLE_EQ(out.particleSizeScale, 0.8);
  EXPECT_DOUBLE_EQ(out.wind.fromDeg, 250.0);
  EXPECT_DOUBLE_EQ(out.wind.speedMps, 5.0);
  ASSERT_TRUE(out.windAnchor.has_value());
  EXPECT_DOUBLE_EQ(out.windAnchor->latitudeDeg, ORIGIN.latitudeDeg);
  EXPECT_DOUBLE_EQ(out.windAnchor->longitudeDeg, ORIGIN.longitudeDeg);
  // A different elevation moves only the AGL height.
  const CloudFieldLayer low = cloudFieldLayer(aglLayer(), 3.0, ORIGIN);
  EXPECT_DOUBLE_EQ(low.baseMslM, 903.0);
  EXPECT_DOUBLE_EQ(low.topMslM, 2500.0);
}

TEST(SceneClouds, MissingTopTakesTheTypicalThicknessMissingBaseTheEstimate)
{
  CloudLayer metar;
  metar.type = CloudType::Cumulonimbus;
  metar.estimatedBaseAglM = 760.0;
  const CloudFieldLayer out = cloudFieldLayer(metar, 3.0, ORIGIN);
  EXPECT_DOUBLE_EQ(out.baseMslM, 763.0);
  EXPECT_DOUBLE_EQ(out.topMslM, 763.0 + typicalLayerThicknessM(CloudType::Cumulonimbus));
  EXPECT_FALSE(out.wind.speedMps > 0.0); // no wind: calm
  for (CloudType type : ALL_CLOUD_TYPES)
  {
    EXPECT_GT(typicalLayerThicknessM(type), 0.0) << cloudTypeName(type);
  }
}

TEST(SceneClouds, LayerWithoutBaseOrWithTopBelowBaseIsRefusedByIndex)
{
  CloudLayer none;
  none.base.reset();
  try
  {
    cloudFieldLayer(none, 0.0, ORIGIN, 2);
    FAIL() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("cloud layer 3: no base"), std::string::npos) << e.what();
  }
  CloudLayer inverted = aglLayer();
  inverted.top = LayerHeight{ 1000.0, false }; // base 1481 MSL
  EXPECT_THROW(cloudFieldLayer(inverted, 581.0, ORIGIN), InputError);
}

TEST(SceneClouds, RegionsMapShapeByShape)
{
  CloudLayer layer = aglLayer();
  EXPECT_TRUE(std::holds_alternative<AroundObserver>(cloudFieldLayer(layer, 0.0, ORIGIN).region));
  EXPECT_DOUBLE_EQ(std::get<AroundObserver>(cloudFieldLayer(layer, 0.0, ORIGIN).region).radiusM,
    EVERYWHERE_REGION_RADIUS_M);
  layer.region.shape = LayerRegion::Shape::Box;
  layer.region.latSouthDeg = 47.0;
  layer.region.latNorthDeg = 48.0;
  layer.region.lonWestDeg = 170.0;
  layer.region.lonEastDeg = -170.0;
  const auto box = std::get<LatLonBox>(cloudFieldLayer(layer, 0.0, ORIGIN).region);
  EXPECT_DOUBLE_EQ(box.southDeg, 47.0);
  EXPECT_DOUBLE_EQ(box.northDeg, 48.0);
  EXPECT_DOUBLE_EQ(box.westDeg, 170.0);
  EXPECT_DOUBLE_EQ(box.eastDeg, -170.0);
  layer.region.shape = LayerRegion::Shape::Circle;
  layer.region.centreLatDeg = 25.0;
  layer.region.centreLonDeg = -80.0;
  layer.region.radiusM = 20000.0;
  const auto circle = std::get<GeoCircle>(cloudFieldLayer(layer, 0.0, ORIGIN).region);
  EXPECT_DOUBLE_EQ(circle.centreLatDeg, 25.0);
  EXPECT_DOUBLE_EQ(circle.centreLonDeg, -80.0);
  EXPECT_DOUBLE_EQ(circle.radiusM, 20000.0);
}

TEST(SceneClouds, WeatherLayersMapInOrder)
{
  Weather weather;
  weather.layers = { aglLayer(), aglLayer() };
  weather.layers[1].seed = 99;
  const auto layers = cloudFieldLayers(weather, 581.0, ORIGIN);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].seed, 7u);
  EXPECT_EQ(layers[1].seed, 99u);
}

std::vector<CloudField> denseField()
{
  CloudFieldLayer layer = cloudFieldLayer(aglLayer(), 581.0, ORIGIN);
  layer.coverage = 0.6;
  return { CloudField(layer) };
}

TEST(SceneClouds, SelectionKeepsTheNearestWithinTheRadiusAndTheCount)
{
  const auto fields = denseField();
  const std::vector<GeodeticPosition> track{ { ORIGIN.latitudeDeg, ORIGIN.longitudeDeg, 1500.0 } };
  SceneCloudBudget wide;
  wide.drawRadiusM = 10000.0;
  wide.maxClouds = 100000;
  const auto all = selectSceneClouds(fields, track, 0.0, wide);
  ASSERT_GT(all.size(), 20u); // 0.6 coverage of a 10 km circle holds dozens of ~1 km clouds
  // Every cloud the field has near the track point is chosen, once.
  EXPECT_EQ(all.size(), fields[0].cloudsNear(track[0], wide.drawRadiusM, 0.0).size());
  std::set<std::int64_t> ids;
  for (const SceneCloud& c : all)
  {
    ids.insert(c.cloud.cellId);
  }
  EXPECT_EQ(ids.size(), all.size());
  EXPECT_TRUE(std::is_sorted(all.begin(),
    all.end(),
    [](const SceneCloud& a, const SceneCloud& b) { return a.trackDistanceM < b.trackDistanceM; }));
  // The draw radius is geodesic on the ground; the distance straight (ECEF, with the height
  // difference of up to ~1 km) is at most hypot(10 km, 1 km).
  EXPECT_LE(all.back().trackDistanceM, std::hypot(10000.0, 1500.0));

  SceneCloudBudget cut = wide;
  cut.maxClouds = 5;
  const auto five = selectSceneClouds(fields, track, 0.0, cut);
  ASSERT_EQ(five.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
  {
    EXPECT_EQ(five[i].cloud.cellId, all[i].cloud.cellId); // the five nearest
  }
}

TEST(SceneClouds, ACloudNearSeveralTrackPointsCountsOnceByItsNearest)
{
  const auto fields = denseField();
  const GeoFrame frame(ORIGIN);
  const std::vector<GeodeticPosition> track{ frame.enuToGeodetic({ 0.0, 0.0, 1000.0 }),
    frame.enuToGeodetic({ 3000.0, 0.0, 1000.0 }) };
  SceneCloudBudget budget;
  budget.drawRadiusM = 5000.0;
  budget.maxClouds = 100000;
  const auto both = selectSceneClouds(fields, track, 0.0, budget);
  const auto first = selectSceneClouds(fields, { track[0] }, 0.0, budget);
  const auto second = selectSceneClouds(fields, { track[1] }, 0.0, budget);
  std::set<std::int64_t> unionIds;
  for (const auto* list : { &first, &second })
  {
    for (const SceneCloud& c : *list)
    {
      unionIds.insert(c.cloud.cellId);
    }
  }
  EXPECT_EQ(both.size(), unionIds.size());
  for (const SceneCloud& c : both)
  {
    const glm::dvec3 a = geodeticToEcef(track[0]);
    const glm::dvec3 b = geodeticToEcef(track[1]);
    EXPECT_DOUBLE_EQ(
      c.trackDistanceM, std::min(glm::length(c.cloud.ecefM - a), glm::length(c.cloud.ecefM - b)));
  }
}

TEST(SceneClouds, BadBudgetAndEmptyTrackAreRefused)
{
  const auto fields = denseField();
  const std::vector<GeodeticPosition> track{ ORIGIN };
  SceneCloudBudget budget;
  budget.maxClouds = 0;
  EXPECT_THROW(selectSceneClouds(fields, track, 0.0, budget), InputError);
  budget = {};
  budget.particlesPerCloud = 0;
  EXPECT_THROW(selectSceneClouds(fields, track, 0.0, budget), InputError);
  budget = {};
  budget.drawRadiusM = -1.0;
  EXPECT_THROW(selectSceneClouds(fields, track, 0.0, budget), InputError);
  EXPECT_THROW(selectSceneClouds(fields, {}, 0.0, SceneCloudBudget{}), InputError);
}

TEST(SceneClouds, ShadingUsesTheBudgetAndTheLightAtEachCloud)
{
  const auto fields = denseField();
  SceneCloudBudget budget;
  budget.drawRadiusM = 6000.0;
  budget.maxClouds = 6;
  budget.particlesPerCloud = 200;
  const auto chosen =
    selectSceneClouds(fields, { { ORIGIN.latitudeDeg, ORIGIN.longitudeDeg, 1500.0 } }, 0.0, budget);
  ASSERT_EQ(chosen.size(), 6u);
  const FloatingOrigin origin(ORIGIN);
  SceneSun sun;
  sun.sunDir = glm::normalize(glm::dvec3(0.3, -0.4, 0.8));
  sun.moonDir = glm::normalize(glm::dvec3(-0.5, 0.2, -0.3));
  sun.moonIlluminatedFraction = 0.5;
  const auto shaded = shadeSceneClouds(chosen, origin, sun, budget);
  ASSERT_EQ(shaded.size(), 6u);
  for (const ShadedCloud& c : shaded)
  {
    EXPECT_EQ(c.particles.size(), 200u);
    EXPECT_EQ(c.incident.size(), 200u);
    EXPECT_EQ(c.light.source, LightSource::Sun);
    const CloudLight expected =
      lightForCloud(sun.sunDir, sun.moonDir, 0.5, c.source.cloud.position.heightM);
    EXPECT_DOUBLE_EQ(c.light.direct.x, expected.direct.x);
    EXPECT_GE(c.transmittance, 0.0);
    EXPECT_LE(c.transmittance, 1.0);
    EXPECT_DOUBLE_EQ(c.sunlight.y, expected.direct.y * c.transmittance);
    // The eye pass: octaves on the same I_0 as pass 1, the sky's mean radiance as ambient.
    ASSERT_TRUE(c.eye.multipleScattering.has_value());
    EXPECT_EQ(c.eye.multipleScattering->bound, OctaveBound::LightRemoved);
    EXPECT_EQ(c.eye.sunlight, glm::vec3(c.sunlight));
    EXPECT_EQ(c.eye.ambientRadiance, glm::vec3(expected.sky.meanRadiance));
    EXPECT_GT(c.eye.ambientRadiance.z, 0.0f); // daytime sky light
    // Pass 1 is bounded by the sunlight it was given (ForwardScattering.h); float rounding.
    for (const glm::vec3& i : c.incident)
    {
      EXPECT_LE(i.y, float(c.sunlight.y) * 1.0001f + 1e-7f);
      EXPECT_GE(i.y, 0.0f);
    }
  }
  // With the sun 53 degrees up the clouds are lit: some particle gets most of I_0.
  const float brightest = std::max_element(shaded[0].incident.begin(),
    shaded[0].incident.end(),
    [](const glm::vec3& a, const glm::vec3& b)
    { return a.y < b.y; })->y;
  EXPECT_GT(brightest, 0.5f * float(shaded[0].sunlight.y));
}

} // namespace

// shadeFrom (cloud streaming): the clouds after it come out exactly as the full call shades them
// (the ones before still cast their shadows: same transmittance, same I_k), the ones before are
// not returned; past the end is refused, at the end gives none.
TEST(SceneClouds, ShadingFromAnIndexMatchesTheFullCallsTail)
{
  const auto fields = denseField();
  SceneCloudBudget budget;
  budget.drawRadiusM = 6000.0;
  budget.maxClouds = 5;
  budget.particlesPerCloud = 60;
  const auto chosen =
    selectSceneClouds(fields, { { ORIGIN.latitudeDeg, ORIGIN.longitudeDeg, 1500.0 } }, 0.0, budget);
  ASSERT_EQ(chosen.size(), 5u);
  const FloatingOrigin origin(ORIGIN);
  SceneSun sun;
  sun.sunDir = glm::normalize(glm::dvec3(0.6, -0.2, 0.3)); // low: clouds shade each other
  const auto all = shadeSceneClouds(chosen, origin, sun, budget);
  const auto tail =
    shadeSceneClouds(chosen, origin, sun, budget, PhaseFunction::cloudDroplets(), 3);
  ASSERT_EQ(tail.size(), 2u);
  for (std::size_t i = 0; i < tail.size(); ++i)
  {
    EXPECT_EQ(tail[i].source.cloud.cellId, all[3 + i].source.cloud.cellId);
    EXPECT_DOUBLE_EQ(tail[i].transmittance, all[3 + i].transmittance);
    ASSERT_EQ(tail[i].incident.size(), all[3 + i].incident.size());
    for (std::size_t k = 0; k < tail[i].incident.size(); ++k)
    {
      EXPECT_EQ(tail[i].incident[k], all[3 + i].incident[k]);
    }
  }
  EXPECT_TRUE(
    shadeSceneClouds(chosen, origin, sun, budget, PhaseFunction::cloudDroplets(), 5).empty());
  EXPECT_THROW(shadeSceneClouds(chosen, origin, sun, budget, PhaseFunction::cloudDroplets(), 6),
    InputError);
}
