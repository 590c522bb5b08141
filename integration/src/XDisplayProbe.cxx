// Kept apart from VTK headers: Xlib defines macros (Bool, Status, None) that collide with them.
#include "XDisplayProbe.h"

#include <cstdlib>

#include <X11/Xlib.h>

namespace cloudlayer::vtk::detail
{

void* openXDisplay(std::string& why)
{
  why.clear();
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0')
  {
    why = "DISPLAY is not set (run under xvfb-run, or use --backend egl|osmesa)";
    return nullptr;
  }
  Display* display = XOpenDisplay(name);
  if (display == nullptr)
  {
    why = std::string("cannot open X display '") + name + "'";
  }
  return display;
}

void closeXDisplay(void* display)
{
  if (display != nullptr)
  {
    XCloseDisplay(static_cast<Display*>(display));
  }
}

} // namespace cloudlayer::vtk::detail
