// Clouds shading each other: the optical-depth map along the sun and each cloud's own I_0.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudField.h"
#include "cloudlayer/CloudInstance.h"
#include "cloudlayer/CloudShadowMap.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/FloatingOrigin.h"

using namespace cloudlayer;

namespace
{

/// A box of particles on a regular lattice: centre, half extents, lattice spacing, particle
/// radius and optical depth.
Particles blob(const glm::dvec3& centre,
  const glm::dvec3& halfExtent,
  double spacing,
  double radius,
  double tau)
{
  Particles p;
  for (double z = -halfExtent.z; z <= halfExtent.z + 1e-9; z += spacing)
  {
    for (double y = -halfExtent.y; y <= halfExtent.y + 1e-9; y += spacing)
    {
      for (double x = -halfExtent.x; x <= halfExtent.x + 1e-9; x += spacing)
      {
        p.push_back({ glm::vec3(centre + glm::dvec3(x, y, z)),
          float(radius),
          float(tau),
          0.9f,
          glm::vec3(1.0f) });
      }
    }
  }
  return p;
}

/// A cumulus-sized blob (1 km wide, 600 m deep) with its centre at `centre`.
Particles cumulus(const glm::dvec3& centre, double tau = 2.0)
{
  return blob(centre, { 500.0, 500.0, 300.0 }, 100.0, 100.0, tau);
}

Particles shifted(Particles p, const glm::dvec3& offset)
{
  for (glm::vec3& c : p.centre)
  {
    c += glm::vec3(offset);
  }
  return p;
}

const glm::dvec3 ZENITH{ 0.0, 0.0, 1.0 };

} // namespace

TEST(CloudShadowMap, CloudBelowAnotherIsDarkerThanItsNeighbourAndTheUpperOneIsUnaffected)
{
  // Upper cloud at 3 km, one directly below it at 1 km, a neighbour 3 km away at 1 km.
  const std::vector<Particles> clouds{
    cumulus({ 0, 0, 3000 }), cumulus({ 0, 0, 1000 }), cumulus({ 3000, 0, 1000 })
  };
  const CloudShadowMap map(clouds, ZENITH);
  const double upper = map.transmittance(0);
  const double below = map.transmittance(1);
  const double neighbour = map.transmittance(2);
  // The neighbour shares no cell with the others (3 km apart, stencils reach 150 m): exactly 1.
  EXPECT_EQ(neighbour, 1.0);
  // The upper cloud: no self-shadowing, and the cloud below is downstream (its material lies
  // 2 km further along the light; Phi of about -6 standard deviations): 1 within 1e-6.
  EXPECT_NEAR(upper, 1.0, 1e-6);
  // Below a column of about 7 particles of tau 2 (a column tau of order 10): nearly black.
  EXPECT_LT(below, 0.05);
  EXPECT_GE(below, 0.0);
  const glm::dvec3 sun(0.9, 0.8, 0.7);
  EXPECT_LT(map.sunlight(1, sun).x, map.sunlight(2, sun).x);
  EXPECT_EQ(map.sunlight(2, sun), sun);
}

TEST(CloudShadowMap, PointOpticalDepthBelowOneWideParticleIsItsColumn)
{
  // One particle with s = 500 m, tau 3: below its axis the column is tau_k exp(0) = 3; at
  // rho = s it is 3 exp(-1/2). The splat renormalises the truncated square stencil (3 s: mass
  // fraction erf(3/sqrt 2)^2 = 0.9946) and bilinear interpolation between 50 m cells of a
  // Gaussian with s = 500 m errs by about (cell/s)^2/8 = 0.1 %: tolerance 1 %.
  Particles p;
  p.push_back({ glm::vec3(0.0f, 0.0f, 3000.0f), 1000.0f, 3.0f, 0.9f, glm::vec3(1.0f) });
  const std::vector<Particles> clouds{ p };
  CloudShadowMapSettings settings;
  settings.cellSizeM = 50.0;
  const CloudShadowMap map(clouds, ZENITH, settings);
  EXPECT_NEAR(map.opticalDepthToSun({ 0, 0, 0 }), 3.0, 0.03);
  EXPECT_NEAR(map.opticalDepthToSun({ 500, 0, 0 }), 3.0 * std::exp(-0.5), 0.03 * std::exp(-0.5));
  // Above the particle, nothing; at its centre, half of it (the part upstream).
  EXPECT_NEAR(map.opticalDepthToSun({ 0, 0, 10000 }), 0.0, 1e-9);
  EXPECT_NEAR(map.opticalDepthToSun({ 0, 0, 3000 }), 1.5, 0.015);
  // Its own shadow is excluded when asked for.
  EXPECT_EQ(map.opticalDepthToSun({ 0, 0, 0 }, 0), 0.0);
}

