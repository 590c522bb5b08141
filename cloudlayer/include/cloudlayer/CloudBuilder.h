#pragma once
// Cloud builders: deterministic from a seed, one per cloud type of CONTRACTS.md §3. Each fills
// shaped volumes (clusters of ellipsoids or metaballs; a flat base; a domed, towering or anvil
// top; sheets for stratus) with particles of varying size and density, with sizes and particle
// counts like real clouds (a cumulus mediocris is about 1 km across).
#include <cstddef>
#include <cstdint>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudType.h"

namespace cloudlayer
{

struct CloudBuildOptions
{
  CloudType type = CloudType::CumulusMediocris;
  std::uint64_t seed = 1;
  double sizeScale = 1.0;         ///< a bigger cloud of the same air: scales positions, radii and tau, in (0, 100]
  double densityScale = 1.0;      ///< scales every tau, in (0, 100]
  double particleSizeScale = 1.0; ///< scales every radius, in (0, 100]
  /// Particles to make; 0 means the type's default (defaultParticleCount). At most 5,000,000.
  std::size_t particleCount = 0;
};

/// The particle count a type gets by default.
std::size_t defaultParticleCount(CloudType type);

/// Builds a cloud. The same options give bit-identical particles on every run and platform
/// (own pseudo-random generator, no std:: distributions). Throws std::invalid_argument naming
/// the bad option (out of range or NaN). Positions: metres, z up, the origin at the centre of
/// the cloud's base (z = 0 is the flat base for the cumuliform types).
Particles buildCloud(const CloudBuildOptions& options);

} // namespace cloudlayer
