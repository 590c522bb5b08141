#pragma once
// Rendering one frame with its timing (CONTRACTS.md §6: from the start of Render() to the end
// of glFinish()), reading it back and writing it as PNG.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "cloudlayer/ImageMetrics.h"

namespace cloudlayer::vtk
{
class RenderContext;
}

namespace sim_demo
{

/// An 8-bit RGB frame as read back from GL: rows bottom to top.
struct Frame
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  cloudlayer::ImageView8 view() const { return { rgb, width, height, 3 }; }
};

/// Renders the context's window once and waits for the GL; returns the wall time in ms.
double renderTimedMs(cloudlayer::vtk::RenderContext& context);

/// Reads the last rendered frame (the back buffer VTK rendered into).
Frame readFrame(cloudlayer::vtk::RenderContext& context);

/// Writes `frame` as an RGB PNG. Throws cloudlayer::RuntimeFailure when the file cannot be written.
void writePng(const Frame& frame, const std::filesystem::path& path);

/// Creates `dir` (and parents). Throws cloudlayer::RuntimeFailure with the reason.
void makeDirectories(const std::filesystem::path& dir);

} // namespace sim_demo
