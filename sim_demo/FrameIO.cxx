#include "FrameIO.h"

#include <chrono>

#include <vtkRenderWindow.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/vtk/RenderContext.h"

namespace sim_demo
{

double renderTimedMs(cloudlayer::vtk::RenderContext& context)
{
  const auto start = std::chrono::steady_clock::now();
  context.renderWindow()->Render();
  context.finish();
  const auto end = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(end - start).count();
}

void makeDirectories(const std::filesystem::path& dir)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
  {
    throw cloudlayer::RuntimeFailure("cannot create directory " + dir.string() + ": " + ec.message());
  }
}

} // namespace sim_demo
