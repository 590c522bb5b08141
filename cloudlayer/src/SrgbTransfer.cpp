#include "cloudlayer/SrgbTransfer.h"

#include <algorithm>
#include <cmath>

namespace cloudlayer
{

namespace
{
double clamp01(double v)
{
  return v > 0.0 ? std::min(v, 1.0) : 0.0; // NaN fails v > 0
}
} // namespace

double srgbEncode(double linear)
{
  const double c = clamp01(linear);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double encoded)
{
  const double v = clamp01(encoded);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

std::array<std::uint8_t, 3> srgb8(const glm::dvec3& linear)
{
  std::array<std::uint8_t, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[static_cast<std::size_t>(c)] =
      static_cast<std::uint8_t>(std::lround(255.0 * srgbEncode(linear[c])));
  return out;
}

double srgb8ToLinear(std::uint8_t code)
{
  return srgbDecode(code / 255.0);
}

} // namespace cloudlayer
