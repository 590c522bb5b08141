#include "PassState.h"

#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>

namespace cloudlayer::vtk
{

ScopedProgramBindings::ScopedProgramBindings(vtkOpenGLRenderWindow* window)
  : mState(window->GetState())
  , mCache(window->GetShaderCache())
  , mCacheProgram(mCache->GetLastShaderBound())
{
  mState->vtkglGetIntegerv(GL_CURRENT_PROGRAM, &mProgram);
  mState->vtkglGetIntegerv(GL_VERTEX_ARRAY_BINDING, &mVao);
  mState->vtkglGetIntegerv(GL_ARRAY_BUFFER_BINDING, &mArrayBuffer);
}

ScopedProgramBindings::~ScopedProgramBindings()
{
  // The shader cache's idea of the bound program, and the GL's, as they were.
  if (mCacheProgram)
  {
    mCache->ReadyShaderProgram(mCacheProgram);
  }
  else
  {
    mCache->ReleaseCurrentShader();
  }
  GLint current = 0;
  mState->vtkglGetIntegerv(GL_CURRENT_PROGRAM, &current);
  if (current != mProgram)
  {
    glUseProgram(GLuint(mProgram));
  }
  glBindVertexArray(GLuint(mVao));
  glBindBuffer(GL_ARRAY_BUFFER, GLuint(mArrayBuffer));
}

std::string installAsTranslucentStep(vtkRenderer* renderer, vtkRenderPass* pass,
  const std::function<void(vtkRenderPass*)>& setDelegate)
{
  if (!renderer)
  {
    return "InstallInto: no renderer";
  }
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(renderer->GetPass());
  if (!steps && renderer->GetPass())
  {
    return std::string("InstallInto: the renderer's pass is a ") +
      renderer->GetPass()->GetClassName() +
      ", not a vtkRenderStepsPass: install the cloud pass as its translucent step by hand";
  }
  if (!steps)
  {
    vtkNew<vtkRenderStepsPass> created;
    renderer->SetPass(created);
    steps = created;
  }
  if (steps->GetTranslucentPass() != pass)
  {
    setDelegate(steps->GetTranslucentPass());
    steps->SetTranslucentPass(pass);
  }
  return {};
}

} // namespace cloudlayer::vtk
