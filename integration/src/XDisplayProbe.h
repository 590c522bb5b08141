#pragma once
#include <string>

namespace cloudlayer::vtk::detail
{
/// Empty when an X display can be opened; otherwise why not.
std::string probeXDisplay();
} // namespace cloudlayer::vtk::detail
