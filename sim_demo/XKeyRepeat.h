#pragma once
// X keyboard auto-repeat for `sim_demo view`: with "detectable" auto-repeat a held key sends
// repeated presses and one release at the end, instead of a release and a press every repeat,
// so a held W or arrow does not flicker off between repeats. Kept apart from VTK headers (Xlib's
// macros collide with them).

namespace sim_demo
{

/// Asks the X server of `display` (a Display*, as vtkRenderWindow::GetGenericDisplayId gives
/// it) for detectable auto-repeat. Returns whether the server supports it; does nothing for a
/// null display.
bool setDetectableAutoRepeat(void* display);

} // namespace sim_demo
