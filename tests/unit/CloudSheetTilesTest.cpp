// Unit tests of cloudlayer/CloudSheetTiles.h: a stratus sheet's tiles partition its particles
// exactly and bound them; the in-cloud fog (Koschmieder / MOR) is monotone in distance and
// leaves the threshold contrast at the visibility; the path inside the layer; the fog colour and
// the visibility implied by the particles.
#include "cloudlayer/CloudSheetTiles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"

namespace
{
using namespace cloudlayer;

Particles stratus(std::uint64_t seed, std::size_t count)
{
  CloudBuildOptions o;
  o.type = CloudType::Stratus;
  o.seed = seed;
  o.particleCount = count;
  return buildCloud(o);
}
} // namespace

// A stratus (about 8 x 7 km) in 1 km tiles, with the grid at 0 and shifted: every particle in
// exactly one tile, in the ground cell of its centre; each tile's box holds every member's
// sphere (1e-3 m: float centres) and is axis-aligned; tiles sorted by (iy, ix); the number of
// tiles about the sheet's area over T^2 (between 0.6 and 1.3 of it: the outline is rounded).
TEST(CloudSheetTiles, TilesPartitionAndBoundTheParticles)
{
  const Particles p = stratus(3, 20000);
  const OrientedBox sheet = fitBounds(p);
  for (const glm::dvec2 origin : { glm::dvec2(0.0), glm::dvec2(317.0, -123.0) })
  {
    const double t = DEFAULT_SHEET_TILE_SIZE_M;
    const std::vector<SheetTile> tiles = tileSheet(p, t, origin);
    std::vector<int> seen(p.size(), 0);
    for (std::size_t k = 0; k < tiles.size(); ++k)
    {
      const SheetTile& tile = tiles[k];
      ASSERT_FALSE(tile.particles.empty());
      if (k > 0)
      {
        EXPECT_LT(
          std::make_pair(tiles[k - 1].iy, tiles[k - 1].ix), std::make_pair(tile.iy, tile.ix));
      }
      EXPECT_TRUE(std::is_sorted(tile.particles.begin(), tile.particles.end()));
      EXPECT_EQ(tile.bounds.axes, glm::dmat3(1.0));
      for (std::uint32_t i : tile.particles)
      {
        ++seen[i];
        const glm::dvec3 c(p.centre[i]);
        EXPECT_EQ(int(std::floor((c.x - origin.x) / t)), tile.ix);
        EXPECT_EQ(int(std::floor((c.y - origin.y) / t)), tile.iy);
        const glm::dvec3 q = glm::abs(c - tile.bounds.centre) + glm::dvec3(p.radiusM[i]);
        EXPECT_LE(q.x, tile.bounds.halfExtentsM.x + 1e-3);
        EXPECT_LE(q.y, tile.bounds.halfExtentsM.y + 1e-3);
        EXPECT_LE(q.z, tile.bounds.halfExtentsM.z + 1e-3);
      }
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
    const double area = 4.0 * sheet.halfExtentsM.x * sheet.halfExtentsM.y;
    std::cout << "stratus " << 2 * sheet.halfExtentsM.x / 1000 << " x "
              << 2 * sheet.halfExtentsM.y / 1000 << " km: " << tiles.size() << " tiles of 1 km\n";
    EXPECT_GT(double(tiles.size()), 0.6 * area / (t * t));
    EXPECT_LT(double(tiles.size()), 1.3 * area / (t * t) + 20.0);
    // tileParticles gives the tile's particles in order.
    const Particles first = tileParticles(p, tiles[0]);
    ASSERT_EQ(first.size(), tiles[0].particles.size());
    EXPECT_EQ(first.centre[0], p.centre[tiles[0].particles[0]]);
  }
  // Smaller tiles: more of them, still a partition.
  const std::vector<SheetTile> fine = tileSheet(p, 250.0);
  std::size_t total = 0;
  for (const SheetTile& tile : fine)
  {
    total += tile.particles.size();
  }
  EXPECT_EQ(total, p.size());
  EXPECT_GT(fine.size(), 8 * tileSheet(p).size());
}

// The header's claim for the default tile size: a camera anywhere over or in the sheet (a 50 m
// grid of places at three heights across the layer) is within the switch distance plus
// hysteresis (250 m) of at most 4 tiles' bounds, so at most 2 x 2 tiles are splats.
TEST(CloudSheetTiles, AtMostFourTilesNearTheCamera)
{
  const Particles p = stratus(4, 20000);
  const std::vector<SheetTile> tiles = tileSheet(p);
  const OrientedBox sheet = fitBounds(p);
  int most = 0;
  for (double x = -4500.0; x <= 4500.0; x += 50.0)
  {
    for (double y = -4500.0; y <= 4500.0; y += 50.0)
    {
      for (double z : { sheet.centre.z - sheet.halfExtentsM.z,
             sheet.centre.z,
             sheet.centre.z + sheet.halfExtentsM.z })
      {
        int near = 0;
        for (const SheetTile& tile : tiles)
        {
          near += tile.bounds.signedDistance({ x, y, z }) <= 250.0 ? 1 : 0;
        }
        most = std::max(most, near);
      }
    }
  }
  EXPECT_LE(most, 4);
  EXPECT_GE(most, 4); // at a tile corner inside the sheet all four are near
}

// A tile's bounds carried by a rigid motion (30 degrees about z and a shift, as a
// CloudRenderTransform does) still hold the moved particles' spheres (1e-3 m: float centres),
// and the signed distance of a moved point to the moved box is the original's (1e-9 m).
TEST(CloudSheetTiles, BoundsMoveWithTheCloud)
{
  const Particles p = stratus(2, 5000);
  const std::vector<SheetTile> tiles = tileSheet(p);
  const double a = 30.0 * M_PI / 180.0;
  glm::dmat3 r(1.0);
  r[0] = glm::dvec3(std::cos(a), std::sin(a), 0.0);
  r[1] = glm::dvec3(-std::sin(a), std::cos(a), 0.0);
  const glm::dvec3 t(12000.0, -3000.0, 1500.0);
  for (const SheetTile& tile : tiles)
  {
    const OrientedBox moved = rigidlyMoved(tile.bounds, r, t);
    for (std::uint32_t i : tile.particles)
    {
      const glm::dvec3 c = r * glm::dvec3(p.centre[i]) + t;
      EXPECT_LE(moved.signedDistance(c), -double(p.radiusM[i]) + 1e-3);
    }
    const glm::dvec3 q(100.0, 200.0, 300.0);
    EXPECT_NEAR(moved.signedDistance(r * q + t), tile.bounds.signedDistance(q), 1e-9);
  }
}

// The fog: T(d) = exp(-beta d) strictly decreasing in d (the fog factor increasing), T(0) = 1;
// at d = V the contrast left is the threshold: 5 % with the MOR default (beta = 2.996 / V) and
// 2 % with Koschmieder's (3.912 / V), to 1e-12.
TEST(CloudSheetTiles, FogIsMonotoneAndLeavesTheThresholdContrastAtTheVisibility)
{
  for (double v : { 30.0, 100.0, 400.0 })
  {
    const double mor = extinctionForVisibility(v);
    const double kos = extinctionForVisibility(v, KOSCHMIEDER_CONTRAST_THRESHOLD);
    EXPECT_NEAR(mor * v, 2.995732, 1e-6);
    EXPECT_NEAR(kos * v, 3.912023, 1e-6);
    EXPECT_NEAR(fogTransmittance(v, mor), 0.05, 1e-12);
    EXPECT_NEAR(fogTransmittance(v, kos), 0.02, 1e-12);
    EXPECT_EQ(fogTransmittance(0.0, mor), 1.0);
    double previous = 2.0;
    for (double d = 0.0; d <= 5.0 * v; d += v / 50.0)
    {
      const double t = fogTransmittance(d, mor);
      EXPECT_LT(t, previous);
      previous = t;
    }
  }
  // Contrast, as the definition has it: a black object against the fog colour (the horizon
  // sky inside a cloud) at d keeps contrast |L - L_fog| / L_fog = T.
  const SheetLayerBand band{ 1000.0, 1400.0, 120.0 };
  const SheetFog fog = sheetFog(1200.0, band, glm::dvec3(0.8, 0.85, 0.9));
  ASSERT_TRUE(fog.active);
  const glm::dvec3 black = applySheetFog(glm::dvec3(0.0), fog, band, 1200.0, 0.0, 120.0);
  EXPECT_NEAR(std::abs(black.x - 0.8) / 0.8, 0.05, 1e-12);
}

// The path inside [base, top]: horizontal inside the layer is all of it; looking up from inside,
// (top - z) / dz; from below through the whole layer, thickness / dz; above the layer looking
// down short of it, 0. Fog is applied only while the camera is inside; outside, the radiance is
// unchanged.
TEST(CloudSheetTiles, PathInsideTheLayerAndWhenFogApplies)
{
  const SheetLayerBand band{ 1000.0, 1400.0, 120.0 };
  EXPECT_DOUBLE_EQ(inLayerPathLengthM(1200.0, 0.0, 5000.0, band), 5000.0);
  EXPECT_NEAR(inLayerPathLengthM(1200.0, 0.5, 5000.0, band), 400.0, 1e-9);
  EXPECT_NEAR(inLayerPathLengthM(1200.0, -1.0, 100.0, band), 100.0, 1e-9);
  EXPECT_NEAR(inLayerPathLengthM(500.0, 0.8, 5000.0, band), 500.0, 1e-9);
  EXPECT_EQ(inLayerPathLengthM(2000.0, -0.5, 1000.0, band), 0.0);
  EXPECT_EQ(inLayerPathLengthM(2000.0, 0.0, 1000.0, band), 0.0);
  EXPECT_TRUE(cameraInsideLayer(1000.0, band));
  EXPECT_TRUE(cameraInsideLayer(1400.0, band));
  EXPECT_FALSE(cameraInsideLayer(1400.5, band));
  const SheetFog outside = sheetFog(2000.0, band, glm::dvec3(1.0));
  EXPECT_FALSE(outside.active);
  EXPECT_EQ(applySheetFog(glm::dvec3(0.3), outside, band, 2000.0, -0.5, 3000.0), glm::dvec3(0.3));
  // Inside at 1,200 m, looking up (dz 0.5) and out of the layer: only the path to the top,
  // 200 / 0.5 = 400 m, is fogged, so a black surface far above shows 1 - T(400 m) of fog.
  const SheetFog inside = sheetFog(1200.0, band, glm::dvec3(1.0));
  const glm::dvec3 up = applySheetFog(glm::dvec3(0.0), inside, band, 1200.0, 0.5, 1e5);
  EXPECT_NEAR(1.0 - up.x, fogTransmittance(400.0, inside.extinctionPerM), 1e-12);
}

// The fog colour: sum S_k / sum (1 - T_k). Particles with equal S_k / (1 - T_k) = L give L
// whatever their opacities (1e-6 relative: float sources); a subset by index; errors.
TEST(CloudSheetTiles, FogColourIsTheSourcePerOpacity)
{
  Particles p;
  std::vector<glm::vec3> s;
  Random rng(5);
  const glm::dvec3 l(0.4, 0.5, 0.7);
  for (int i = 0; i < 100; ++i)
  {
    Particle q;
    q.tau = float(rng.uniform(0.05, 8.0));
    p.push_back(q);
    s.push_back(glm::vec3(l * -std::expm1(-double(q.tau))));
  }
  const glm::dvec3 c = sheetFogColour(p, s);
  EXPECT_NEAR(c.y, 0.5, 1e-6);
  EXPECT_NEAR(c.z, 0.7, 1e-6);
  const std::vector<std::uint32_t> some = { 3, 7, 9 };
  EXPECT_NEAR(sheetFogColour(p, s, some).x, 0.4, 1e-6);
  EXPECT_THROW(sheetFogColour(p, std::span<const glm::vec3>(s).first(10)), InputError);
}

// The extinction the particles imply, against the density field itself: a lattice of equal
// particles (spacing 20 m, r 30 m, tau 0.5) whose cells tile a 400 x 400 x 200 m box exactly;
// the mean of cloudDensity over 400 random points well inside (80 m from every face: beyond 5 s)
// matches sum tau 2 pi s^2 / V within 1 % (the lattice's ripple is 2 exp(-2 pi^2 (s/a)^2) = 3e-5
// at s = 0.75 of the spacing, and the field beyond 5 s of the edge misses under 1e-6 of it;
// 1 % is a round margin). A CloudBuilder stratus implies an in-cloud visibility of tens to a
// few hundred metres (its core extinction 0.03 / m gives 100 m; the mean over its box is
// thinner).
TEST(CloudSheetTiles, VisibilityFromTheParticles)
{
  Particles p;
  for (double x = -190.0; x <= 190.0; x += 20.0)
    for (double y = -190.0; y <= 190.0; y += 20.0)
      for (double z = -90.0; z <= 90.0; z += 20.0)
      {
        p.push_back(
          Particle{ glm::vec3(float(x), float(y), float(z)), 30.0f, 0.5f, 0.9f, glm::vec3(1.0f) });
      }
  OrientedBox box;
  box.halfExtentsM = glm::dvec3(200.0, 200.0, 100.0);
  const double beta = meanExtinctionPerM(p, box);
  Random rng(9);
  double sum = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
  {
    sum += cloudDensity(
      p, { rng.uniform(-120.0, 120.0), rng.uniform(-120.0, 120.0), rng.uniform(-20.0, 20.0) });
  }
  EXPECT_NEAR(sum / n, beta, 0.01 * beta);
  EXPECT_NEAR(inCloudVisibilityM(p, box), 2.995732 / beta, 1e-6 / beta);

  const Particles st = stratus(1, 20000);
  const double v = inCloudVisibilityM(st, fitBounds(st));
  std::cout << "stratus (seed 1, 20k particles): in-cloud visibility implied " << v << " m\n";
  EXPECT_GT(v, 30.0);
  EXPECT_LT(v, 500.0);
  OrientedBox flat;
  EXPECT_THROW(meanExtinctionPerM(p, flat), InputError);
}

TEST(CloudSheetTiles, BadInputThrowsOneClearLine)
{
  const Particles p = stratus(1, 500);
  try
  {
    tileSheet(p, 5.0);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(e.what(), "error: sheet tiles: tile size: expected metres in [10, 1e6], found 5");
  }
  EXPECT_THROW(tileSheet(p, 1000.0, glm::dvec2(NAN, 0.0)), InputError);
  EXPECT_THROW(sheetFog(0.0, { 100.0, 50.0, 100.0 }, glm::dvec3(1.0)), InputError);
  EXPECT_THROW(sheetFog(0.0, { 0.0, 50.0, 0.0 }, glm::dvec3(1.0)), InputError);
  EXPECT_THROW(extinctionForVisibility(100.0, 1.0), InputError);
  EXPECT_THROW(extinctionForVisibility(-1.0), InputError);
}

// cameraInSheet: inside the band and over a tile's footprint; beside the sheet at the same height,
// or over it but above the band, not; the band's edges count as inside (cameraInsideLayer).
TEST(CloudSheetTiles, CameraInSheetNeedsBandAndFootprint)
{
  const Particles p = stratus(5, 6000);
  const std::vector<SheetTile> tiles = tileSheet(p);
  std::vector<OrientedBox> boxes;
  for (const SheetTile& t : tiles)
  {
    boxes.push_back(t.bounds);
  }
  const OrientedBox sheet = fitBounds(p);
  SheetLayerBand band;
  band.baseM = sheet.centre.z - sheet.halfExtentsM.z;
  band.topM = sheet.centre.z + sheet.halfExtentsM.z;
  band.inCloudVisibilityM = 150.0;
  const glm::dvec3 mid(sheet.centre.x, sheet.centre.y, 0.5 * (band.baseM + band.topM));
  EXPECT_TRUE(cameraInSheet(mid, band, boxes));
  EXPECT_TRUE(cameraInSheet({ mid.x, mid.y, band.baseM }, band, boxes));
  EXPECT_TRUE(cameraInSheet({ mid.x, mid.y, band.topM }, band, boxes));
  EXPECT_FALSE(cameraInSheet({ mid.x, mid.y, band.topM + 1.0 }, band, boxes));
  EXPECT_FALSE(cameraInSheet({ mid.x, mid.y, band.baseM - 1.0 }, band, boxes));
  // 20 km east of the sheet (about 8 km long): level with the band, beside the sheet.
  EXPECT_FALSE(cameraInSheet({ mid.x + 20000.0, mid.y, mid.z }, band, boxes));
  EXPECT_FALSE(cameraInSheet(mid, band, {}));
  SheetLayerBand bad = band;
  bad.topM = bad.baseM;
  EXPECT_THROW(cameraInSheet(mid, bad, boxes), InputError);
}

// sheetLayerBandOf: the centres' height range (every centre in it, the extremes on its edges),
// inside fitBounds' z range (which holds the spheres: wider by at least the smallest radius at
// each side, here more than 50 m); the visibility inCloudVisibilityM over fitBounds, exactly.
TEST(CloudSheetTiles, SheetLayerBandOfTheParticles)
{
  const Particles p = stratus(6, 4000);
  const SheetLayerBand band = sheetLayerBandOf(p);
  double lo = 1e30, hi = -1e30;
  for (const glm::vec3& c : p.centre)
  {
    lo = std::min(lo, double(c.z));
    hi = std::max(hi, double(c.z));
  }
  EXPECT_EQ(band.baseM, lo);
  EXPECT_EQ(band.topM, hi);
  const OrientedBox box = fitBounds(p);
  EXPECT_GT(band.baseM, box.centre.z - box.halfExtentsM.z + 50.0);
  EXPECT_LT(band.topM, box.centre.z + box.halfExtentsM.z - 50.0);
  EXPECT_EQ(band.inCloudVisibilityM, inCloudVisibilityM(p, box));
  std::cout << "stratus band " << band.baseM << " to " << band.topM << " m (bounds "
            << box.centre.z - box.halfExtentsM.z << " to " << box.centre.z + box.halfExtentsM.z
            << "), visibility " << band.inCloudVisibilityM << " m\n";
  EXPECT_THROW(sheetLayerBandOf(Particles{}), InputError);
  Particles flat;
  flat.push_back(p[0]);
  EXPECT_THROW(sheetLayerBandOf(flat), InputError);
}

// sheetTileSizeM: a dense stratus (20,000 particles, about 300 a 1 km tile) keeps 1 km; a sparse
// one (600, about 9 a 1 km tile) gets a doubled size at which the tiles hold at least 25 on
// average, while at half that size they do not; a single particle is one tile at 1 km.
TEST(CloudSheetTiles, TileSizeGrowsForSparseSheets)
{
  EXPECT_EQ(sheetTileSizeM(stratus(3, 20000)), DEFAULT_SHEET_TILE_SIZE_M);
  const Particles sparse = stratus(3, 600);
  const double t = sheetTileSizeM(sparse);
  EXPECT_GE(t, 2.0 * DEFAULT_SHEET_TILE_SIZE_M);
  const double mean = double(sparse.size()) / double(tileSheet(sparse, t).size());
  const double meanHalf = double(sparse.size()) / double(tileSheet(sparse, 0.5 * t).size());
  EXPECT_GE(mean, DEFAULT_MIN_PARTICLES_PER_TILE);
  EXPECT_LT(meanHalf, DEFAULT_MIN_PARTICLES_PER_TILE);
  std::cout << "600-particle stratus: tiles of " << t << " m, " << mean << " particles each ("
            << meanHalf << " at " << 0.5 * t << " m)\n";
  Particles one;
  one.push_back(sparse[0]);
  EXPECT_EQ(sheetTileSizeM(one), DEFAULT_SHEET_TILE_SIZE_M);
  EXPECT_THROW(sheetTileSizeM(sparse, 0.0), InputError);
  EXPECT_THROW(sheetTileSizeM(sparse, 25.0, 1.0), InputError);
  EXPECT_THROW(sheetTileSizeM(Particles{}), InputError);
}
