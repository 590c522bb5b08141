#include "cloudlayer/FrameExposure.h"

#include <cmath>

namespace cloudlayer
{

std::uint8_t exposeTo8Bit(double value, double exposure)
{
  const double v = value * exposure;
  if (!(v > 0.0)) // NaN and negatives
  {
    return 0;
  }
  if (v >= 1.0)
  {
    return 255;
  }
  return std::uint8_t(std::lround(v * 255.0));
}

std::vector<std::uint8_t> exposeTo8Bit(const LinearImage& image, double exposure)
{
  std::vector<std::uint8_t> out(image.rgb.size());
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
  {
    out[i] = exposeTo8Bit(double(image.rgb[i]), exposure);
  }
  return out;
}

} // namespace cloudlayer
