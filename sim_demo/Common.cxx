#include <cstdlib>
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

} // namespace sim_demo
