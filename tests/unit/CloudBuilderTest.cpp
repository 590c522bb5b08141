// Unit tests of cloudlayer/CloudBuilder.h and cloudlayer/Random.h: determinism (bit-identical
// builds, a reference sequence and golden hashes), particle counts, shapes and sizes like real
// clouds per type, valid particles, the scale options and their errors.
#include "ParticleComparison.h"
#include "cloudlayer/CloudBuilder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cloudlayer/Random.h"

namespace cloudlayer
{
void PrintTo(CloudType type, std::ostream* os)
{
  *os << cloudTypeName(type);
}
} // namespace cloudlayer

namespace
{

using cloudlayer::ALL_CLOUD_TYPES;
using cloudlayer::buildCloud;
using cloudlayer::CloudBuildOptions;
using cloudlayer::CloudType;
using cloudlayer::Particles;
using cloudlayer::Random;

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double INF = std::numeric_limits<double>::infinity();

Particles build(CloudType type, std::uint64_t seed = 1, std::size_t count = 0)
{
  CloudBuildOptions o;
  o.type = type;
  o.seed = seed;
  o.particleCount = count;
  return buildCloud(o);
}

using particle_comparison::identical;
using particle_comparison::sameBytes;

// FNV-1a over every byte of the particle arrays.
std::uint64_t hashParticles(const Particles& p)
{
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto add = [&h](const void* data, std::size_t bytes)
  {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i)
    {
      h = (h ^ b[i]) * 0x100000001b3ull;
    }
  };
  add(p.centre.data(), p.centre.size() * sizeof(glm::vec3));
  add(p.radiusM.data(), p.radiusM.size() * sizeof(float));
  add(p.tau.data(), p.tau.size() * sizeof(float));
  add(p.albedo.data(), p.albedo.size() * sizeof(float));
  add(p.colour.data(), p.colour.size() * sizeof(glm::vec3));
  return h;
}

// Extents (metres) of a cloud: from fitBounds, the box axis nearest to z taken as height and
// the other two sorted (width >= depth); and the axis-aligned box of the particle spheres.
struct Extents
{
  double widthM = 0.0;
  double depthM = 0.0;
  double heightM = 0.0;
  glm::dvec3 lo{ 0.0 };
  glm::dvec3 hi{ 0.0 };
  double aabbHeightM() const { return hi.z - lo.z; }
  double aabbWidthM() const { return std::max(hi.x - lo.x, hi.y - lo.y); }
};

Extents extentsOf(const Particles& p)
{
  const cloudlayer::OrientedBox box = cloudlayer::fitBounds(p);
  int up = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(box.axes[k].z) > std::abs(box.axes[up].z))
    {
      up = k;
    }
  }
  Extents e;
  e.heightM = 2.0 * box.halfExtentsM[up];
  const double a = 2.0 * box.halfExtentsM[(up + 1) % 3];
  const double b = 2.0 * box.halfExtentsM[(up + 2) % 3];
  e.widthM = std::max(a, b);
  e.depthM = std::min(a, b);
  e.lo = glm::dvec3(INF);
  e.hi = glm::dvec3(-INF);
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    e.lo = glm::min(e.lo, glm::dvec3(p.centre[i]) - double(p.radiusM[i]));
    e.hi = glm::max(e.hi, glm::dvec3(p.centre[i]) + double(p.radiusM[i]));
  }
  return e;
}

// ---- Random ---------------------------------------------------------------------------------

