#include "FrameIO.h"

#include <chrono>
#include <cstring>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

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

Frame readFrame(cloudlayer::vtk::RenderContext& context)
{
  vtkRenderWindow* window = context.renderWindow();
  const int* size = window->GetSize();
  Frame frame;
  frame.width = size[0];
  frame.height = size[1];
  vtkNew<vtkUnsignedCharArray> pixels;
  if (window->GetPixelData(0, 0, frame.width - 1, frame.height - 1, 0, pixels, 0) != 1)
  {
    throw cloudlayer::RuntimeFailure("reading back the frame failed (glReadPixels)");
  }
  frame.rgb.resize(std::size_t(frame.width) * std::size_t(frame.height) * 3);
  std::memcpy(frame.rgb.data(), pixels->GetPointer(0), frame.rgb.size());
  return frame;
}

void writePng(const Frame& frame, const std::filesystem::path& path)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(frame.width, frame.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), frame.rgb.data(), frame.rgb.size());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw cloudlayer::RuntimeFailure("cannot write " + path.string());
  }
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
