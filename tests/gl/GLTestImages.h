#pragma once
// Helpers for the GL image tests.
#include <array>

#include "cloudlayer/vtk/ImageIO.h"

namespace gltest
{

using Image = cloudlayer::vtk::RgbImage;

/// Pixels within `tolerance` (0..1, per channel) of the colour `rgb` (0..1).
int countColoursNear(const Image& image, std::array<double, 3> rgb, double tolerance);

} // namespace gltest