TEST(CloudBuilderRandom, SplitMix64ReferenceSequence)
{
  // The published SplitMix64 outputs for seed 0: the same bits on every platform.
  Random rng(0);
  EXPECT_EQ(rng.nextU64(), 0xe220a8397b1dcdafull);
  EXPECT_EQ(rng.nextU64(), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(rng.nextU64(), 0x06c45d188009454full);
}

TEST(CloudBuilderRandom, TransformsStayInRangeWithTheRightMoments)
{
  Random rng(42);
  const int n = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  double uniformSum = 0.0;
  std::uint64_t counts[7] = {};
  for (int i = 0; i < n; ++i)
  {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    uniformSum += u;
    const double g = rng.normal();
    ASSERT_LE(std::abs(g), 2.0 * std::sqrt(3.0));
    sum += g;
    sum2 += g * g;
    const std::uint64_t k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
    double c = 0.0;
    double s = 0.0;
    rng.unitCircle(c, s);
    ASSERT_NEAR(c * c + s * s, 1.0, 1e-12);
  }
  EXPECT_NEAR(uniformSum / n, 0.5, 0.005);
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  for (const std::uint64_t c : counts)
  {
    EXPECT_NEAR(double(c) / n, 1.0 / 7.0, 0.005);
  }
  EXPECT_EQ(rng.below(0), 0u);
  EXPECT_EQ(rng.below(1), 0u);
}

TEST(CloudBuilderRandom, StreamsAreIndependentAndRepeatable)
{
  Random a = Random::stream(5, 1);
  Random b = Random::stream(5, 1);
  Random c = Random::stream(5, 2);
  Random d = Random::stream(6, 1);
  const std::uint64_t first = a.nextU64();
  EXPECT_EQ(first, b.nextU64());
  EXPECT_NE(first, c.nextU64());
  EXPECT_NE(first, d.nextU64());
}

// ---- every type -----------------------------------------------------------------------------

class CloudBuilderEveryType : public testing::TestWithParam<CloudType>
{
};

INSTANTIATE_TEST_SUITE_P(CloudBuilder,
  CloudBuilderEveryType,
  testing::ValuesIn(ALL_CLOUD_TYPES),
  [](const testing::TestParamInfo<CloudType>& param)
  { return std::string(cloudlayer::cloudTypeName(param.param)); });

TEST_P(CloudBuilderEveryType, DefaultsGiveValidWhiteParticlesOfTheDefaultCount)
{
  const Particles p = build(GetParam());
  ASSERT_EQ(p.size(), cloudlayer::defaultParticleCount(GetParam()));
  EXPECT_NO_THROW(cloudlayer::validateParticles(p));
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    ASSERT_EQ(p.colour[i], glm::vec3(1.0f)) << i;
    ASSERT_GE(p.albedo[i], 0.9f) << i;
    ASSERT_LE(p.albedo[i], 0.995f) << i;
    ASSERT_GT(p.tau[i], 0.0f) << i;
  }
  const auto [rMin, rMax] = std::minmax_element(p.radiusM.begin(), p.radiusM.end());
  EXPECT_GT(*rMax, 1.8f * *rMin) << "particles of varying size";
  const auto [tMin, tMax] = std::minmax_element(p.tau.begin(), p.tau.end());
  EXPECT_GT(*tMax, 3.0f * *tMin) << "particles of varying density";
}

TEST_P(CloudBuilderEveryType, SameOptionsGiveBitIdenticalParticles)
{
  CloudBuildOptions o;
  o.type = GetParam();
  o.seed = 12345;
  o.sizeScale = 1.5;
  o.densityScale = 0.7;
  o.particleSizeScale = 1.2;
  o.particleCount = 3000;
  EXPECT_TRUE(identical(buildCloud(o), buildCloud(o)));
}

TEST_P(CloudBuilderEveryType, DifferentSeedsGiveDifferentClouds)
{
  const Particles a = build(GetParam(), 1, 2000);
  const Particles b = build(GetParam(), 2, 2000);
  EXPECT_FALSE(sameBytes(a.centre, b.centre));
  EXPECT_FALSE(sameBytes(a.radiusM, b.radiusM));
  EXPECT_FALSE(sameBytes(a.tau, b.tau));
}

TEST_P(CloudBuilderEveryType, ParticleCountIsHonouredExactly)
{
  for (const std::size_t n :
    { std::size_t(1), std::size_t(2), std::size_t(17), std::size_t(999), std::size_t(5001) })
  {
    const Particles p = build(GetParam(), 3, n);
    ASSERT_EQ(p.size(), n);
    EXPECT_NO_THROW(cloudlayer::validateParticles(p)) << n;
  }
}

