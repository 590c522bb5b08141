#pragma once
// Internal to cloudlayer_vtk: draws a list of particle splat instances (SplatInstances.h) with
// given view and projection matrices into the framebuffer that is bound, with the splat shaders
// of integration/glsl/ (exact column opacity, premultiplied colour, blended ONE,
// ONE_MINUS_SRC_ALPHA). Used by vtkCloudSplatPass (every cloud) and vtkCloudLayerPass (the clouds
// drawn as splats, and impostor captures). The caller sets and restores blending, depth and
// culling; draw() restores the program, VAO and array buffer bindings (GL and VTK's shader
// cache) it changes.
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <vtkSmartPointer.h>

#include "cloudlayer/SplatInstances.h"

#include "SoftDepthTexture.h"

class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkMatrix4x4;

namespace cloudlayer::vtk
{

class SplatDrawer
{
public:
  SplatDrawer();
  ~SplatDrawer();
  SplatDrawer(const SplatDrawer&) = delete;
  SplatDrawer& operator=(const SplatDrawer&) = delete;

  /// Draws `instances` in their order, each with its weight in `weights` (one per instance, in
  /// [0, 1]: NearSplatFade.h; empty: every weight 1). `worldToView` and `viewToClip` are the mathematical
  /// matrices (column vectors: clip = viewToClip * worldToView * world). The fragment output is
  /// multiplied by `exposure` (colour only) and by `opacityScale` (colour and alpha: a cross-fade
  /// weight; 1 draws the splats as they are). Returns false with `error` set when the shaders or
  /// attributes fail; an empty list draws nothing and succeeds.
  bool draw(vtkOpenGLRenderWindow* window, std::span<const SplatInstance> instances,
    std::span<const float> weights, const glm::mat4& worldToView, const glm::mat4& viewToClip, float exposure, float opacityScale,
    std::string& error);

  /// VTK's key matrices (vtkOpenGLCamera::GetKeyMatrices: transposed, as VTK uploads them) as
  /// mathematical matrices for draw().
  static glm::mat4 fromVtkKeyMatrix(vtkMatrix4x4* keyMatrix);

  void releaseGraphicsResources();

  /// Soft depth for the next draws (SoftDepthTexture.h; default off, as for captures).
  void setSoftDepth(const SoftDepthUniforms& uniforms) { softDepth = uniforms; }

private:
  SoftDepthUniforms softDepth;
  vtkSmartPointer<vtkOpenGLBufferObject> corners;
  vtkSmartPointer<vtkOpenGLBufferObject> instanceBuffer;
  vtkSmartPointer<vtkOpenGLBufferObject> weightBuffer;
  std::vector<float> ones;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> vao;
  int attributesForProgram = 0; // GL handle of the program the VAO's attributes were set for
};

} // namespace cloudlayer::vtk
