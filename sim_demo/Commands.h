#pragma once
// sim_demo's subcommands (CONTRACTS.md §1). Each returns the exit code; bad input throws
// cloudlayer::InputError (exit 2), other failures cloudlayer::RuntimeFailure (exit 1).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cloudlayer/Backend.h"
#include "CommandLine.h"

namespace sim_demo
{

using Args = std::vector<std::string>;

int runCommand(const Args& args);
int benchCommand(const Args& args);
int viewCommand(const Args& args);
int shadeCommand(const Args& args);
int sunCommand(const Args& args);
int weatherCommand(const Args& args);
int explainCommand(const Args& args);
int accuracyCommand(const Args& args);
/// Commands whose issue has not landed yet: `--help` works; running them says which issue.
int pendingCommand(const std::string& name, const Args& args);

/// The `--backend` option every rendering command takes.
OptionSpec backendOption();
/// Applies CONTRACTS.md §2 to the parsed `--backend`, CLOUDLAYER_BACKEND and the scene's
/// `render.backend` (when the command flies a scene).
cloudlayer::BackendChoice chooseBackend(const ParsedArgs& parsed, bool windowCommand,
  const std::optional<std::string>& sceneBackend = std::nullopt);

/// The scene `sim_demo run` and `view` fly without a SCENE argument.
inline constexpr const char* DEFAULT_SCENE = "fair_weather_flyby";
/// SCENE as CONTRACTS.md §1 reads it: a path (with a '/' or ending in .toml), else a bare name
/// for config/scenes/NAME.toml (in the current folder, then in the source tree's config/).
/// Throws InputError `scene 'NAME': no such file ...`.
std::filesystem::path resolveScenePath(const std::string& scene);

/// Writes `text` to `path`; throws RuntimeFailure when it cannot.
void writeText(const std::string& path, const std::string& text);

} // namespace sim_demo