TEST_P(CloudBuilderEveryType, MoreParticlesKeepTheShapeAndTheOpticalMass)
{
  // The count changes the sampling, not the cloud: the extents and the volume integral of the
  // density (sum of tau_k 2 pi s_k^2) stay about the same.
  const auto opticalMass = [](const Particles& p)
  {
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      const double s = 0.5 * double(p.radiusM[i]);
      sum += double(p.tau[i]) * 2.0 * M_PI * s * s;
    }
    return sum;
  };
  const Particles few = build(GetParam(), 9, 4000);
  const Particles many = build(GetParam(), 9, 16000);
  EXPECT_NEAR(opticalMass(many) / opticalMass(few), 1.0, 0.1);
  const Extents a = extentsOf(few);
  const Extents b = extentsOf(many);
  EXPECT_NEAR(b.aabbWidthM() / a.aabbWidthM(), 1.0, 0.1);
  EXPECT_NEAR(b.aabbHeightM() / a.aabbHeightM(), 1.0, 0.25);
}

TEST_P(CloudBuilderEveryType, ScalesApply)
{
  CloudBuildOptions o;
  o.type = GetParam();
  o.seed = 4;
  o.particleCount = 1500;
  const Particles base = buildCloud(o);

  CloudBuildOptions dense = o;
  dense.densityScale = 3.0;
  const Particles d = buildCloud(dense);
  EXPECT_TRUE(sameBytes(d.centre, base.centre));
  EXPECT_TRUE(sameBytes(d.radiusM, base.radiusM));
  CloudBuildOptions big = o;
  big.particleSizeScale = 0.5;
  const Particles r = buildCloud(big);
  EXPECT_TRUE(sameBytes(r.centre, base.centre));
  EXPECT_TRUE(sameBytes(r.tau, base.tau));
  CloudBuildOptions large = o;
  large.sizeScale = 2.0;
  const Particles s = buildCloud(large);
  for (std::size_t i = 0; i < base.size(); ++i)
  {
    ASSERT_NEAR(d.tau[i] / base.tau[i], 3.0f, 3e-6f) << i;
    ASSERT_NEAR(r.radiusM[i] / base.radiusM[i], 0.5f, 1e-6f) << i;
    // sizeScale: a bigger cloud of the same air: positions and radii double, and so does every
    // tau, so that the extinction per metre stays the same.
    ASSERT_NEAR(s.radiusM[i] / base.radiusM[i], 2.0f, 4e-6f) << i;
    ASSERT_NEAR(s.tau[i] / base.tau[i], 2.0f, 0.02f) << i;
    for (int a = 0; a < 3; ++a)
    {
      ASSERT_NEAR(
        s.centre[i][a], 2.0f * base.centre[i][a], 4e-6f * std::abs(base.centre[i][a]) + 1e-3f)
        << i;
    }
  }
  // The extreme scales still give valid particles.
  for (const double scale : { 1e-3, 100.0 })
  {
    CloudBuildOptions x = o;
    x.sizeScale = scale;
    x.densityScale = scale;
    x.particleSizeScale = scale;
    EXPECT_NO_THROW(cloudlayer::validateParticles(buildCloud(x))) << scale;
  }
}

// ---- shapes and sizes like real clouds --------------------------------------------------------

struct SizeCase
{
  CloudType type;
  double widthLoM, widthHiM;   ///< fitBounds, the larger horizontal extent
  double heightLoM, heightHiM; ///< the axis-aligned height of the particle spheres
  double minWidthPerHeight;    ///< width / height at least
  double maxWidthPerHeight;
};

void PrintTo(const SizeCase& c, std::ostream* os)
{
  *os << cloudlayer::cloudTypeName(c.type);
}

class CloudBuilderSizes : public testing::TestWithParam<SizeCase>
{
};

