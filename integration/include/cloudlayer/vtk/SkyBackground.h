#pragma once
// The sky behind a VTK scene: cloudlayer::SkyDome (SkyModel.h's sky for the current sun and moon,
// with their discs) drawn per pixel as a cube map through vtkSkybox's cube projection, which
// looks the texture up with the world-space view direction (the render frame's east, north,
// up: SkyDome.h's faces are laid out for exactly that). Opaque, at the far plane, behind
// everything; the clouds composite over it.
//
// The texture holds exposure x radiance, linear, clamped to [0, 1] in 8 bits, like the rest of
// the frame (FrameExposure.h). Update() rebuilds it: call it when the sun moves (the dome) or the
// exposure changes, not per frame.
//
//   cloudlayer::vtk::SkyBackground sky(renderer);
//   sky.Update(cloudlayer::SkyDome(lights), exposure);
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

  /// Fills the six faces from `dome` at `exposure` (cloudlayer::skyCubeFace). Returns the CPU
  /// time it took (ms: the faces; the dome is built by the caller).
  double Update(const cloudlayer::SkyDome& dome, double exposure);

  vtkSkybox* GetSkybox() const;

private:
  int mFaceSize;
  vtkSmartPointer<vtkSkybox> mSkybox;
  vtkSmartPointer<vtkTexture> mTexture;
};

} // namespace cloudlayer::vtk
