#pragma once
// PNG reading and writing for the GL tests (through VTK's PNG reader and writer).
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "cloudlayer/ImageMetrics.h"

namespace gltest
{

struct Image
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb; ///< rows bottom to top, as GL and VTK store them

  cloudlayer::ImageView8 view() const { return { rgb, width, height, 3 }; }
};

Image readPng(const std::filesystem::path& path);
void writePng(const Image& image, const std::filesystem::path& path);
/// Pixels within `tolerance` (0..1, per channel) of the colour `rgb` (0..1).
int countColoursNear(const Image& image, std::array<double, 3> rgb, double tolerance);

} // namespace gltest