TEST(CloudShadowMap, ShadowMovesWithTheSun)
{
  // Sun 45 degrees up towards +x: the shadow of a cloud at 3 km falls 2 km towards -x at 1 km.
  const std::vector<Particles> clouds{
    cumulus({ 0, 0, 3000 }), cumulus({ 0, 0, 1000 }), cumulus({ -2000, 0, 1000 })
  };
  const CloudShadowMap zenith(clouds, ZENITH);
  const CloudShadowMap low(clouds, glm::dvec3(1.0, 0.0, 1.0));
  EXPECT_LT(zenith.transmittance(1), 0.05);
  EXPECT_EQ(zenith.transmittance(2), 1.0);
  EXPECT_LT(low.transmittance(2), 0.05);
  // The one directly below is out of the slanted shadow (the columns are 2 km apart across
  // the beam at 1.4 km separation, far beyond 1 km cloud width): nearly fully lit.
  EXPECT_GT(low.transmittance(1), 0.99);
}

TEST(CloudShadowMap, TransmittanceIsBoundedFiniteAndMonotoneInTheUpstreamTau)
{
  double previous = 1.0;
  for (const double tau : { 0.0, 0.05, 0.2, 0.5, 1.0, 2.0, 5.0, 50.0 })
  {
    std::vector<Particles> clouds{ cumulus({ 0, 0, 3000 }, std::max(tau, 0.0)),
      cumulus({ 200, 0, 1000 }) };
    const CloudShadowMap map(clouds, glm::dvec3(0.1, 0.2, 1.0));
    const double t = map.transmittance(1);
    ASSERT_TRUE(std::isfinite(t));
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 1.0);
    if (tau == 0.0)
    {
      EXPECT_EQ(t, 1.0);
    }
    else
    {
      EXPECT_LT(t, previous) << "tau " << tau;
    }
    previous = t;
    const glm::dvec3 sun(1.0, 0.95, 0.9);
    const glm::dvec3 i0 = map.sunlight(1, sun);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_GE(i0[c], 0.0);
      EXPECT_LE(i0[c], sun[c]);
    }
  }
}

TEST(CloudShadowMap, ExtinctionScaleLetsMoreLightThrough)
{
  const std::vector<Particles> clouds{ cumulus({ 0, 0, 3000 }, 0.3), cumulus({ 0, 0, 1000 }) };
  CloudShadowMapSettings plain;
  CloudShadowMapSettings scaled;
  scaled.extinctionScale = 0.28;
  const CloudShadowMap mapPlain(clouds, ZENITH, plain);
  const CloudShadowMap mapScaled(clouds, ZENITH, scaled);
  EXPECT_GT(mapScaled.transmittance(1), mapPlain.transmittance(1));
  // The point optical depth is linear in the scale (rounding only).
  const double tauPlain = mapPlain.opticalDepthToSun({ 100, 50, 1000 }, 1);
  EXPECT_GT(tauPlain, 0.5);
  EXPECT_NEAR(mapScaled.opticalDepthToSun({ 100, 50, 1000 }, 1), 0.28 * tauPlain, 1e-12);
}

TEST(CloudShadowMap, OvercastSheetAboveCumulusDarkensThemAll)
{
  // A stratus sheet (CloudBuilder: about 8 x 7 km, 0.22-0.38 km thick, core extinction
  // 0.03 / m, so a column optical depth of about 9 away from its thinning outline) with its
  // base at 2500 m, above five cumulus mediocris (base 800 m) within 2 km of its centre, and one
  // cumulus 15 km away in the sun.
  CloudBuildOptions sheetOptions;
  sheetOptions.type = CloudType::Stratus;
  sheetOptions.seed = 7;
  std::vector<Particles> clouds{ shifted(buildCloud(sheetOptions), { 0, 0, 2500 }) };
  const std::vector<glm::dvec3> places{ { 0, 0, 800 },
    { 2000, 0, 800 },
    { -2000, 0, 800 },
    { 0, 2000, 800 },
    { 0, -2000, 800 },
    { 15000, 0, 800 } };
  for (std::size_t i = 0; i < places.size(); ++i)
  {
    CloudBuildOptions options;
    options.type = CloudType::CumulusMediocris;
    options.seed = 100 + i;
    clouds.push_back(shifted(buildCloud(options), places[i]));
  }
  const CloudShadowMap map(clouds, glm::dvec3(0.05, 0.1, 1.0));
  EXPECT_NEAR(map.transmittance(0), 1.0, 1e-6); // the sheet: nothing above it
  for (std::size_t i = 1; i <= 5; ++i)
  {
    // A loose bound on a column of about 9: T < exp(-3).
    EXPECT_LT(map.transmittance(i), std::exp(-3.0)) << "cumulus " << i;
  }
  EXPECT_EQ(map.transmittance(6), 1.0);
}

