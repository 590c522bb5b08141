#include "cloudlayer/KeyScript.h"

#include <algorithm>
#include <charconv>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Suggest.h"

namespace cloudlayer
{

namespace
{
constexpr int MAX_COUNT = 100000;

std::vector<std::string> knownKeyNames()
{
  std::vector<std::string> names{ "wait", "esc" };
  for (const ViewerKeyBinding& b : viewerKeyMap())
  {
    names.insert(names.end(), b.keys.begin(), b.keys.end());
  }
  return names;
}
} // namespace

KeyScript KeyScript::parse(std::string_view text, std::string_view context)
{
  KeyScript script;
  if (text.empty())
  {
    return script;
  }
  std::size_t index = 0;
  std::size_t begin = 0;
  while (begin <= text.size())
  {
    const std::size_t comma = text.find(',', begin);
    const std::size_t end = comma == std::string_view::npos ? text.size() : comma;
    const std::string_view item = text.substr(begin, end - begin);
    ++index;
    const auto fail = [&](const std::string& expected, std::string_view found) {
      throw InputError(std::string(context) + ": item " + std::to_string(index) + " '" +
        std::string(item) + "': expected " + expected + ", found '" + std::string(found) + "'");
    };
    // KEY[:N]; a key may itself be ':'-free, so the last ':' separates the count.
    std::string_view keyPart = item;
    int count = 1;
    if (const std::size_t colon = item.rfind(':'); colon != std::string_view::npos)
    {
      keyPart = item.substr(0, colon);
      const std::string_view digits = item.substr(colon + 1);
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), count);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || count < 1 ||
        count > MAX_COUNT)
      {
        fail("a count in [1, " + std::to_string(MAX_COUNT) + "] after ':'", digits);
      }
    }
    KeyScriptItem parsed;
    parsed.count = count;
    std::string name = viewerKeyName(keyPart);
    if (name.rfind("shift+", 0) == 0 && name.size() > 6)
    {
      parsed.shift = true;
      name = viewerKeyName(keyPart.substr(6));
    }
    if (name == "esc")
    {
      name = "escape";
    }
    if (name == "wait" && !parsed.shift)
    {
      parsed.wait = true;
    }
    else
    {
      const auto action = viewerActionForKey(name);
      if (!action)
      {
        std::string expected = "a key of the key map (sim_demo view --help) or wait";
        if (const auto near = name.empty() ? std::nullopt : suggestNearest(name, knownKeyNames()))
        {
          expected += " (did you mean '" + *near + "'?)";
        }
        fail(expected, keyPart);
      }
      parsed.action = *action;
    }
    parsed.key = parsed.wait ? std::string() : name;
    script.mStart.push_back(script.mFrames);
    script.mFrames += parsed.count;
    script.mItems.push_back(parsed);
    if (comma == std::string_view::npos)
    {
      break;
    }
    begin = comma + 1;
  }
  return script;
}

KeyScriptFrame KeyScript::at(long long frame) const
{
  KeyScriptFrame out;
  if (frame < 0 || frame >= mFrames)
  {
    return out;
  }
  // The item holding `frame`: the last start at or before it.
  const auto it = std::upper_bound(mStart.begin(), mStart.end(), frame);
  const KeyScriptItem& item = mItems[std::size_t(it - mStart.begin()) - 1];
  if (item.wait)
  {
    return out;
  }
  if (item.shift)
  {
    out.held.push_back(ViewerAction::Fast);
  }
  if (viewerActionKind(item.action) == ViewerActionKind::Held)
  {
    out.held.push_back(item.action);
  }
  else
  {
    out.pressed.push_back(item.action);
  }
  return out;
}

} // namespace cloudlayer
