#pragma once
// 8-bit RGB images as GL reads them back (rows bottom to top), PNG files through VTK's reader
// and writer, and reading a rendered frame back from a render window.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "cloudlayer/ImageMetrics.h"

class vtkRenderWindow;

namespace cloudlayer::vtk
{

struct RgbImage
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb; ///< 3 bytes a pixel, rows bottom to top

  cloudlayer::ImageView8 view() const { return { rgb, width, height, 3 }; }
};

/// Reads the frame `window` last rendered (the buffer VTK rendered into). Throws
/// cloudlayer::RuntimeFailure when glReadPixels fails.
RgbImage readFrame(vtkRenderWindow* window);

/// Writes an RGB PNG. Throws cloudlayer::RuntimeFailure when the file cannot be written.
void writePng(const RgbImage& image, const std::filesystem::path& path);

/// Reads an 8-bit RGB PNG. Throws cloudlayer::InputError naming the file when it cannot be read
/// or is not 8-bit RGB.
RgbImage readPng(const std::filesystem::path& path);

} // namespace cloudlayer::vtk
