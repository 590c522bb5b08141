#include "GLTestImages.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

namespace gltest
{

Image readPng(const std::filesystem::path& path)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.string().c_str()))
  {
    throw std::runtime_error("cannot read PNG " + path.string());
  }
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  const int* dims = data->GetDimensions();
  if (data->GetNumberOfScalarComponents() != 3 || data->GetScalarType() != VTK_UNSIGNED_CHAR)
  {
    throw std::runtime_error("expected an 8-bit RGB PNG: " + path.string());
  }
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
  std::memcpy(image.rgb.data(), data->GetScalarPointer(), image.rgb.size());
  return image;
}

void writePng(const Image& image, const std::filesystem::path& path)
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
    throw std::runtime_error("cannot write PNG " + path.string());
  }
}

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
