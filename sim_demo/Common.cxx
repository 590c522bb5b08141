#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cloudlayer/Errors.h"
#include "Commands.h"

namespace sim_demo
{

OptionSpec backendOption()
{
  return { "--backend", "NAME",
    "egl|osmesa|x|auto (else CLOUDLAYER_BACKEND, else auto: EGL then OSMesa headless, X for windows)" };
}

cloudlayer::BackendChoice chooseBackend(const ParsedArgs& parsed, bool windowCommand,
  const std::optional<std::string>& sceneBackend)
{
  cloudlayer::BackendRequests requests;
  requests.flag = parsed.value("--backend");
  if (const char* env = std::getenv("CLOUDLAYER_BACKEND"))
  {
    requests.environment = env;
  }
  requests.scene = sceneBackend;
  requests.windowCommand = windowCommand;
  return cloudlayer::resolveBackend(requests);
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
  {
    throw cloudlayer::RuntimeFailure("cannot write " + path);
  }
}

std::filesystem::path resolveScenePath(const std::string& scene)
{
  namespace fs = std::filesystem;
  const bool bareName = scene.find('/') == std::string::npos &&
    fs::path(scene).extension() != ".toml";
  if (!bareName)
  {
    if (!fs::exists(scene))
    {
      throw cloudlayer::InputError("scene '" + scene + "': no such file");
    }
    return scene;
  }
  const fs::path local = fs::path("config/scenes") / (scene + ".toml");
  if (fs::exists(local))
  {
    return local;
  }
#ifdef CLOUDLAYER_CONFIG_DIR
  // The source tree's config/, for a sim_demo run from elsewhere (the build tree, the tests).
  const fs::path shipped = fs::path(CLOUDLAYER_CONFIG_DIR) / "scenes" / (scene + ".toml");
  if (fs::exists(shipped))
  {
    return shipped;
  }
#endif
  throw cloudlayer::InputError("scene '" + scene + "': no such file (looked for " +
    local.string() + ")");
}

} // namespace sim_demo
