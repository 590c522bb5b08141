#include "cloudlayer/vtk/vtkCloudlayerHeadlessRenderWindow.h"

#include <vtkObjectFactory.h>
#include <vtk_glew.h>

vtkStandardNewMacro(vtkCloudlayerHeadlessRenderWindow);

void vtkCloudlayerHeadlessRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ContextReady: " << this->ContextReady << "\n";
}

void vtkCloudlayerHeadlessRenderWindow::SetMakeCurrentCallback(std::function<bool()> callback)
{
  this->MakeCurrentCallback = std::move(callback);
}

void vtkCloudlayerHeadlessRenderWindow::MakeCurrent()
{
  this->Current = this->MakeCurrentCallback ? this->MakeCurrentCallback() : false;
}

bool vtkCloudlayerHeadlessRenderWindow::IsCurrent()
{
  return this->Current;
}

void vtkCloudlayerHeadlessRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  const GLenum result = glewInit();
  // With no GLX display GLEW has loaded the core GL entry points and only failed on GLX.
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    this->GlewInitValid = false;
    vtkErrorMacro("glewInit failed (" << result << ")");
    return;
  }
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 32)
  {
    this->GlewInitValid = false;
    vtkErrorMacro("OpenGL 3.2 or later is needed, the context has " << major << "." << minor);
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;
  this->ContextReady = true;

  GLfloat lineWidthRange[2] = { 1.0f, 1.0f };
  this->MaximumHardwareLineWidth = 1.0;
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineWidthRange);
  if (glGetError() == GL_NO_ERROR)
  {
    this->MaximumHardwareLineWidth = lineWidthRange[1];
  }
}
