#include "cloudlayer/vtk/ImageIO.h"

#include <cstring>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include "cloudlayer/Errors.h"

namespace cloudlayer::vtk
{

RgbImage readFrame(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  RgbImage image;
  image.width = size[0];
  image.height = size[1];
  vtkNew<vtkUnsignedCharArray> pixels;
  if (window->GetPixelData(0, 0, image.width - 1, image.height - 1, 0, pixels, 0) != 1)
  {
    throw RuntimeFailure("reading back the frame failed (glReadPixels)");
  }
  image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
  std::memcpy(image.rgb.data(), pixels->GetPointer(0), image.rgb.size());
  return image;
}

void writePng(const RgbImage& image, const std::filesystem::path& path)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(data->GetScalarPointer(), image.rgb.data(), image.rgb.size());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(data);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw RuntimeFailure("cannot write " + path.string());
  }
}

RgbImage readPng(const std::filesystem::path& path)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.string().c_str()))
  {
    throw InputError(path.string() + ": expected a readable PNG file");
  }
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  if (data->GetNumberOfScalarComponents() != 3 || data->GetScalarType() != VTK_UNSIGNED_CHAR)
  {
    throw InputError(path.string() + ": expected an 8-bit RGB PNG, found " +
      std::to_string(data->GetNumberOfScalarComponents()) + " channels");
  }
  const int* dims = data->GetDimensions();
  RgbImage image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
  std::memcpy(image.rgb.data(), data->GetScalarPointer(), image.rgb.size());
  return image;
}

} // namespace cloudlayer::vtk
