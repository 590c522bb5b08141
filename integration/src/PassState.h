#pragma once
// Internal to cloudlayer_vtk: what both cloud passes (vtkCloudSplatPass, vtkCloudLayerPass) do
// around their own GL work to stay a good citizen of VTK's render loop.
#include <functional>
#include <string>

#include <vtk_glew.h>

class vtkOpenGLRenderWindow;
class vtkOpenGLShaderCache;
class vtkOpenGLState;
class vtkRenderPass;
class vtkRenderer;
class vtkShaderProgram;

namespace cloudlayer::vtk
{

/// Saves the bound program (GL's and VTK's shader cache's idea of it), vertex array and array
/// buffer on construction and binds them again on destruction.
class ScopedProgramBindings
{
public:
  explicit ScopedProgramBindings(vtkOpenGLRenderWindow* window);
  ~ScopedProgramBindings();
  ScopedProgramBindings(const ScopedProgramBindings&) = delete;
  ScopedProgramBindings& operator=(const ScopedProgramBindings&) = delete;

private:
  vtkOpenGLState* mState;
  vtkOpenGLShaderCache* mCache;
  vtkShaderProgram* mCacheProgram;
  GLint mProgram = 0;
  GLint mVao = 0;
  GLint mArrayBuffer = 0;
};

/// Makes `pass` the translucent step of `renderer`'s vtkRenderStepsPass (creating one when the
/// renderer has no pass), first handing the step's previous translucent pass to `setDelegate`
/// (the pass's SetTranslucentPass, so it holds the previous one before the step lets it go).
/// Installing twice changes nothing. Returns why it could not (no renderer, or a pass of another
/// kind), else an empty string.
std::string installAsTranslucentStep(vtkRenderer* renderer, vtkRenderPass* pass,
  const std::function<void(vtkRenderPass*)>& setDelegate);

} // namespace cloudlayer::vtk
