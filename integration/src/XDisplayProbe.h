#pragma once
#include <string>

namespace cloudlayer::vtk::detail
{
/// Opens the X display named by DISPLAY. On success returns the Display* (as void*, so that
/// callers need not include Xlib) and leaves `why` empty; otherwise returns nullptr and says why.
/// The display is kept open and handed to VTK: closing a probe connection makes a server that
/// has no other client reset, and the next connection (VTK's) can fail during the reset.
void* openXDisplay(std::string& why);
/// Closes a display from openXDisplay (nullptr is ignored).
void closeXDisplay(void* display);
} // namespace cloudlayer::vtk::detail