// Sizes from meteorology (WMO Cloud Atlas; Houze, Cloud Dynamics), with some room for the
// particles' own radius at the rim.
const SizeCase SIZE_CASES[] = {
  { CloudType::CumulusHumilis, 500.0, 1200.0, 200.0, 600.0, 1.4, 5.0 },       // wider than tall
  { CloudType::CumulusMediocris, 600.0, 1500.0, 600.0, 1500.0, 0.7, 1.6 },    // about as tall
  { CloudType::CumulusCongestus, 1000.0, 3000.0, 2000.0, 4200.0, 0.3, 0.95 }, // towering
  { CloudType::Cumulonimbus, 6000.0, 20000.0, 8000.0, 13000.0, 0.5, 2.5 },    // anvil wider
  { CloudType::Stratocumulus, 3000.0, 7500.0, 150.0, 700.0, 6.0, 40.0 },      // a layer
  { CloudType::Stratus, 5000.0, 11000.0, 150.0, 700.0, 12.0, 60.0 },          // a sheet
  { CloudType::Altocumulus, 1500.0, 4500.0, 60.0, 400.0, 6.0, 60.0 },         // a thin patch
  { CloudType::Cirrus, 3000.0, 10000.0, 300.0, 1500.0, 3.0, 30.0 },           // streaks
};

INSTANTIATE_TEST_SUITE_P(CloudBuilder,
  CloudBuilderSizes,
  testing::ValuesIn(SIZE_CASES),
  [](const testing::TestParamInfo<SizeCase>& param)
  { return std::string(cloudlayer::cloudTypeName(param.param.type)); });

TEST_P(CloudBuilderSizes, ExtentsLikeRealClouds)
{
  const SizeCase& c = GetParam();
  for (const std::uint64_t seed : { 1u, 2u, 3u })
  {
    const Extents e = extentsOf(build(c.type, seed));
    const double height = e.aabbHeightM();
    EXPECT_GE(e.widthM, c.widthLoM) << "seed " << seed;
    EXPECT_LE(e.widthM, c.widthHiM) << "seed " << seed;
    EXPECT_GE(height, c.heightLoM) << "seed " << seed;
    EXPECT_LE(height, c.heightHiM) << "seed " << seed;
    EXPECT_GE(e.widthM / height, c.minWidthPerHeight) << "seed " << seed;
    EXPECT_LE(e.widthM / height, c.maxWidthPerHeight) << "seed " << seed;
  }
}

TEST(CloudBuilderShapes, CumuliformCloudsHaveAFlatBaseAtZeroUnderTheOrigin)
{
  for (const CloudType type : { CloudType::CumulusHumilis,
         CloudType::CumulusMediocris,
         CloudType::CumulusCongestus,
         CloudType::Cumulonimbus })
  {
    const Particles p = build(type, 5);
    const Extents e = extentsOf(p);
    float lowest = INFINITY;
    glm::dvec2 baseCentre(0.0);
    int baseCount = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      // No Gaussian's s reaches below the base: z >= s = r / 2.
      ASSERT_GE(p.centre[i].z, 0.5f * p.radiusM[i] * (1.0f - 1e-6f)) << cloudTypeName(type);
      lowest = std::min(lowest, p.centre[i].z);
      if (p.centre[i].z < 0.05 * e.aabbHeightM())
      {
        baseCentre += glm::dvec2(p.centre[i].x, p.centre[i].y);
        ++baseCount;
      }
    }
    EXPECT_LT(lowest, 0.02 * e.aabbHeightM()) << cloudTypeName(type);
    // A flat base: many particles sit in the lowest 5% of the height...
    EXPECT_GT(baseCount, int(p.size() / 50)) << cloudTypeName(type);
    // ... centred under the origin.
    baseCentre /= double(baseCount);
    EXPECT_LT(glm::length(baseCentre), 0.15 * e.widthM) << cloudTypeName(type);
  }
}

