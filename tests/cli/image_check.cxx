// cloudlayer_image_check: pixel statistics of PNG screenshots for the cli tests of `sim_demo view`.
//   cloudlayer_image_check not-blank A.png MIN_STDDEV
//     exit 0 when the luma (Rec. 709 weights, 8-bit codes) of A varies with a standard deviation
//     of at least MIN_STDDEV codes (a blank or one-colour frame has 0).
//   cloudlayer_image_check differ A.png B.png MIN_FRACTION MAX_FRACTION [TOP_FRACTION]
//     exit 0 when the fraction of pixels whose largest channel difference exceeds 8 codes is in
//     [MIN_FRACTION, MAX_FRACTION]; with TOP_FRACTION, those pixels must also all lie in the top
//     TOP_FRACTION of the image's height (where the counters overlay is drawn).
// Prints what it measured either way. Exit 1 when the check fails, 2 for bad arguments or files.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "cloudlayer/vtk/ImageIO.h"

namespace
{
// Per-channel change (8-bit codes) counted as a changed pixel: above the noise of one code
// from rounding, well below what a cloud or a glyph changes (tens of codes).
constexpr int CHANGED_CODES = 8;

double luma(const std::uint8_t* p)
{
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

int notBlank(const cloudlayer::vtk::RgbImage& a, double minStddev)
{
  const std::size_t n = std::size_t(a.width) * std::size_t(a.height);
  double sum = 0.0;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double y = luma(&a.rgb[i * 3]);
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / double(n);
  const double stddev = std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
  std::printf("luma mean %.2f, stddev %.2f codes (need >= %.2f)\n", mean, stddev, minStddev);
  return stddev >= minStddev ? 0 : 1;
}

int differ(const cloudlayer::vtk::RgbImage& a, const cloudlayer::vtk::RgbImage& b, double minFraction,
  double maxFraction, double topFraction)
{
  if (a.width != b.width || a.height != b.height)
  {
    std::printf("sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
    return 1;
  }
  std::size_t changed = 0;
  int lowestRow = a.height; // rows bottom to top: the lowest changed row from the top
  for (int y = 0; y < a.height; ++y)
  {
    for (int x = 0; x < a.width; ++x)
    {
      const std::size_t i = (std::size_t(y) * std::size_t(a.width) + std::size_t(x)) * 3;
      int most = 0;
      for (int c = 0; c < 3; ++c)
      {
        most = std::max(most, std::abs(int(a.rgb[i + std::size_t(c)]) - int(b.rgb[i + std::size_t(c)])));
      }
      if (most > CHANGED_CODES)
      {
        ++changed;
        lowestRow = std::min(lowestRow, y);
      }
    }
  }
  const double fraction = double(changed) / (double(a.width) * double(a.height));
  const double reach = changed ? double(a.height - lowestRow) / a.height : 0.0;
  std::printf("changed pixels: %.4f of the image (need [%.4f, %.4f]); they reach %.3f of the "
              "height from the top\n", fraction, minFraction, maxFraction, reach);
  bool ok = fraction >= minFraction && fraction <= maxFraction;
  if (topFraction > 0.0 && reach > topFraction)
  {
    std::printf("changed pixels outside the top %.3f of the image\n", topFraction);
    ok = false;
  }
  return ok ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "not-blank" && argc == 4)
    {
      return notBlank(cloudlayer::vtk::readPng(argv[2]), std::atof(argv[3]));
    }
    if (mode == "differ" && (argc == 6 || argc == 7))
    {
      return differ(cloudlayer::vtk::readPng(argv[2]), cloudlayer::vtk::readPng(argv[3]),
        std::atof(argv[4]), std::atof(argv[5]), argc == 7 ? std::atof(argv[6]) : 0.0);
    }
    std::fprintf(stderr, "usage: cloudlayer_image_check not-blank A.png MIN_STDDEV | differ A.png "
                         "B.png MIN_FRACTION MAX_FRACTION [TOP_FRACTION]\n");
    return 2;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
