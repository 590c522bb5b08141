#include "cloudlayer/vtk/SkyBackground.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkSkybox.h>
#include <vtkTexture.h>

#include "cloudlayer/Errors.h"

namespace cloudlayer::vtk
{

SkyBackground::SkyBackground(vtkRenderer* renderer, int faceSize)
  : mFaceSize(faceSize)
  , mSkybox(vtkSmartPointer<vtkSkybox>::New())
  , mTexture(vtkSmartPointer<vtkTexture>::New())
{
  if (faceSize < 1 || faceSize > 4096)
  {
    throw cloudlayer::InputError("sky background: face size: expected 1..4096");
  }
  mTexture->CubeMapOn();
  mTexture->InterpolateOn();
  mTexture->MipmapOff();
  mTexture->SetWrap(vtkTexture::ClampToEdge);
  mTexture->UseSRGBColorSpaceOff(); // linear values into a linear frame
  for (int face = 0; face < 6; ++face)
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(faceSize, faceSize, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    std::memset(image->GetScalarPointer(), 0, std::size_t(faceSize) * std::size_t(faceSize) * 3);
    mTexture->SetInputDataObject(face, image);
  }
  mSkybox->SetTexture(mTexture);
  mSkybox->SetProjectionToCube();
  mSkybox->GammaCorrectOff();
  renderer->AddActor(mSkybox);
}

SkyBackground::~SkyBackground() = default;

vtkSkybox* SkyBackground::GetSkybox() const
{
  return mSkybox;
}

double SkyBackground::SetDome(const cloudlayer::SkyDome& dome)
{
  const auto t0 = std::chrono::steady_clock::now();
  for (int face = 0; face < 6; ++face)
  {
    mRadiance[face] = cloudlayer::skyCubeFaceRadiance(dome, face, mFaceSize);
  }
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  SetExposure(mExposure);
  return ms;
}

double SkyBackground::SetExposure(double exposure)
{
  const auto t0 = std::chrono::steady_clock::now();
  mExposure = exposure;
  for (int face = 0; face < 6; ++face)
  {
    if (mRadiance[face].empty())
    {
      continue; // no dome yet: the faces stay black
    }
    const std::vector<std::uint8_t> rgb =
      cloudlayer::exposeCubeFace(mRadiance[face], mFaceSize, exposure);
    vtkImageData* image = vtkImageData::SafeDownCast(mTexture->GetInputDataObject(face, 0));
    // vtkImageData's first row is y = 0, uploaded first: t = 0, as the faces are laid out.
    std::memcpy(image->GetScalarPointer(), rgb.data(), rgb.size());
    image->Modified();
  }
  mTexture->Modified();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace cloudlayer::vtk
