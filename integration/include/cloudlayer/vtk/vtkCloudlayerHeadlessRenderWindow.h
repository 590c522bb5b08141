#pragma once
// A vtkGenericOpenGLRenderWindow over a context that cloudlayer made itself (EGL with no
// display, or OSMesa). VTK 9.1 in Debian loads OpenGL through a GLX build of GLEW, whose
// glewInit() returns GLEW_ERROR_NO_GLX_DISPLAY with no X server *after* it has loaded the GL
// entry points; this window accepts that result (see HEADLESS.md). Making the context current
// is delegated to a callback set by cloudlayer::vtk::RenderContext.
#include <functional>

#include <vtkGenericOpenGLRenderWindow.h>

class vtkCloudlayerHeadlessRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkCloudlayerHeadlessRenderWindow* New();
  vtkTypeMacro(vtkCloudlayerHeadlessRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Called by MakeCurrent(); must make the context current and return whether it is.
  void SetMakeCurrentCallback(std::function<bool()> callback);

  void MakeCurrent() override;
  bool IsCurrent() override;

  /// As vtkOpenGLRenderWindow::OpenGLInitContext, accepting GLEW_ERROR_NO_GLX_DISPLAY.
  void OpenGLInitContext() override;

  /// True once OpenGLInitContext has loaded GL and found at least OpenGL 3.2.
  bool GetContextReady() const { return this->ContextReady; }

  vtkCloudlayerHeadlessRenderWindow(const vtkCloudlayerHeadlessRenderWindow&) = delete;
  void operator=(const vtkCloudlayerHeadlessRenderWindow&) = delete;

protected:
  vtkCloudlayerHeadlessRenderWindow() = default;
  ~vtkCloudlayerHeadlessRenderWindow() override = default;

private:
  std::function<bool()> MakeCurrentCallback;
  bool Current = false;
  bool ContextReady = false;
};