TEST(CloudBuilderShapes, DenserAndLargerInTheCoreThanAtTheEdges)
{
  for (const CloudType type : { CloudType::CumulusHumilis,
         CloudType::CumulusMediocris,
         CloudType::CumulusCongestus,
         CloudType::Stratocumulus,
         CloudType::Altocumulus })
  {
    const Particles p = build(type, 6);
    // The densest fifth of the particles (the core) are also larger than the thinnest fifth
    // (the edges).
    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      order[i] = i;
    }
    std::sort(order.begin(),
      order.end(),
      [&p](std::size_t a, std::size_t b) { return p.tau[a] < p.tau[b]; });
    const std::size_t fifth = p.size() / 5;
    double thinRadius = 0.0;
    double denseRadius = 0.0;
    for (std::size_t k = 0; k < fifth; ++k)
    {
      thinRadius += p.radiusM[order[k]];
      denseRadius += p.radiusM[order[order.size() - 1 - k]];
    }
    EXPECT_GT(denseRadius, 1.1 * thinRadius) << cloudTypeName(type);
  }
  // And for a cumulus, tau falls from the middle of the body to its rim.
  const Particles p = build(CloudType::CumulusMediocris, 6);
  const Extents e = extentsOf(p);
  const glm::dvec3 middle(0.0, 0.0, 0.45 * e.aabbHeightM());
  double innerTau = 0.0;
  double outerTau = 0.0;
  int inner = 0;
  int outer = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const double d = glm::length(glm::dvec3(p.centre[i]) - middle) / (0.5 * e.depthM);
    if (d < 0.4)
    {
      innerTau += p.tau[i];
      ++inner;
    }
    else if (d > 0.9)
    {
      outerTau += p.tau[i];
      ++outer;
    }
  }
  ASSERT_GT(inner, 0);
  ASSERT_GT(outer, 0);
  EXPECT_GT(innerTau / inner, 1.5 * outerTau / outer);
}

TEST(CloudBuilderShapes, OpticalThicknessLikeRealClouds)
{
  // The volume-averaged extinction (sum of tau_k 2 pi s_k^2 over the envelope's volume) is
  // a real cloud's: tens per kilometre for water clouds, well under one per kilometre for
  // cirrus. Measured here as the mean optical depth per particle-size column: cirrus is thin.
  const auto meanTau = [](const Particles& p)
  {
    double sum = 0.0;
    for (const float t : p.tau)
    {
      sum += t;
    }
    return sum / double(p.size());
  };
  EXPECT_LT(meanTau(build(CloudType::Cirrus)), 0.05);
  EXPECT_GT(meanTau(build(CloudType::CumulusMediocris)), 0.1);
  EXPECT_LT(meanTau(build(CloudType::CumulusMediocris)), 3.0);
  // A vertical column through a stratus sheet: optical depth of several, as observed (5-30).
  const Particles st = build(CloudType::Stratus, 1);
  Particles near; // the particles that reach the column at x = y = 0
  for (std::size_t i = 0; i < st.size(); ++i)
  {
    if (glm::length(glm::dvec2(st.centre[i].x, st.centre[i].y)) < 3.0 * st.radiusM[i])
    {
      near.push_back(st[i]);
    }
  }
  double column = 0.0;
  for (int i = 0; i < 100; ++i)
  {
    const double z = -150.0 + (i + 0.5) * 8.0;
    column += cloudlayer::cloudDensity(near, glm::dvec3(0.0, 0.0, z)) * 8.0;
  }
  EXPECT_GT(column, 3.0);
  EXPECT_LT(column, 30.0);
}

