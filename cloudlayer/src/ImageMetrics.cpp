#include "cloudlayer/ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace cloudlayer
{

namespace
{
template <typename View>
std::size_t checkedSampleCount(const View& image, const View& reference, const char* function)
{
  if (image.width != reference.width || image.height != reference.height ||
    image.channels != reference.channels)
  {
    throw std::invalid_argument(std::string(function) + ": image is " +
      std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
      std::to_string(image.channels) + ", reference is " + std::to_string(reference.width) + "x" +
      std::to_string(reference.height) + "x" + std::to_string(reference.channels));
  }
  if (!(image.width > 0 && image.height > 0 && image.channels > 0))
  {
    throw std::invalid_argument(std::string(function) + ": empty image");
  }
  const std::size_t count = static_cast<std::size_t>(image.width) *
    static_cast<std::size_t>(image.height) * static_cast<std::size_t>(image.channels);
  if (image.pixels.size() < count || reference.pixels.size() < count)
  {
    throw std::invalid_argument(std::string(function) + ": pixel buffer smaller than its size");
  }
  return count;
}
} // namespace

double psnrDb(const ImageView8& image, const ImageView8& reference)
{
  const std::size_t count = checkedSampleCount(image, reference, "psnrDb");
  double sumSquared = 0.0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double d = double(image.pixels[i]) - double(reference.pixels[i]);
    sumSquared += d * d;
  }
  if (sumSquared == 0.0)
  {
    return PSNR_CAP_DB;
  }
  const double mse = sumSquared / double(count);
  return std::min(PSNR_CAP_DB, 10.0 * std::log10(255.0 * 255.0 / mse));
}

double relRmse(const ImageViewF& image, const ImageViewF& reference)
{
  const std::size_t count = checkedSampleCount(image, reference, "relRmse");
  double sumDiff = 0.0;
  double sumRef = 0.0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double d = double(image.pixels[i]) - double(reference.pixels[i]);
    sumDiff += d * d;
    sumRef += double(reference.pixels[i]) * double(reference.pixels[i]);
  }
  if (sumRef == 0.0)
  {
    return sumDiff == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  }
  // The 1/count factors cancel.
  return std::sqrt(sumDiff / sumRef);
}

ImageDifference compareImages(const ImageView8& image, const ImageView8& reference, int threshold)
{
  const std::size_t count = checkedSampleCount(image, reference, "compareImages");
  ImageDifference result;
  double sum = 0.0;
  std::size_t over = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const int d = std::abs(int(image.pixels[i]) - int(reference.pixels[i]));
    result.maxAbs = std::max(result.maxAbs, d);
    sum += d;
    over += d > threshold ? 1 : 0;
  }
  result.meanAbs = sum / double(count);
  result.fractionOver = double(over) / double(count);
  return result;
}

double nonBackgroundFraction(const ImageView8& image, const std::uint8_t background[3], int tolerance)
{
  if (!(image.width > 0 && image.height > 0 && image.channels >= 3))
  {
    throw std::invalid_argument("nonBackgroundFraction: expected a non-empty image with >= 3 channels");
  }
  const std::size_t pixels = std::size_t(image.width) * std::size_t(image.height);
  if (image.pixels.size() < pixels * std::size_t(image.channels))
  {
    throw std::invalid_argument("nonBackgroundFraction: pixel buffer smaller than its size");
  }
  std::size_t differing = 0;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const std::uint8_t* px = image.pixels.data() + p * std::size_t(image.channels);
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(px[c]) - int(background[c])) > tolerance)
      {
        ++differing;
        break;
      }
    }
  }
  return double(differing) / double(pixels);
}

} // namespace cloudlayer