TEST(CloudShadowMap, HalvingTheCellSizeChangesASmoothCaseByUnderOnePercent)
{
  // Smooth case: a sheet of wide particles (s = 150 m on a 200 m lattice) ending at x = 0, over
  // a cumulus straddling the edge, so the answer depends on where the shadow edge falls.
  // Measured: T = 0.352, 0.381, 0.379, 0.379 at 200, 100, 50, 25 m; 100 -> 50 m changes it by
  // 0.002. The bound 0.01 leaves a factor 5 for platform differences in exp/erfc, none
  // expected; 200 m cells are too coarse for 150 m particles (0.03 off).
  const std::vector<Particles> clouds{
    blob({ -2000, 0, 3000 }, { 2000, 2000, 100 }, 200.0, 300.0, 0.4), cumulus({ 0, 0, 1000 })
  };
  double previous = -1.0;
  for (const double cell : { 200.0, 100.0, 50.0 })
  {
    CloudShadowMapSettings settings;
    settings.cellSizeM = cell;
    const double t = CloudShadowMap(clouds, ZENITH, settings).transmittance(1);
    EXPECT_GT(t, 0.05);
    EXPECT_LT(t, 0.95);
    if (previous >= 0.0)
    {
      // 100 -> 50 m must change T by under 1 % of the unshadowed sunlight.
      if (cell == 50.0)
      {
        EXPECT_LT(std::abs(t - previous), 0.01) << "T " << previous << " -> " << t;
      }
    }
    previous = t;
  }
}

TEST(CloudShadowMap, NoCloudsGivesAnEmptyMap)
{
  const CloudShadowMap map(std::vector<Particles>{}, ZENITH);
  EXPECT_EQ(map.cloudCount(), 0u);
  EXPECT_EQ(map.entryCount(), 0u);
  EXPECT_EQ(map.opticalDepthToSun({ 0, 0, 0 }), 0.0);
  EXPECT_THROW((void)map.transmittance(0), InputError);
}

TEST(CloudShadowMap, OneCloudIsFullyLitAndAnEmptyCloudToo)
{
  const std::vector<Particles> clouds{ cumulus({ 0, 0, 1000 }), Particles{} };
  const CloudShadowMap map(clouds, ZENITH);
  EXPECT_EQ(map.transmittance(0), 1.0);
  EXPECT_EQ(map.transmittance(1), 1.0);
  EXPECT_GT(map.opticalDepthToSun({ 0, 0, 0 }), 1.0);
  EXPECT_EQ(map.opticalDepthToSun({ 0, 0, 0 }, 0), 0.0);
}

