#pragma once
// Helpers for the GL image tests.
#include <array>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cloudlayer/vtk/ImageIO.h"

namespace cloudlayer::vtk
{
class RenderContext;
}

namespace gltest
{

/// The main of a gl test: gtest's flags; `--out DIR` (kept in `outDir` and created); `--backend
/// egl|osmesa` (exactly one: exit 2 otherwise, with `program` named); a context of width x height
/// forced to Mesa's software renderer (its renderer printed; exit 1 when it cannot start), kept
/// in `context` while the tests run. Returns RUN_ALL_TESTS()'s result.
int runGlTests(int argc, char** argv, const char* program, int width, int height,
  cloudlayer::vtk::RenderContext*& context, std::filesystem::path& outDir);

using Image = cloudlayer::vtk::RgbImage;

/// Pixels within `tolerance` (0..1, per channel) of the colour `rgb` (0..1).
int countColoursNear(const Image& image, std::array<double, 3> rgb, double tolerance);

/// How far a rendering may stray from its golden image, in 8-bit levels per channel. The
/// goldens are rendered by Mesa's llvmpipe (both EGL and OSMesa use it in the gl tier); another
/// CPU's llvmpipe code paths round a few pixels differently, hence a max over a few levels and a
/// mean well under one level. Each test states its own thresholds.
struct GoldenThresholds
{
  int maxLevels = 0;
  double meanLevels = 0.0;
};

/// The directory of the stored golden images (tests/baselines in the source tree).
std::filesystem::path goldenDirectory();

/// Compares `image` with the golden `goldenDirectory()/<name>.png` within `thresholds`, printing
/// the max and mean difference. With the environment variable CLOUDLAYER_UPDATE_GOLDENS=1 the
/// golden is written from `image` instead (and the check passes). When `outDir` is not empty the
/// rendering is also written there as `<name>.png` for inspection.
::testing::AssertionResult matchesGolden(const Image& image, const std::string& name,
  GoldenThresholds thresholds, const std::filesystem::path& outDir = {});

} // namespace gltest
