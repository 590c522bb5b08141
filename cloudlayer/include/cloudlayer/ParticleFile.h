#pragma once
// The particle file format (documented in docs/particle-format.md), and the CSV of
// CONTRACTS.md §9 (header `x,y,z,radius,tau,albedo`), so that clouds made by hand or by other
// tools load and save.
#include <filesystem>
#include <string>
#include <string_view>

#include "cloudlayer/Cloud.h"

namespace cloudlayer
{

/// Loads a particle file: the project's format, or the CSV (recognised by its header line).
/// Throws cloudlayer::InputError `FILE:LINE:COL: error: KEY: expected ..., found ...` on a bad
/// file (missing, unreadable, malformed, NaN/inf, out-of-range values), never a partial cloud.
Particles loadParticleFile(const std::filesystem::path& path);

/// Parses the text of a particle file; `fileName` is used in error messages.
Particles parseParticleText(std::string_view text, std::string_view fileName);

/// Writes the project's format; loading it back gives bit-identical particles. Throws
/// cloudlayer::InputError for invalid particles (validateParticles: a file that could not be
/// read back is never written) and cloudlayer::RuntimeFailure when the file cannot be written.
void saveParticleFile(const Particles& particles, const std::filesystem::path& path);

/// The text saveParticleFile writes.
std::string formatParticleText(const Particles& particles);

} // namespace cloudlayer
