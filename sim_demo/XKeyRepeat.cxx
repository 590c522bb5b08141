#include "XKeyRepeat.h"

#include <X11/XKBlib.h>
#include <X11/Xlib.h>

namespace sim_demo
{

bool setDetectableAutoRepeat(void* display)
{
  if (display == nullptr)
  {
    return false;
  }
  Bool supported = False;
  XkbSetDetectableAutoRepeat(static_cast<Display*>(display), True, &supported);
  return supported == True;
}

} // namespace sim_demo
