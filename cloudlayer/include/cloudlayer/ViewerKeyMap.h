#pragma once
// The key map of `sim_demo view`: which key does what, as a flight-simulator user expects it
// (WASD and the arrows of a free camera, the stick's conventions on the arrows: up pushes the
// nose down), the names keys have (from X keysyms, layout-independent where it matters), the
// printed table, and what a set of held keys asks of the free-flight camera
// (FreeFlightCamera.h). The VTK glue only turns events into key names and calls these.
//
//   W / S          forward / back along the view (held)
//   A / D          yaw left / right (rudder)
//   Up / Down      nose down / nose up (stick forward / back)
//   Left / Right   roll left / right (ailerons)
//   E / Q          climb / descend (world vertical)
//   Shift          held with a move: 5x faster; with [ or ]: 3 h steps
//   + / -          cruise speed x2 / /2 (also the mouse wheel)
//   mouse drag     look (left button)
//   [ / ]          time of day -/+ 30 min (UTC): re-lights sun, moon, sky and clouds
//   F              fly the scene's path / fly freely
//   L              level the wings and the nose
//   R              back to the scene's start
//   C              counters overlay on / off
//   I              impostors / splats
//   O              clouds on / off
//   P              save a screenshot (PNG)
//   H              print this key map
//   Esc            quit
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cloudlayer/FreeFlightCamera.h"

namespace cloudlayer
{

enum class ViewerAction
{
  Forward,
  Back,
  YawLeft,
  YawRight,
  NoseDown,
  NoseUp,
  RollLeft,
  RollRight,
  Climb,
  Descend,
  Fast,
  SpeedUp,
  SpeedDown,
  TimeBack,
  TimeForward,
  ToggleFollowPath,
  Level,
  Reset,
  ToggleCounters,
  ToggleImpostors,
  ToggleClouds,
  Screenshot,
  Help,
  Quit,
};

/// Held actions act every frame while their key is down; pressed ones once per key press.
enum class ViewerActionKind
{
  Held,
  Pressed,
};

struct ViewerKeyBinding
{
  std::vector<std::string> keys; ///< key names (viewerKeyName), the first one is printed
  ViewerAction action;
  ViewerActionKind kind;
  std::string label;       ///< what the table prints in the key column ("W", "Up", "[")
  std::string description; ///< what the key does
};

/// The bindings, in the order the table prints them. Every key name appears once.
const std::vector<ViewerKeyBinding>& viewerKeyMap();

/// The action bound to a key name, if any.
std::optional<ViewerAction> viewerActionForKey(std::string_view keyName);

ViewerActionKind viewerActionKind(ViewerAction action);

/// The key map as printed by `--help`, on start and by H: one line a binding, "  KEY  what".
std::string viewerKeyMapText();

/// A key's name from an X keysym name as VTK reports it (vtkRenderWindowInteractor::GetKeySym):
/// letters in lower case ("W" -> "w": shift is its own key), "Up"/"Down"/"Left"/"Right" ->
/// "up"/..., "Shift_L"/"Shift_R" -> "shift", "bracketleft"/"braceleft" -> "[",
/// "bracketright"/"braceright" -> "]", "plus"/"equal"/"KP_Add" -> "+", "minus"/"underscore"/
/// "KP_Subtract" -> "-", "Escape" -> "escape"; any other keysym in lower case. Empty for an
/// empty keysym.
std::string viewerKeyName(std::string_view keySym);

/// The camera input for the held actions (each action counts once; opposite ones cancel).
FreeFlightInput freeFlightInputFor(std::span<const ViewerAction> held);

/// The UTC step (seconds) of TimeBack/TimeForward: -/+ 1800, or -/+ 10800 with `fast`; 0 for
/// any other action.
double viewerTimeStepS(ViewerAction action, bool fast);

/// The factor SpeedUp/SpeedDown apply to the cruise speed: 2 and 0.5; 1 for any other action.
double viewerSpeedFactor(ViewerAction action);

} // namespace cloudlayer
