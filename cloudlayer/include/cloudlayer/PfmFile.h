#pragma once
// Portable Float Map files (linear RGB, 32-bit little-endian floats, rows bottom to top), as
// `sim_demo shade` writes its linear-radiance images (CONTRACTS.md §9).
#include <filesystem>

#include "cloudlayer/SplatImage.h"

namespace cloudlayer
{

/// Writes `image` as an RGB PFM ("PF", scale -1: little-endian). Throws RuntimeFailure when the
/// file cannot be written.
void writePfm(const LinearImage& image, const std::filesystem::path& path);

/// Reads an RGB PFM of either byte order. Throws InputError naming the file on anything else.
LinearImage readPfm(const std::filesystem::path& path);

} // namespace cloudlayer
