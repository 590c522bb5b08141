#include "cloudlayer/Backend.h"

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

std::string_view backendName(BackendKind kind)
{
  switch (kind)
  {
    case BackendKind::Egl:
      return "egl";
    case BackendKind::OSMesa:
      return "osmesa";
    case BackendKind::X:
      return "x";
    case BackendKind::Auto:
      return "auto";
  }
  return "auto";
}

std::optional<BackendKind> parseBackendName(std::string_view name)
{
  for (BackendKind kind : { BackendKind::Egl, BackendKind::OSMesa, BackendKind::X, BackendKind::Auto })
  {
    if (name == backendName(kind))
    {
      return kind;
    }
  }
  return std::nullopt;
}

std::string_view backendSourceName(BackendSource source)
{
  switch (source)
  {
    case BackendSource::Flag:
      return "--backend";
    case BackendSource::Environment:
      return "CLOUDLAYER_BACKEND";
    case BackendSource::Scene:
      return "the scene's render.backend";
    case BackendSource::Default:
      return "the default";
  }
  return "the default";
}

BackendChoice resolveBackend(const BackendRequests& requests)
{
  BackendChoice choice;
  const std::optional<std::string>* winner = nullptr;
  if (requests.flag)
  {
    winner = &requests.flag;
    choice.source = BackendSource::Flag;
  }
  else if (requests.environment && !requests.environment->empty())
  {
    winner = &requests.environment;
    choice.source = BackendSource::Environment;
  }
  else if (requests.scene)
  {
    winner = &requests.scene;
    choice.source = BackendSource::Scene;
  }

  if (winner)
  {
    const std::optional<BackendKind> kind = parseBackendName(**winner);
    if (!kind)
    {
      throw InputError("unknown backend '" + **winner + "' from " +
        std::string(backendSourceName(choice.source)) + ": expected one of egl, osmesa, x, auto");
    }
    choice.requested = *kind;
  }

  if (choice.requested == BackendKind::Auto)
  {
    if (requests.windowCommand)
    {
      choice.candidates = { BackendKind::X };
    }
    else
    {
      choice.candidates = { BackendKind::Egl, BackendKind::OSMesa };
    }
  }
  else
  {
    choice.candidates = { choice.requested };
  }
  return choice;
}

} // namespace cloudlayer
