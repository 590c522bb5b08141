#pragma once
// Which rendering backend to start: the selection rule of CONTRACTS.md §2 as a pure function.
// `--backend` flag > CLOUDLAYER_BACKEND > the scene's render.backend > auto. `auto` tries EGL
// then OSMesa for headless commands, X for window commands.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cloudlayer
{

enum class BackendKind
{
  Egl,
  OSMesa,
  X,
  Auto,
};

/// The name used on the command line and in files: "egl", "osmesa", "x", "auto".
std::string_view backendName(BackendKind kind);

/// Parses an exact, lower-case backend name; std::nullopt for anything else.
std::optional<BackendKind> parseBackendName(std::string_view name);

/// Where the winning request came from.
enum class BackendSource
{
  Flag,
  Environment,
  Scene,
  Default,
};

std::string_view backendSourceName(BackendSource source);

/// The requests at each level; an empty optional means "not given at that level". Values are
/// raw strings so that an unknown name is reported with the level it came from.
struct BackendRequests
{
  std::optional<std::string> flag;        ///< `--backend NAME`
  std::optional<std::string> environment; ///< CLOUDLAYER_BACKEND (an empty value counts as unset)
  std::optional<std::string> scene;       ///< the scene's render.backend
  bool windowCommand = false;             ///< `view`, `run --window`
};

struct BackendChoice
{
  BackendKind requested = BackendKind::Auto; ///< what the winning level asked for
  BackendSource source = BackendSource::Default;
  std::vector<BackendKind> candidates; ///< what to try, in order (never contains Auto)
};

/// Applies the selection rule. Throws InputError (`error: unknown backend 'NAME' from
/// --backend: expected one of egl, osmesa, x, auto`) when the winning level names an unknown
/// backend; levels below the winner are not examined.
BackendChoice resolveBackend(const BackendRequests& requests);

} // namespace cloudlayer
