// `sim_demo explain SCENE [--json]`: the effect plan of a scene (cloudlayer/EffectPlan.h), one
// line per effect with on/off and the reason. SCENE is a path, or a bare name resolving to
// config/scenes/NAME.toml (CONTRACTS.md §1).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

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
    "that decided it). SCENE is a scene file, or a bare NAME for config/scenes/NAME.toml.",
    { { "--json", "", "print the plan as JSON: {\"scene\", \"effects\": [{\"name\", \"on\", \"reason\"}],\n"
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
      j["effects"].push_back({ { "name", e.name }, { "on", e.on }, { "reason", e.reason } });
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
  std::cout << "effect" << std::string(width - 6 + 2, ' ') << "on   reason\n";
  for (const cloudlayer::EffectDecision& e : plan.effects)
  {
    std::cout << e.name << std::string(width - e.name.size() + 2, ' ') << (e.on ? "on   " : "off  ")
              << e.reason << "\n";
  }
  return 0;
}

} // namespace sim_demo
