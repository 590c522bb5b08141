#include "cloudlayer/FrameMetering.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

FrameLuminance measureFrameLuminance(std::span<const std::uint8_t> rgb)
{
  if (rgb.empty() || rgb.size() % 3 != 0)
  {
    throw InputError("frame metering: expected RGB pixels (a non-zero multiple of 3 bytes), found " +
                     std::to_string(rgb.size()) + " bytes");
  }
  FrameLuminance out;
  out.pixels = rgb.size() / 3;
  // Rec. 709 luminance of each pixel, in frame units.
  std::vector<double> ys(out.pixels);
  double logSum = 0.0;
  double sum = 0.0;
  std::size_t clipped = 0;
  for (std::size_t p = 0; p < out.pixels; ++p)
  {
    const std::uint8_t r = rgb[3 * p];
    const std::uint8_t g = rgb[3 * p + 1];
    const std::uint8_t b = rgb[3 * p + 2];
    const double y = (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255.0;
    ys[p] = y;
    sum += y;
    logSum += std::log(METERING_DELTA + y);
    clipped += (r == 255 || g == 255 || b == 255) ? 1 : 0;
  }
  const double n = double(out.pixels);
  out.logAverage = std::exp(logSum / n);
  out.mean = sum / n;
  out.clippedFraction = double(clipped) / n;
  const auto rank = [&](double q)
  {
    const std::size_t k = std::min(out.pixels - 1, std::size_t(std::ceil(q * n)) - (q > 0.0 ? 1 : 0));
    std::nth_element(ys.begin(), ys.begin() + std::ptrdiff_t(k), ys.end());
    return ys[k];
  };
  out.p50 = rank(0.5);
  out.p95 = rank(0.95);
  return out;
}

double meteredExposure(double sceneLogAverage, double key, double minLuminance)
{
  if (!(sceneLogAverage >= 0.0))
  {
    throw InputError("frame metering: scene luminance: expected a number >= 0");
  }
  if (!(std::isfinite(key) && key > 0.0) || !(std::isfinite(minLuminance) && minLuminance > 0.0))
  {
    throw InputError("frame metering: key and floor: expected finite numbers > 0");
  }
  return key / std::max(sceneLogAverage, minLuminance);
}

} // namespace cloudlayer
