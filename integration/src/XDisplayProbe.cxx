// Kept apart from VTK headers: Xlib defines macros (Bool, Status, None) that collide with them.
#include "XDisplayProbe.h"

#include <cstdlib>

#include <X11/Xlib.h>

namespace cloudlayer::vtk::detail
{

std::string probeXDisplay()
{
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0')
  {
    return "DISPLAY is not set (run under xvfb-run, or use --backend egl|osmesa)";
  }
  Display* display = XOpenDisplay(name);
  if (display == nullptr)
  {
    return std::string("cannot open X display '") + name + "'";
  }
  XCloseDisplay(display);
  return {};
}

} // namespace cloudlayer::vtk::detail
