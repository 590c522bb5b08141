#include "cloudlayer/CloudType.h"

namespace cloudlayer
{

std::string_view cloudTypeName(CloudType type)
{
  switch (type)
  {
    case CloudType::CumulusHumilis:
      return "cumulus_humilis";
    case CloudType::CumulusMediocris:
      return "cumulus_mediocris";
    case CloudType::CumulusCongestus:
      return "cumulus_congestus";
    case CloudType::Cumulonimbus:
      return "cumulonimbus";
    case CloudType::Stratocumulus:
      return "stratocumulus";
    case CloudType::Stratus:
      return "stratus";
    case CloudType::Altocumulus:
      return "altocumulus";
    case CloudType::Cirrus:
      return "cirrus";
  }
  return "cumulus_mediocris";
}

std::optional<CloudType> parseCloudType(std::string_view name)
{
  if (name == "cumulus")
  {
    return CloudType::CumulusMediocris;
  }
  for (CloudType type : ALL_CLOUD_TYPES)
  {
    if (name == cloudTypeName(type))
    {
      return type;
    }
  }
  return std::nullopt;
}

} // namespace cloudlayer
