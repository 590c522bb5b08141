#pragma once
// Internal to cloudlayer_vtk: the in-cloud fog of a sheet (CloudSheetTiles.h) drawn by
// vtkCloudLayerPass while the camera is in one. A full-screen quad over the viewport reads a copy
// of the frame's depth (blitted into a depth texture of the same format) and blends the fog
// premultiplied over the frame: L = T L_frame + (1 - T) L_fog with T = exp(-beta l), l the part
// of each pixel's path (to the opaque surface, or to the layer's edge for the sky) inside the
// layer's band. The frame's colour so includes the clouds drawn before it: clouds in front of a
// surface are fogged as far as the surface (their own depth is not written).
#include <memory>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vtk_glew.h>

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkWindow;

namespace cloudlayer::vtk
{

/// One frame's fog, in the pass's world frame.
struct SheetFogDraw
{
  glm::mat4 clipToView{ 1.0f };  ///< inverse of the projection (view to clip)
  glm::mat3 viewToWorld{ 1.0f }; ///< the view's rotation, inverted
  double cameraZM = 0.0;
  double baseM = 0.0;
  double topM = 1.0;
  double extinctionPerM = 0.0;
  glm::dvec3 exposedColour{ 0.0 };                ///< L_fog times the exposure
  int viewX = 0, viewY = 0, viewW = 1, viewH = 1; ///< the viewport in the draw framebuffer
  int textureUnit = 0; ///< a unit the caller holds (its binding is left changed)
};

class SheetFogDrawer
{
public:
  SheetFogDrawer();
  ~SheetFogDrawer();
  SheetFogDrawer(const SheetFogDrawer&) = delete;
  SheetFogDrawer& operator=(const SheetFogDrawer&) = delete;

  /// Copies the depth of the bound draw framebuffer's viewport and draws the fog quad with the
  /// caller's blending (ONE, ONE_MINUS_SRC_ALPHA), depth test and scissor off (the caller
  /// restores them). False with `error` set on a GL failure.
  bool draw(vtkOpenGLRenderWindow* window, const SheetFogDraw& fog, std::string& error);
  void releaseGraphicsResources(vtkWindow* window);

private:
  void releaseTarget();
  std::unique_ptr<vtkOpenGLQuadHelper> mQuad;
  GLuint mFbo = 0;
  GLuint mDepth = 0;
  int mW = 0;
  int mH = 0;
  GLenum mFormat = GL_NONE;
};

} // namespace cloudlayer::vtk
