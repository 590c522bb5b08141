#include "GLTestImages.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string_view>

#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/vtk/RenderContext.h"

namespace gltest
{

int countColoursNear(const Image& image, std::array<double, 3> rgb, double tolerance)
{
  int count = 0;
  for (std::size_t p = 0; p + 2 < image.rgb.size(); p += 3)
  {
    bool near = true;
    for (int c = 0; c < 3; ++c)
    {
      near = near && std::abs(image.rgb[p + c] / 255.0 - rgb[c]) <= tolerance;
    }
    count += near ? 1 : 0;
  }
  return count;
}

int runGlTests(int argc, char** argv, const char* program, int width, int height,
  cloudlayer::vtk::RenderContext*& context, std::filesystem::path& outDir)
{
  testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
  {
    if (std::string_view(argv[i]) == "--out" && i + 1 < argc)
    {
      outDir = argv[i + 1];
    }
  }
  std::unique_ptr<cloudlayer::vtk::RenderContext> owned;
  try
  {
    const cloudlayer::BackendChoice choice = cloudlayer::vtk::selectBackend(argc, argv);
    if (choice.candidates.size() != 1)
    {
      std::cerr << program << ": pass --backend egl or --backend osmesa\n";
      return 2;
    }
    cloudlayer::vtk::RenderContextOptions options;
    options.width = width;
    options.height = height;
    options.forceSoftware = true;
    owned = cloudlayer::vtk::RenderContext::open(choice, options);
    std::cout << "renderer: " << owned->glInfo().renderer << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  if (!outDir.empty())
  {
    std::filesystem::create_directories(outDir);
  }
  context = owned.get();
  const int result = RUN_ALL_TESTS();
  context = nullptr;
  return result;
}

std::filesystem::path goldenDirectory()
{
  return CLOUDLAYER_GOLDEN_DIR;
}

::testing::AssertionResult matchesGolden(const Image& image, const std::string& name,
  GoldenThresholds thresholds, const std::filesystem::path& outDir)
{
  const std::filesystem::path golden = goldenDirectory() / (name + ".png");
  if (!outDir.empty())
  {
    std::filesystem::create_directories(outDir);
    cloudlayer::vtk::writePng(image, outDir / (name + ".png"));
  }
  const char* update = std::getenv("CLOUDLAYER_UPDATE_GOLDENS");
  if (update != nullptr && std::string_view(update) == "1")
  {
    cloudlayer::vtk::writePng(image, golden);
    std::cout << "golden written: " << golden.string() << "\n";
    return ::testing::AssertionSuccess();
  }
  if (!std::filesystem::exists(golden))
  {
    return ::testing::AssertionFailure()
      << "no golden at " << golden.string() << " (run with CLOUDLAYER_UPDATE_GOLDENS=1)";
  }
  const Image expected = cloudlayer::vtk::readPng(golden);
  if (expected.width != image.width || expected.height != image.height)
  {
    return ::testing::AssertionFailure() << name << ": rendered " << image.width << "x"
                                         << image.height << ", golden " << expected.width << "x"
                                         << expected.height;
  }
  const auto d = cloudlayer::compareImages(image.view(), expected.view());
  std::cout << name << " vs golden: max " << d.maxAbs << ", mean " << d.meanAbs << " levels"
            << " (thresholds " << thresholds.maxLevels << ", " << thresholds.meanLevels << ")\n";
  if (d.maxAbs > thresholds.maxLevels || d.meanAbs > thresholds.meanLevels)
  {
    return ::testing::AssertionFailure()
      << name << " differs from its golden: max " << d.maxAbs << " (threshold "
      << thresholds.maxLevels << "), mean " << d.meanAbs << " levels (threshold "
      << thresholds.meanLevels << ")";
  }
  return ::testing::AssertionSuccess();
}

} // namespace gltest
