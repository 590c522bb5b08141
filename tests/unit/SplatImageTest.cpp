// CPU splat compositing and PFM files.
#include <cmath>
#include <filesystem>
#include <numeric>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/PfmFile.h"
#include "cloudlayer/SplatImage.h"
#include "cloudlayer/Splat.h"

using namespace cloudlayer;

namespace
{
PinholeCamera lookingNorth(int size = 65)
{
  PinholeCamera c;
  c.eye = { 0.0, -100.0, 0.0 };
  c.target = { 0.0, 0.0, 0.0 };
  c.fovYDeg = 40.0;
  c.width = size;
  c.height = size;
  return c;
}
} // namespace

TEST(CompositeSplats, OneParticleHasTheExactOpacityProfile)
{
  // A particle at the image centre: the centre pixel holds S (1 - exp(-tau)); a pixel at offset
  // rho holds S (1 - exp(-tau G(rho))), rho measured at the particle's depth.
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 8.0f, 2.0f, 1.0f, glm::vec3(1.0f) });
  const std::vector<glm::vec3> colours{ glm::vec3(0.5f, 0.25f, 1.0f) };
  const PinholeCamera camera = lookingNorth();
  const LinearImage image = compositeSplats(ps, colours, camera);
  const double focal = 0.5 * camera.height / std::tan(20.0 * M_PI / 180.0);
  const double metresPerPixel = 100.0 / focal;
  const auto at = [&](int x, int y, int c) { return image.rgb[(std::size_t(y) * 65 + std::size_t(x)) * 3 + std::size_t(c)]; };
  // Pixel (32, 32) has its centre 0.5 px right and up of the image centre at 32.5.
  for (int dx : { 0, 3, 6 })
  {
    const double rho = std::hypot(dx, 0.0) * metresPerPixel;
    const double expected = splatAlpha(2.0, rho, 4.0);
    EXPECT_NEAR(at(32 + dx, 32, 0), 0.5 * expected, 1e-5) << dx;
    EXPECT_NEAR(at(32 + dx, 32, 2), 1.0 * expected, 1e-5) << dx;
  }
  EXPECT_EQ(at(0, 0, 0), 0.0f);
}

TEST(CompositeSplats, BackToFrontOver)
{
  // Two particles on the view axis: the near one covers the far one, E = S1 a1 + (1 - a1) S2 a2.
  Particles ps;
  ps.push_back({ glm::vec3(0.0f, 0.0f, 0.0f), 8.0f, 1.0f, 1.0f, glm::vec3(1.0f) });   // near
  ps.push_back({ glm::vec3(0.0f, 50.0f, 0.0f), 8.0f, 3.0f, 1.0f, glm::vec3(1.0f) }); // far
  const std::vector<glm::vec3> colours{ glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f) };
  PinholeCamera camera = lookingNorth(64); // pixel centres straddle the axis
  camera.fovYDeg = 1.0;                    // a pixel is tiny next to sigma: alpha ~ the centre's
  const LinearImage image = compositeSplats(ps, colours, camera);
  const float* p = &image.rgb[(std::size_t(32) * 64 + 32) * 3];
  const double a1 = 1.0 - std::exp(-1.0);
  const double a2 = 1.0 - std::exp(-3.0);
  EXPECT_NEAR(p[0], a1, 1e-3);
  EXPECT_NEAR(p[1], (1.0 - a1) * a2, 1e-3);
}

TEST(CompositeSplats, EyeInsideOrBehindSkipsParticles)
{
  Particles ps;
  ps.push_back({ glm::vec3(0.0f, -100.0f, 0.0f), 8.0f, 1.0f, 1.0f, glm::vec3(1.0f) });  // at the eye
  ps.push_back({ glm::vec3(0.0f, -200.0f, 0.0f), 8.0f, 1.0f, 1.0f, glm::vec3(1.0f) }); // behind
  const std::vector<glm::vec3> colours(2, glm::vec3(1.0f));
  const LinearImage image = compositeSplats(ps, colours, lookingNorth());
  EXPECT_EQ(std::accumulate(image.rgb.begin(), image.rgb.end(), 0.0), 0.0);
}

TEST(CompositeSplats, BadInputsRejected)
{
  Particles ps;
  ps.push_back({ glm::vec3(0.0f), 8.0f, 1.0f, 1.0f, glm::vec3(1.0f) });
  const std::vector<glm::vec3> none;
  EXPECT_THROW(compositeSplats(ps, none, lookingNorth()), InputError);
  PinholeCamera c = lookingNorth();
  c.up = { 0.0, 1.0, 0.0 }; // along the view
  const std::vector<glm::vec3> one{ glm::vec3(1.0f) };
  EXPECT_THROW(compositeSplats(ps, one, c), InputError);
  c = lookingNorth();
  c.fovYDeg = 0.0;
  EXPECT_THROW(compositeSplats(ps, one, c), InputError);
}

TEST(FramingCamera, HoldsTheBoundingSphere)
{
  OrientedBox box;
  box.centre = { 10.0, 20.0, 500.0 };
  box.halfExtentsM = { 600.0, 400.0, 500.0 };
  const PinholeCamera c = framingCamera(box, { 0.0, -1.0, 0.0 }, 40.0, 200, 100);
  const double distance = glm::length(c.eye - box.centre);
  // The sphere's angular radius fits the narrower (horizontal here: 200x100 -> vertical) side.
  const double angular = std::asin(box.boundingRadiusM() / distance);
  EXPECT_LT(angular, 20.0 * M_PI / 180.0);
  EXPECT_GT(angular, 15.0 * M_PI / 180.0);
}

TEST(PfmFile, RoundTrip)
{
  LinearImage image;
  image.width = 3;
  image.height = 2;
  image.rgb = { 0.0f, 1.0f, -2.5f, 1e-30f, 3e30f, 0.125f, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18 };
  const auto path = std::filesystem::temp_directory_path() / "cloudlayer_pfm_roundtrip.pfm";
  writePfm(image, path);
  const LinearImage back = readPfm(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgb, image.rgb);
  std::filesystem::remove(path);
  EXPECT_THROW(readPfm(path), InputError);
}
