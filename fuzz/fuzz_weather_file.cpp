// libFuzzer target: any bytes as a configuration file. ConfigDocument::parse and the weather
// and scene file readers either succeed or throw InputError with a one-line printable message;
// the generic walk reads every value of every table with each typed accessor, so the validation
// layer's type and range checks see every kind of value. Another exception, a sanitizer report or a
// broken invariant is a bug.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/SceneFile.h"
#include "cloudlayer/WeatherFile.h"
#include "FuzzChecks.h"

namespace
{
const std::vector<std::string> CHOICES{ "stratus", "cumulus", "everywhere" };

// Every accessor on every value, each failure an InputError that must be well formed.
void walk(const cloudlayer::ConfigValue& value, int depth)
{
  if (depth > 64)
  {
    return;
  }
  auto attempt = [](auto&& read)
  {
    try
    {
      read();
    }
    catch (const cloudlayer::InputError& e)
    {
      checkMessage(e.what());
    }
  };
  checkMessage("error: " + cloudlayer::escapeForMessage(value.describe()));
  attempt([&] { value.number(cloudlayer::NumberRange::closed(-90.0, 90.0, "degrees")); });
  attempt([&] { value.number(cloudlayer::NumberRange::above(0.0)); });
  attempt([&] { value.integer(0, 8); });
  attempt([&] { value.string(); });
  attempt([&] { value.choice(CHOICES); });
  attempt([&] { value.boolean(); });
  attempt([&] { value.array(1, 3); });
  if (value.isArray())
  {
    for (const cloudlayer::ConfigValue& element : value.array())
    {
      walk(element, depth + 1);
    }
  }
  if (value.isTable())
  {
    const cloudlayer::ConfigTable table = value.table();
    attempt([&] { table.checkKeys({ "type", "layers", "base_agl_ft" }); });
    attempt([&] { table.whichOf({ "metar", "layers" }, true); });
    attempt([&] { table.tables("layers", 1); });
    attempt([&] { table.number("lat", cloudlayer::NumberRange::finite()); });
    for (const std::string& key : table.keys())
    {
      walk(*table.find(key), depth + 1);
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try
  {
    const cloudlayer::ConfigDocument document =
      cloudlayer::ConfigDocument::parse(text, "fuzz.toml");
    walk(document.root().value(), 0);
    try
    {
      cloudlayer::readWeatherFile(document);
    }
    catch (const cloudlayer::InputError& e)
    {
      checkMessage(e.what());
    }
    // As a scene. Its bare weather and path names resolve under /nonexistent, to nothing; an
    // input with a '/' could name a real file (an absolute path), so it is not read as a scene,
    // to keep the fuzzer away from the machine's files.
    if (text.find('/') == std::string_view::npos)
    {
      try
      {
        cloudlayer::readSceneFile(document, "/nonexistent/scenes", "/nonexistent");
      }
      catch (const cloudlayer::InputError& e)
      {
        checkMessage(e.what());
      }
    }
  }
  catch (const cloudlayer::InputError& e)
  {
    checkMessage(e.what());
  }
  return 0;
}
