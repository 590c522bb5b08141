// `sim_demo explain SCENE [--json]`: the effect plan of a scene (cloudlayer/EffectPlan.h), one
// line per effect with on/off and the reason. SCENE is a path, or a bare name resolving to
// config/scenes/NAME.toml (CONTRACTS.md §1).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cloudlayer/CloudPassPlan.h"
#include "cloudlayer/EffectPlan.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/SceneFile.h"

#include "Commands.h"

namespace sim_demo
{

namespace fs = std::filesystem;

namespace
{
CommandSpec explainSpec()
{
  return { "explain", "sim_demo explain SCENE [--json]",
    "The effect plan of a scene: which effects are simulated, each with the reason (the numbers\n"
    "that decided it), and the cloud pass counter (CONTRACTS.md §7) that is 0 while the effect is\n"
    "off (split_clouds stays 0 until the pass splits clouds; '-': none, the effect is the\n"
    "caller's work before the pass or not implemented by it: cloudlayer/CloudPassPlan.h).\n"
    "SCENE is a scene file, or a bare NAME for config/scenes/NAME.toml.",
    { { "--json", "", "print the plan as JSON: {\"scene\", \"effects\": [{\"name\", \"on\", \"reason\",\n"
      "                          \"honoured_by\", \"counters\"}],\n"
      "                          \"layers\": [{\"index\", \"sun_lit\", \"moon_lit\"}]}" } },
    1, "SCENE" };
}

fs::path resolveScene(const std::string& scene)
{
  const bool bareName = scene.find('/') == std::string::npos && fs::path(scene).extension() != ".toml";
  const fs::path path = bareName ? fs::path("config/scenes") / (scene + ".toml") : fs::path(scene);
  if (bareName && !fs::exists(path))
  {
    throw cloudlayer::InputError(
      "scene '" + scene + "': no such file (looked for " + path.string() + ")");
  }
  return path;
}
// The counters an effect is proved by, as a list ("a, b" -> ["a", "b"]).
std::vector<std::string> counterList(std::string_view counters)
{
  std::vector<std::string> list;
  while (!counters.empty())
  {
    const auto comma = counters.find(',');
    std::string_view part = counters.substr(0, comma);
    while (!part.empty() && part.front() == ' ')
    {
      part.remove_prefix(1);
    }
    list.emplace_back(part);
    counters = comma == std::string_view::npos ? std::string_view{} : counters.substr(comma + 1);
  }
  return list;
}

// The first counter that proves `effect`, "-" for none.
std::string primaryCounter(const std::string& effect)
{
  const std::vector<std::string> list = counterList(cloudlayer::effectCounterProof(effect).counters);
  return list.empty() ? std::string("-") : list.front();
}
} // namespace

int explainCommand(const Args& args)
{
  const CommandSpec spec = explainSpec();
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  if (parsed.positionals.empty())
  {
    throw cloudlayer::InputError(
      "sim_demo explain: expected a SCENE, found nothing (see sim_demo explain --help)");
  }
  const fs::path path = resolveScene(parsed.positionals.front());
  const cloudlayer::Scene scene = cloudlayer::loadSceneFile(path);
  const cloudlayer::EffectPlan plan = cloudlayer::planEffects(cloudlayer::effectPlanInputsForScene(scene));

  if (parsed.has("--json"))
  {
    nlohmann::ordered_json j;
    j["scene"] = cloudlayer::escapeForMessage(path.string());
    j["effects"] = nlohmann::ordered_json::array();
    for (const cloudlayer::EffectDecision& e : plan.effects)
    {
      const cloudlayer::EffectCounterProof& proof = cloudlayer::effectCounterProof(e.name);
      j["effects"].push_back({ { "name", e.name }, { "on", e.on }, { "reason", e.reason },
        { "honoured_by", cloudlayer::effectHonouredByName(proof.how) },
        { "counters", counterList(proof.counters) } });
    }
    j["layers"] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < plan.layers.size(); ++i)
    {
      j["layers"].push_back({ { "index", i }, { "sun_lit", plan.layers[i].sunLit },
        { "moon_lit", plan.layers[i].moonLit } });
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::size_t width = 6;
  for (const cloudlayer::EffectDecision& e : plan.effects)
  {
    width = std::max(width, e.name.size());
  }
  std::cout << "effect plan for " << cloudlayer::escapeForMessage(path.string()) << "\n\n";
  std::size_t counterWidth = 7;
  for (const cloudlayer::EffectDecision& e : plan.effects)
  {
    counterWidth = std::max(counterWidth, primaryCounter(e.name).size());
  }
  std::cout << "effect" << std::string(width - 6 + 2, ' ') << "on   counter"
            << std::string(counterWidth - 7 + 2, ' ') << "reason\n";
  for (const cloudlayer::EffectDecision& e : plan.effects)
  {
    const std::string counter = primaryCounter(e.name);
    std::cout << e.name << std::string(width - e.name.size() + 2, ' ') << (e.on ? "on   " : "off  ")
              << counter << std::string(counterWidth - counter.size() + 2, ' ') << e.reason << "\n";
  }
  return 0;
}

} // namespace sim_demo
