#pragma once
// Rendering one frame with its timing (CONTRACTS.md §6: from the start of Render() to the end
// of glFinish()).
#include <filesystem>

#include "cloudlayer/vtk/ImageIO.h"

namespace cloudlayer::vtk
{
class RenderContext;
}

namespace sim_demo
{

/// An 8-bit RGB frame as read back from GL: rows bottom to top.
using Frame = cloudlayer::vtk::RgbImage;

/// Renders the context's window once and waits for the GL; returns the wall time in ms.
double renderTimedMs(cloudlayer::vtk::RenderContext& context);

/// Creates `dir` (and parents). Throws cloudlayer::RuntimeFailure with the reason.
void makeDirectories(const std::filesystem::path& dir);

} // namespace sim_demo
