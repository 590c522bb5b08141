#include "GLTestImages.h"

#include <cmath>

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

} // namespace gltest