TEST(CloudShadowMap, SunBelowTheHorizonLightsFromBelow)
{
  // Light from below (a high cloud after sunset sees the sun under the horizon): the map is
  // geometry only, so now the lower cloud shades the upper one; the sunlight passed in
  // (0 here, as lightForCloud gives for a cloud in the Earth's shadow) makes I_0 zero.
  const std::vector<Particles> clouds{ cumulus({ 0, 0, 3000 }), cumulus({ 0, 0, 1000 }) };
  const CloudShadowMap map(clouds, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_LT(map.transmittance(0), 0.05);
  EXPECT_NEAR(map.transmittance(1), 1.0, 1e-6);
  EXPECT_EQ(map.sunlight(1, glm::dvec3(0.0)), glm::dvec3(0.0));
  // The sun on the horizon: the columns run horizontally, and the two clouds 2 km apart
  // vertically do not shade each other.
  const CloudShadowMap horizon(clouds, glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ(horizon.transmittance(0), 1.0);
  EXPECT_EQ(horizon.transmittance(1), 1.0);
}

TEST(CloudShadowMap, BadInputThrowsInputError)
{
  const std::vector<Particles> clouds{ cumulus({ 0, 0, 1000 }) };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double cell : { 0.0, 0.5, 20000.0, nan, -100.0 })
  {
    CloudShadowMapSettings s;
    s.cellSizeM = cell;
    EXPECT_THROW(CloudShadowMap(clouds, ZENITH, s), InputError) << cell;
  }
  for (const double scale : { 0.0, 1.5, nan, -1.0 })
  {
    CloudShadowMapSettings s;
    s.extinctionScale = scale;
    EXPECT_THROW(CloudShadowMap(clouds, ZENITH, s), InputError) << scale;
  }
  CloudShadowMapSettings noCells;
  noCells.maxCells = 0;
  EXPECT_THROW(CloudShadowMap(clouds, ZENITH, noCells), InputError);
  // Too many cells for the extent: one message naming the remedy.
  const std::vector<Particles> wide{ cumulus({ -50000, 0, 1000 }), cumulus({ 50000, 0, 1000 }) };
  CloudShadowMapSettings fine;
  fine.cellSizeM = 1.0;
  try
  {
    CloudShadowMap(wide, ZENITH, fine);
    ADD_FAILURE() << "expected InputError";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("cellSizeM"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CloudShadowMap(clouds, glm::dvec3(0.0)), InputError);
  EXPECT_THROW(CloudShadowMap(clouds, glm::dvec3(nan, 0.0, 1.0)), InputError);
  // A bad particle: the message names the cloud and the particle.
  std::vector<Particles> bad{ cumulus({ 0, 0, 1000 }), cumulus({ 0, 0, 3000 }) };
  bad[1].radiusM[3] = -1.0f;
  try
  {
    CloudShadowMap(bad, ZENITH);
    ADD_FAILURE() << "expected InputError";
  }
  catch (const InputError& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("error: cloud shadow map: cloud 1: particle 3", 0), 0u) << what;
  }
  const CloudShadowMap map(clouds, ZENITH);
  EXPECT_THROW((void)map.transmittance(1), InputError);
  EXPECT_THROW((void)map.opticalDepthToSun({ 0, 0, 0 }, 5), InputError);
  EXPECT_THROW((void)map.opticalDepthToSun({ nan, 0, 0 }), InputError);
  EXPECT_THROW((void)map.sunlight(0, glm::dvec3(1.0, -0.1, 1.0)), InputError);
  EXPECT_THROW((void)map.cell(map.width(), 0), InputError);
}

TEST(CloudShadowMap, FromInstancesMatchesTheirRenderParticles)
{
  // Cumulus under a stratocumulus layer over the same 4 km circle, as a field's instances. The
  // instance constructor transforms in double on the fly, renderParticles rounds centres to
  // float (under 1 mm here, against 100 m cells): transmittances agree within 1e-5.
  CloudFieldLayer cumulusLayer;
  cumulusLayer.type = CloudType::CumulusMediocris;
  cumulusLayer.coverage = 0.6;
  cumulusLayer.baseMslM = 1000.0;
  cumulusLayer.topMslM = 1800.0;
  cumulusLayer.region = GeoCircle{ 52.0, 4.0, 4000.0 };
  cumulusLayer.seed = 9;
  CloudFieldLayer sheetLayer = cumulusLayer;
  sheetLayer.type = CloudType::Stratocumulus;
  sheetLayer.coverage = 1.0;
  sheetLayer.baseMslM = 2500.0;
  sheetLayer.topMslM = 2900.0;
  sheetLayer.region = GeoCircle{ 52.0, 4.0, 3000.0 };
  const FloatingOrigin origin({ 52.0, 4.0, 1500.0 });
  std::vector<CloudInstance> instances =
    makeCloudInstances(CloudField(sheetLayer).cloudsInRegion(0.0), origin, 3000);
  const std::size_t sheets = instances.size();
  for (CloudInstance& instance :
    makeCloudInstances(CloudField(cumulusLayer).cloudsInRegion(0.0), origin, 500))
  {
    instances.push_back(std::move(instance));
  }
  ASSERT_GE(sheets, 1u);
  ASSERT_GE(instances.size(), sheets + 3);
  std::vector<Particles> render;
  for (const CloudInstance& instance : instances)
  {
    render.push_back(instance.renderParticles());
  }
  const glm::dvec3 sun(0.3, 0.2, 1.0);
  const CloudShadowMap fromInstances(instances, sun);
  const CloudShadowMap fromParticles(render, sun);
  ASSERT_EQ(fromInstances.cloudCount(), instances.size());
  double darkest = 1.0;
  for (std::size_t i = 0; i < instances.size(); ++i)
  {
    EXPECT_NEAR(fromInstances.transmittance(i), fromParticles.transmittance(i), 1e-5) << i;
    darkest = std::min(darkest, fromInstances.transmittance(i));
  }
  EXPECT_LT(darkest, 0.9); // some cumulus is under the sheet: the comparison is not trivial
}