TEST(CloudBuilderShapes, GoldenHashes)
{
  // The same seed names the same cloud on every platform and compiler. These hashes change
  // when the shape model changes on purpose: then update them (and say so in the changelog).
  struct Golden
  {
    CloudType type;
    std::uint64_t hash;
  };
  const Golden goldens[] = {
    { CloudType::CumulusHumilis, 8615603897579362936ull },
    { CloudType::CumulusMediocris, 12257662031836301468ull },
    { CloudType::CumulusCongestus, 17469005193893262519ull },
    { CloudType::Cumulonimbus, 5171224611449086746ull },
    { CloudType::Stratocumulus, 5884344082053403988ull },
    { CloudType::Stratus, 3545419752523610687ull },
    { CloudType::Altocumulus, 2877473366434708883ull },
    { CloudType::Cirrus, 14274429445569395957ull },
  };
  for (const Golden& g : goldens)
  {
    EXPECT_EQ(hashParticles(build(g.type, 2024, 500)), g.hash) << cloudTypeName(g.type);
  }
}

// ---- bad options ------------------------------------------------------------------------------

struct BadOption
{
  const char* name;
  CloudBuildOptions options;
  const char* message;
};

void PrintTo(const BadOption& c, std::ostream* os)
{
  *os << c.name;
}

CloudBuildOptions with(double sizeScale,
  double densityScale,
  double particleSizeScale,
  std::size_t count = 0)
{
  CloudBuildOptions o;
  o.sizeScale = sizeScale;
  o.densityScale = densityScale;
  o.particleSizeScale = particleSizeScale;
  o.particleCount = count;
  return o;
}

CloudBuildOptions withType(int type)
{
  CloudBuildOptions o;
  o.type = static_cast<CloudType>(type);
  return o;
}

class CloudBuilderBadOptions : public testing::TestWithParam<BadOption>
{
};

INSTANTIATE_TEST_SUITE_P(CloudBuilder,
  CloudBuilderBadOptions,
  testing::Values(
    BadOption{ "sizeNaN", with(NaN, 1, 1), "buildCloud: sizeScale: expected (0, 100], found nan" },
    BadOption{ "sizeZero", with(0, 1, 1), "buildCloud: sizeScale: expected (0, 100], found 0" },
    BadOption{ "sizeNegative",
      with(-2.5, 1, 1),
      "buildCloud: sizeScale: expected (0, 100], found -2.5" },
    BadOption{ "sizeAbove",
      with(100.5, 1, 1),
      "buildCloud: sizeScale: expected (0, 100], found 100.5" },
    BadOption{ "sizeInf", with(INF, 1, 1), "buildCloud: sizeScale: expected (0, 100], found inf" },
    BadOption{ "densityNaN",
      with(1, NaN, 1),
      "buildCloud: densityScale: expected (0, 100], found nan" },
    BadOption{ "densityZero",
      with(1, 0, 1),
      "buildCloud: densityScale: expected (0, 100], found 0" },
    BadOption{ "densityMinusInf",
      with(1, -INF, 1),
      "buildCloud: densityScale: expected (0, 100], found -inf" },
    BadOption{ "particleSizeNaN",
      with(1, 1, NaN),
      "buildCloud: particleSizeScale: expected (0, 100], found nan" },
    BadOption{ "particleSizeAbove",
      with(1, 1, 1000),
      "buildCloud: particleSizeScale: expected (0, 100], found 1000" },
    BadOption{ "countAbove",
      with(1, 1, 1, 5000001),
      "buildCloud: particleCount: expected at most 5000000 (0 for the type's default), found "
      "5000001" },
    BadOption{ "unknownType", withType(99), "buildCloud: type: expected a CloudType, found 99" }),
  [](const testing::TestParamInfo<BadOption>& param) { return std::string(param.param.name); });

TEST_P(CloudBuilderBadOptions, ThrowsInvalidArgumentNamingTheOption)
{
  try
  {
    buildCloud(GetParam().options);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), GetParam().message);
  }
}

TEST(CloudBuilder, DefaultParticleCounts)
{
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::CumulusHumilis), 2500u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::CumulusMediocris), 6000u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::CumulusCongestus), 20000u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::Cumulonimbus), 80000u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::Stratocumulus), 30000u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::Stratus), 60000u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::Altocumulus), 12000u);
  EXPECT_EQ(cloudlayer::defaultParticleCount(CloudType::Cirrus), 8000u);
}

} // namespace
