// The headless backends agree: the images gl_scene_test wrote for EGL and OSMesa match within
// stated thresholds (on Mesa they are byte-identical; the thresholds allow driver rounding).
//   gl_agree_test EGL.png OSMESA.png
#include <iostream>

#include <gtest/gtest.h>

#include "cloudlayer/ImageMetrics.h"
#include "GLTestImages.h"

namespace
{
constexpr int AGREE_MAX_ABS = 2;
constexpr double AGREE_MEAN_ABS = 0.05;
const char* gFirst = nullptr;
const char* gSecond = nullptr;
} // namespace

TEST(GLBackends, EglAndOSMesaAgree)
{
  const gltest::Image a = cloudlayer::vtk::readPng(gFirst);
  const gltest::Image b = cloudlayer::vtk::readPng(gSecond);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  const auto d = cloudlayer::compareImages(a.view(), b.view());
  std::cout << "egl vs osmesa: max " << d.maxAbs << ", mean " << d.meanAbs << "\n";
  EXPECT_LE(d.maxAbs, AGREE_MAX_ABS);
  EXPECT_LE(d.meanAbs, AGREE_MEAN_ABS);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  if (argc != 3)
  {
    std::cerr << "usage: gl_agree_test EGL.png OSMESA.png\n";
    return 2;
  }
  gFirst = argv[1];
  gSecond = argv[2];
  return RUN_ALL_TESTS();
}
