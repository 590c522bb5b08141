#pragma once
// The cloud types of CONTRACTS.md §3, by their exact strings.
#include <array>
#include <optional>
#include <string_view>

namespace cloudlayer
{

enum class CloudType
{
  CumulusHumilis,
  CumulusMediocris,
  CumulusCongestus,
  Cumulonimbus,
  Stratocumulus,
  Stratus,
  Altocumulus,
  Cirrus,
};

inline constexpr std::array<CloudType, 8> ALL_CLOUD_TYPES = { CloudType::CumulusHumilis,
  CloudType::CumulusMediocris, CloudType::CumulusCongestus, CloudType::Cumulonimbus,
  CloudType::Stratocumulus, CloudType::Stratus, CloudType::Altocumulus, CloudType::Cirrus };

/// "cumulus_humilis", ..., "cirrus".
std::string_view cloudTypeName(CloudType type);

/// The exact strings of CONTRACTS.md §3; "cumulus" is accepted as cumulus_mediocris.
/// std::nullopt for anything else.
std::optional<CloudType> parseCloudType(std::string_view name);

} // namespace cloudlayer
