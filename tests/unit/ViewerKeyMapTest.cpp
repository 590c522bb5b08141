// Unit tests of cloudlayer/ViewerKeyMap.h (the keys of `sim_demo view`) and
// cloudlayer/KeyScript.h (its scripted input).
#include "cloudlayer/ViewerKeyMap.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "cloudlayer/Errors.h"
#include "cloudlayer/KeyScript.h"

namespace
{

using cloudlayer::ViewerAction;
using cloudlayer::ViewerActionKind;

TEST(ViewerKeyMap, EveryKeyNameIsBoundOnceAndEveryActionHasAKey)
{
  std::set<std::string> keys;
  std::set<ViewerAction> actions;
  for (const auto& b : cloudlayer::viewerKeyMap())
  {
    for (const std::string& k : b.keys)
    {
      EXPECT_TRUE(keys.insert(k).second) << "key '" << k << "' bound twice";
      EXPECT_EQ(cloudlayer::viewerActionForKey(k), b.action);
    }
    EXPECT_TRUE(actions.insert(b.action).second);
  }
  EXPECT_EQ(actions.size(), std::size_t(ViewerAction::Quit) + 1);
}

TEST(ViewerKeyMap, FlightSimulatorLayout)
{
  const std::vector<std::pair<std::string, ViewerAction>> expected{ { "w", ViewerAction::Forward },
    { "s", ViewerAction::Back }, { "a", ViewerAction::YawLeft }, { "d", ViewerAction::YawRight },
    { "up", ViewerAction::NoseDown }, { "down", ViewerAction::NoseUp },
    { "left", ViewerAction::RollLeft }, { "right", ViewerAction::RollRight },
    { "e", ViewerAction::Climb }, { "q", ViewerAction::Descend }, { "shift", ViewerAction::Fast },
    { "[", ViewerAction::TimeBack }, { "]", ViewerAction::TimeForward },
    { "c", ViewerAction::ToggleCounters }, { "i", ViewerAction::ToggleImpostors },
    { "p", ViewerAction::Screenshot }, { "escape", ViewerAction::Quit } };
  for (const auto& [key, action] : expected)
  {
    EXPECT_EQ(cloudlayer::viewerActionForKey(key), action) << key;
  }
  EXPECT_FALSE(cloudlayer::viewerActionForKey("z"));
  EXPECT_EQ(cloudlayer::viewerActionKind(ViewerAction::Forward), ViewerActionKind::Held);
  EXPECT_EQ(cloudlayer::viewerActionKind(ViewerAction::TimeForward), ViewerActionKind::Pressed);
}

TEST(ViewerKeyMap, KeyNamesFromX11KeySyms)
{
  EXPECT_EQ(cloudlayer::viewerKeyName("W"), "w"); // shift+w: shift is its own key
  EXPECT_EQ(cloudlayer::viewerKeyName("w"), "w");
  EXPECT_EQ(cloudlayer::viewerKeyName("Up"), "up");
  EXPECT_EQ(cloudlayer::viewerKeyName("Shift_L"), "shift");
  EXPECT_EQ(cloudlayer::viewerKeyName("Shift_R"), "shift");
  EXPECT_EQ(cloudlayer::viewerKeyName("bracketleft"), "[");
  EXPECT_EQ(cloudlayer::viewerKeyName("braceleft"), "["); // shift+[
  EXPECT_EQ(cloudlayer::viewerKeyName("braceright"), "]");
  EXPECT_EQ(cloudlayer::viewerKeyName("equal"), "+");
  EXPECT_EQ(cloudlayer::viewerKeyName("KP_Subtract"), "-");
  EXPECT_EQ(cloudlayer::viewerKeyName("Escape"), "escape");
  EXPECT_EQ(cloudlayer::viewerKeyName(""), "");
}

TEST(ViewerKeyMap, TablePrintsEveryBinding)
{
  const std::string text = cloudlayer::viewerKeyMapText();
  for (const auto& b : cloudlayer::viewerKeyMap())
  {
    EXPECT_NE(text.find("  " + b.label + " "), std::string::npos) << b.label;
    EXPECT_NE(text.find(b.description), std::string::npos) << b.description;
  }
  EXPECT_NE(text.find("drag"), std::string::npos);
}

TEST(ViewerKeyMap, HeldKeysBecomeCameraInput)
{
  const std::vector<ViewerAction> held{ ViewerAction::Forward, ViewerAction::YawLeft,
    ViewerAction::NoseDown, ViewerAction::RollRight, ViewerAction::Climb, ViewerAction::Fast,
    ViewerAction::TimeForward };
  const auto in = cloudlayer::freeFlightInputFor(held);
  EXPECT_EQ(in.thrust, 1.0);
  EXPECT_EQ(in.yaw, -1.0);
  EXPECT_EQ(in.pitch, -1.0);
  EXPECT_EQ(in.roll, 1.0);
  EXPECT_EQ(in.climb, 1.0);
  EXPECT_TRUE(in.fast);
  const std::vector<ViewerAction> opposite{ ViewerAction::Forward, ViewerAction::Back,
    ViewerAction::Climb, ViewerAction::Descend };
  const auto none = cloudlayer::freeFlightInputFor(opposite);
  EXPECT_EQ(none.thrust, 0.0);
  EXPECT_EQ(none.climb, 0.0);
  EXPECT_FALSE(none.fast);
}

TEST(ViewerKeyMap, TimeAndSpeedSteps)
{
  EXPECT_EQ(cloudlayer::viewerTimeStepS(ViewerAction::TimeBack, false), -1800.0);
  EXPECT_EQ(cloudlayer::viewerTimeStepS(ViewerAction::TimeForward, false), 1800.0);
  EXPECT_EQ(cloudlayer::viewerTimeStepS(ViewerAction::TimeForward, true), 10800.0);
  EXPECT_EQ(cloudlayer::viewerTimeStepS(ViewerAction::Forward, true), 0.0);
  EXPECT_EQ(cloudlayer::viewerSpeedFactor(ViewerAction::SpeedUp), 2.0);
  EXPECT_EQ(cloudlayer::viewerSpeedFactor(ViewerAction::SpeedDown), 0.5);
  EXPECT_EQ(cloudlayer::viewerSpeedFactor(ViewerAction::Quit), 1.0);
}

TEST(KeyScript, ItemsRunOneAfterAnother)
{
  const auto script = cloudlayer::KeyScript::parse("W:3,]:2,c,wait:2,shift+a:2,Up,+");
  EXPECT_EQ(script.frames(), 3 + 2 + 1 + 2 + 2 + 1 + 1);
  for (int f = 0; f < 3; ++f)
  {
    const auto frame = script.at(f);
    EXPECT_EQ(frame.held, std::vector<ViewerAction>{ ViewerAction::Forward }) << f;
    EXPECT_TRUE(frame.pressed.empty());
  }
  EXPECT_EQ(script.at(3).pressed, std::vector<ViewerAction>{ ViewerAction::TimeForward });
  EXPECT_EQ(script.at(4).pressed, std::vector<ViewerAction>{ ViewerAction::TimeForward });
  EXPECT_EQ(script.at(5).pressed, std::vector<ViewerAction>{ ViewerAction::ToggleCounters });
  EXPECT_TRUE(script.at(6).held.empty());
  EXPECT_TRUE(script.at(7).pressed.empty());
  const std::vector<ViewerAction> shiftA{ ViewerAction::Fast, ViewerAction::YawLeft };
  EXPECT_EQ(script.at(8).held, shiftA);
  EXPECT_EQ(script.at(9).held, shiftA);
  EXPECT_EQ(script.at(10).held, std::vector<ViewerAction>{ ViewerAction::NoseDown });
  EXPECT_EQ(script.at(11).pressed, std::vector<ViewerAction>{ ViewerAction::SpeedUp });
  EXPECT_TRUE(script.at(12).held.empty() && script.at(12).pressed.empty());
  EXPECT_TRUE(script.at(-1).held.empty());
  EXPECT_EQ(cloudlayer::KeyScript::parse("").frames(), 0);
  EXPECT_EQ(cloudlayer::KeyScript::parse("esc").at(0).pressed,
    std::vector<ViewerAction>{ ViewerAction::Quit });
}

void expectScriptError(const std::string& text, const std::string& message)
{
  try
  {
    cloudlayer::KeyScript::parse(text, "sim_demo view: --keys");
    FAIL() << "expected InputError for '" << text << "'";
  }
  catch (const cloudlayer::InputError& e)
  {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(KeyScript, BadItemsAreNamed)
{
  expectScriptError("w:3,x:2", "error: sim_demo view: --keys: item 2 'x:2': expected a key of the "
                               "key map (sim_demo view --help) or wait (did you mean 'w'?), found 'x'");
  expectScriptError("w:0", "error: sim_demo view: --keys: item 1 'w:0': expected a count in "
                           "[1, 100000] after ':', found '0'");
  expectScriptError("w:2x", "error: sim_demo view: --keys: item 1 'w:2x': expected a count in "
                            "[1, 100000] after ':', found '2x'");
  expectScriptError("w,,c", "error: sim_demo view: --keys: item 2 '': expected a key of the key "
                            "map (sim_demo view --help) or wait, found ''");
}

} // namespace
