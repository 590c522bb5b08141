#include "cloudlayer/ViewerKeyMap.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace cloudlayer
{

namespace
{
using K = ViewerActionKind;
using A = ViewerAction;

std::vector<ViewerKeyBinding> makeKeyMap()
{
  return {
    { { "w" }, A::Forward, K::Held, "W", "fly forward along the view" },
    { { "s" }, A::Back, K::Held, "S", "fly back" },
    { { "a" }, A::YawLeft, K::Held, "A", "yaw left (rudder)" },
    { { "d" }, A::YawRight, K::Held, "D", "yaw right" },
    { { "up" }, A::NoseDown, K::Held, "Up", "nose down (stick forward)" },
    { { "down" }, A::NoseUp, K::Held, "Down", "nose up (stick back)" },
    { { "left" }, A::RollLeft, K::Held, "Left", "roll left (ailerons)" },
    { { "right" }, A::RollRight, K::Held, "Right", "roll right" },
    { { "e" }, A::Climb, K::Held, "E", "climb (straight up)" },
    { { "q" }, A::Descend, K::Held, "Q", "descend" },
    { { "shift" }, A::Fast, K::Held, "Shift", "held with a move: 5x faster; with [ or ]: 3 h steps" },
    { { "+" }, A::SpeedUp, K::Pressed, "+", "cruise speed x2 (also mouse wheel up)" },
    { { "-" }, A::SpeedDown, K::Pressed, "-", "cruise speed /2 (also mouse wheel down)" },
    { { "[" }, A::TimeBack, K::Pressed, "[", "time of day -30 min (UTC): re-light sun, moon, sky, clouds" },
    { { "]" }, A::TimeForward, K::Pressed, "]", "time of day +30 min (UTC)" },
    { { "f" }, A::ToggleFollowPath, K::Pressed, "F", "fly the scene's path / fly freely from here" },
    { { "l" }, A::Level, K::Pressed, "L", "level the wings and the nose" },
    { { "r" }, A::Reset, K::Pressed, "R", "back to the scene's start (camera, time of day)" },
    { { "c" }, A::ToggleCounters, K::Pressed, "C", "counters overlay on / off" },
    { { "i" }, A::ToggleImpostors, K::Pressed, "I", "impostors / splats" },
    { { "o" }, A::ToggleClouds, K::Pressed, "O", "clouds on / off" },
    { { "p" }, A::Screenshot, K::Pressed, "P", "save a screenshot (PNG)" },
    { { "h" }, A::Help, K::Pressed, "H", "print this key map" },
    { { "escape" }, A::Quit, K::Pressed, "Esc", "quit (or close the window)" },
  };
}

std::string lower(std::string_view text)
{
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}
} // namespace

const std::vector<ViewerKeyBinding>& viewerKeyMap()
{
  static const std::vector<ViewerKeyBinding> map = makeKeyMap();
  return map;
}

std::optional<ViewerAction> viewerActionForKey(std::string_view keyName)
{
  for (const ViewerKeyBinding& b : viewerKeyMap())
  {
    if (std::find(b.keys.begin(), b.keys.end(), keyName) != b.keys.end())
    {
      return b.action;
    }
  }
  return std::nullopt;
}

ViewerActionKind viewerActionKind(ViewerAction action)
{
  for (const ViewerKeyBinding& b : viewerKeyMap())
  {
    if (b.action == action)
    {
      return b.kind;
    }
  }
  return ViewerActionKind::Pressed;
}

std::string viewerKeyMapText()
{
  std::ostringstream out;
  out << "keys:\n";
  for (const ViewerKeyBinding& b : viewerKeyMap())
  {
    std::string key = b.label;
    key.resize(std::max<std::size_t>(key.size(), 7), ' ');
    out << "  " << key << "  " << b.description << "\n";
  }
  out << "  drag     look around (left mouse button)\n";
  return out.str();
}

std::string viewerKeyName(std::string_view keySym)
{
  if (keySym.empty())
  {
    return {};
  }
  if (keySym == "Shift_L" || keySym == "Shift_R")
  {
    return "shift";
  }
  if (keySym == "bracketleft" || keySym == "braceleft")
  {
    return "[";
  }
  if (keySym == "bracketright" || keySym == "braceright")
  {
    return "]";
  }
  if (keySym == "plus" || keySym == "equal" || keySym == "KP_Add")
  {
    return "+";
  }
  if (keySym == "minus" || keySym == "underscore" || keySym == "KP_Subtract")
  {
    return "-";
  }
  return lower(keySym);
}

FreeFlightInput freeFlightInputFor(std::span<const ViewerAction> held)
{
  const auto has = [&](ViewerAction a) {
    return std::find(held.begin(), held.end(), a) != held.end() ? 1.0 : 0.0;
  };
  FreeFlightInput input;
  input.thrust = has(A::Forward) - has(A::Back);
  input.yaw = has(A::YawRight) - has(A::YawLeft);
  input.pitch = has(A::NoseUp) - has(A::NoseDown);
  input.roll = has(A::RollRight) - has(A::RollLeft);
  input.climb = has(A::Climb) - has(A::Descend);
  input.fast = has(A::Fast) > 0.0;
  return input;
}

double viewerTimeStepS(ViewerAction action, bool fast)
{
  const double step = fast ? 10800.0 : 1800.0;
  if (action == A::TimeBack)
  {
    return -step;
  }
  if (action == A::TimeForward)
  {
    return step;
  }
  return 0.0;
}

double viewerSpeedFactor(ViewerAction action)
{
  if (action == A::SpeedUp)
  {
    return 2.0;
  }
  if (action == A::SpeedDown)
  {
    return 0.5;
  }
  return 1.0;
}

} // namespace cloudlayer
