#pragma once
// The sRGB transfer function, exactly as IEC 61966-2-1:1999 defines it: linear values in [0, 1]
// to encoded values in [0, 1] and back, and 8-bit quantisation. Linear RGB here is the
// renderer's R, G, B (Atmosphere.h's 680/550/440 nm samples taken as sRGB primaries: an
// approximation; no colour-matching is done).
#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

namespace cloudlayer
{

/// 12.92 c for c <= 0.0031308, else 1.055 c^(1/2.4) - 0.055. Input clamped to [0, 1]; NaN gives 0.
double srgbEncode(double linear);

/// v / 12.92 for v <= 0.04045, else ((v + 0.055) / 1.055)^2.4. Input clamped to [0, 1]; NaN 0.
double srgbDecode(double encoded);

/// round(255 * srgbEncode(c)) per channel.
std::array<std::uint8_t, 3> srgb8(const glm::dvec3& linear);

/// The linear value of an 8-bit code: srgbDecode(code / 255).
double srgb8ToLinear(std::uint8_t code);

} // namespace cloudlayer
