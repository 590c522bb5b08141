#pragma once
// The sky behind a VTK scene: cloudlayer::SkyDome (SkyModel.h's sky for the current sun and moon,
// with their discs) drawn per pixel as a cube map through vtkSkybox's cube projection, which
// looks the texture up with the world-space view direction (the render frame's east, north,
// up: SkyDome.h's faces are laid out for exactly that). Opaque, at the far plane, behind
// everything; the clouds composite over it.
//
// The texture holds exposure x radiance, linear, clamped to [0, 1] in 8 bits, like the rest of
// the frame (FrameExposure.h). SetDome() computes the faces' radiance (when the sun moves: the
// expensive part), SetExposure() re-quantises them (cheap); neither is needed per frame.
//
//   cloudlayer::vtk::SkyBackground sky(renderer);
//   sky.SetDome(cloudlayer::SkyDome(lights));
//   sky.SetExposure(exposure);
#include <vector>

#include <glm/vec3.hpp>
#include <vtkSmartPointer.h>

#include "cloudlayer/SkyDome.h"

class vtkRenderer;
class vtkSkybox;
class vtkTexture;

namespace cloudlayer::vtk
{

class SkyBackground
{
public:
  /// Texels per cube face edge by default: 0.35 degrees a texel at a face's centre, so the sun's
  /// disc (0.53 degrees across) spans about two.
  static constexpr int DEFAULT_FACE_SIZE = 256;

  /// Adds the (still black) sky to `renderer`.
  explicit SkyBackground(vtkRenderer* renderer, int faceSize = DEFAULT_FACE_SIZE);
  ~SkyBackground();
  SkyBackground(const SkyBackground&) = delete;
  SkyBackground& operator=(const SkyBackground&) = delete;

  /// Computes the six faces' radiance from `dome` (cloudlayer::skyCubeFaceRadiance) and
  /// re-exposes them at the current exposure. Returns the CPU time (ms) of the radiance.
  double SetDome(const cloudlayer::SkyDome& dome);
  /// Exposes and uploads the faces (cloudlayer::exposeCubeFace). Returns the CPU time (ms).
  double SetExposure(double exposure);

  vtkSkybox* GetSkybox() const;

private:
  int mFaceSize;
  double mExposure = 1.0;
  std::vector<glm::vec3> mRadiance[6];
  vtkSmartPointer<vtkSkybox> mSkybox;
  vtkSmartPointer<vtkTexture> mTexture;
};

} // namespace cloudlayer::vtk
