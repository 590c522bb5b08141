// Per-instance data of the GL splats: quad size, sigma, tau, colour, order and origin.
#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Splat.h"
#include "cloudlayer/SplatInstances.h"

using namespace cloudlayer;

namespace
{
Particles threeParticles()
{
  Particles ps;
  ps.push_back({ { 1.0f, 2.0f, 3.0f }, 10.0f, 5.0f, 0.9f, glm::vec3(1.0f) });
  ps.push_back({ { -4.0f, 0.0f, 8.0f }, 2.0f, 0.5f, 0.9f, glm::vec3(1.0f) });
  ps.push_back({ { 0.0f, 0.0f, 0.0f }, 6.0f, 1e-6f, 0.9f, glm::vec3(1.0f) });
  return ps;
}
} // namespace

TEST(SplatInstances, QuadSizeIsWhereTheExactOpacityReachesTheEdgeValue)
{
  const Particles ps = threeParticles();
  const std::vector<glm::vec3> colours{ { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (std::size_t k = 0; k < ps.size(); ++k)
  {
    const SplatInstance in = makeSplatInstance(ps, k, colours[k], glm::dvec3(0.0));
    EXPECT_FLOAT_EQ(in.sigmaM, ps.radiusM[k] * 0.5f);
    EXPECT_FLOAT_EQ(in.tau, ps.tau[k]);
    EXPECT_FLOAT_EQ(in.halfSizeM, float(splatHalfSize(in.sigmaM, in.tau)));
    EXPECT_GE(in.halfSizeM, in.sigmaM);
    if (ps.tau[k] > 0.01f)
    {
      // At the edge the opacity is the 8-bit edge value (relative 1e-4: float half-size).
      EXPECT_NEAR(splatAlpha(in.tau, in.halfSizeM, in.sigmaM), SPLAT_EDGE_ALPHA, 1e-4 * SPLAT_EDGE_ALPHA);
    }
    EXPECT_EQ(in.colour, colours[k]);
  }
  // tau 5, s 5: about 4 sigma (DESIGN.md §2).
  EXPECT_NEAR(makeSplatInstance(ps, 0, {}, glm::dvec3(0.0)).halfSizeM / 5.0, 4.0, 0.1);
}

TEST(SplatInstances, FollowOrderAndOrigin)
{
  const Particles ps = threeParticles();
  const std::vector<glm::vec3> colours{ { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const std::vector<std::uint32_t> order{ 2, 0, 1 };
  std::vector<SplatInstance> out(1); // appended after what is there
  appendSplatInstances(ps, colours, order, { 1000.0, -500.0, 1200.0 }, out);
  ASSERT_EQ(out.size(), 4u);
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const std::uint32_t k = order[i];
    EXPECT_EQ(out[i + 1].colour, colours[k]);
    EXPECT_FLOAT_EQ(out[i + 1].centre.x, ps.centre[k].x + 1000.0f);
    EXPECT_FLOAT_EQ(out[i + 1].centre.y, ps.centre[k].y - 500.0f);
    EXPECT_FLOAT_EQ(out[i + 1].centre.z, ps.centre[k].z + 1200.0f);
  }
}

TEST(SplatInstances, BadInputThrows)
{
  const Particles ps = threeParticles();
  std::vector<SplatInstance> out;
  const std::vector<glm::vec3> two{ {}, {} };
  const std::vector<glm::vec3> three{ {}, {}, {} };
  const std::vector<std::uint32_t> order{ 0, 3 };
  EXPECT_THROW(appendSplatInstances(ps, two, std::vector<std::uint32_t>{ 0 }, {}, out), InputError);
  EXPECT_THROW(appendSplatInstances(ps, three, order, {}, out), InputError);
}
