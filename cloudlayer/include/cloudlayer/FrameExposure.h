#pragma once
// From linear radiance to the 8-bit frame, as the GL splats do it until the sky and tone-mapping
// work lands: a value is multiplied by an exposure and written as is — the frame holds
// exposure x linear radiance (sun irradiance 1), clamped to [0, 1], quantised to 8 bits
// (round to nearest). There is no sRGB encoding and no tone curve: the clouds are composited in
// the same space VTK composites its own translucent geometry, the frame's values, and the CPU
// reference (compositeSplats) goes through this same function for comparisons.
#include <cstdint>
#include <vector>

#include "cloudlayer/SplatImage.h"

namespace cloudlayer
{

/// Exposure the splat renderer uses unless told otherwise: radiance written as is.
inline constexpr double DEFAULT_EXPOSURE = 1.0;

/// round(clamp(value * exposure, 0, 1) * 255). NaN gives 0. `exposure` >= 0.
std::uint8_t exposeTo8Bit(double value, double exposure);

/// The image exposed and quantised, RGB, rows bottom to top (as glReadPixels returns a frame).
std::vector<std::uint8_t> exposeTo8Bit(const LinearImage& image, double exposure);

} // namespace cloudlayer
