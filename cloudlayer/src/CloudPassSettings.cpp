#include "cloudlayer/CloudPassSettings.h"

#include <cmath>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/SoftDepth.h"

namespace cloudlayer
{
namespace
{
[[noreturn]] void bad(std::string_view key, std::string_view expected, const std::string& found)
{
  throw InputError("cloud pass: " + std::string(key) + ": expected " + std::string(expected) +
    ", found " + found);
}

void checkRange(std::string_view key, double v, double lo, double hi, bool loOpen)
{
  const bool ok = std::isfinite(v) && (loOpen ? v > lo : v >= lo) && v <= hi;
  if (!ok)
  {
    bad(key,
      "a finite number " + std::string(loOpen ? "> " : ">= ") + formatNumber(lo) + " and <= " +
        formatNumber(hi),
      formatNumber(v));
  }
}

bool isPowerOfTwo(int v)
{
  return v >= 1 && (v & (v - 1)) == 0;
}
} // namespace

std::string_view cloudPassModeName(CloudPassMode mode)
{
  switch (mode)
  {
    case CloudPassMode::Auto: return "auto";
    case CloudPassMode::Splats: return "splats";
    case CloudPassMode::Impostors: return "impostors";
  }
  return "auto";
}

std::optional<CloudPassMode> parseCloudPassMode(std::string_view name)
{
  for (const CloudPassMode m : { CloudPassMode::Auto, CloudPassMode::Splats, CloudPassMode::Impostors })
  {
    if (cloudPassModeName(m) == name)
    {
      return m;
    }
  }
  return std::nullopt;
}

void validateCloudPassSettings(const CloudPassSettings& s)
{
  if (s.mode != CloudPassMode::Auto && s.mode != CloudPassMode::Splats &&
    s.mode != CloudPassMode::Impostors)
  {
    bad("mode", "auto, splats or impostors", std::to_string(int(s.mode)));
  }
  checkRange("impostorToleranceDeg", s.impostorToleranceDeg, 0.0, 10.0, true);
  if (!isPowerOfTwo(s.minImpostorResolution) || s.minImpostorResolution < 4 ||
    s.minImpostorResolution > 4096)
  {
    bad("minImpostorResolution", "a power of two in [4, 4096]",
      std::to_string(s.minImpostorResolution));
  }
  if (!isPowerOfTwo(s.maxImpostorResolution) || s.maxImpostorResolution < s.minImpostorResolution ||
    s.maxImpostorResolution > 4096)
  {
    bad("maxImpostorResolution",
      "a power of two in [minImpostorResolution (" + std::to_string(s.minImpostorResolution) +
        "), 4096]",
      std::to_string(s.maxImpostorResolution));
  }
  const std::uint64_t one = impostorTextureBytes(s.maxImpostorResolution);
  if (s.textureMemoryCapBytes < one)
  {
    bad("textureMemoryCapBytes",
      "at least one texture of maxImpostorResolution (" + std::to_string(one) + " bytes)",
      std::to_string(s.textureMemoryCapBytes));
  }
  if (s.regenerationPixelBudget < 1)
  {
    bad("regenerationPixelBudget", ">= 1 texel", std::to_string(s.regenerationPixelBudget));
  }
  checkRange("switchDistanceM", s.switchDistanceM, 0.0, 1.0e6, false);
  checkRange("hysteresisM", s.hysteresisM, 0.0, 1.0e6, false);
  checkRange("crossFadeSeconds", s.crossFadeSeconds, 0.0, 10.0, false);
  checkRange("nearFadeDistanceM", s.nearFadeDistanceM, 0.0, 1.0e4, false);
  if (!(s.nearOffscreenScale == 1.0 || s.nearOffscreenScale == 0.5 || s.nearOffscreenScale == 0.25))
  {
    bad("nearOffscreenScale", "1, 0.5 or 0.25", formatNumber(s.nearOffscreenScale));
  }
  if (s.outOfViewFrames < 1 || s.outOfViewFrames > 1000000)
  {
    bad("outOfViewFrames", "an integer in [1, 1000000]", std::to_string(s.outOfViewFrames));
  }
  checkRange("softDepthDistanceM", s.softDepthDistanceM, 0.0, MAX_SOFT_DEPTH_DISTANCE_M, false);
  checkRange("splitToleranceM", s.splitToleranceM, 0.0, 1.0e4, false);
  if (!(s.farFieldDistanceM == 0.0 ||
        (std::isfinite(s.farFieldDistanceM) && s.farFieldDistanceM >= 100.0 &&
          s.farFieldDistanceM <= 1.0e6)))
  {
    bad("farFieldDistanceM", "0 (off) or a finite number >= 100 and <= 1e+06",
      formatNumber(s.farFieldDistanceM));
  }
  if (s.farFieldAzimuthSectors < 1 || s.farFieldAzimuthSectors > 360)
  {
    bad("farFieldAzimuthSectors", "an integer in [1, 360]", std::to_string(s.farFieldAzimuthSectors));
  }
  checkRange("farFieldRingRatio", s.farFieldRingRatio, 1.05, 100.0, false);
  checkRange("impostorReplaceFadeSeconds", s.impostorReplaceFadeSeconds, 0.0, 10.0, false);
}

std::optional<FarFieldSettings> CloudPassSettings::farFieldSettings() const
{
  if (this->farFieldDistanceM == 0.0)
  {
    return std::nullopt;
  }
  FarFieldSettings f;
  f.farFieldDistanceM = this->farFieldDistanceM;
  f.azimuthSectors = this->farFieldAzimuthSectors;
  f.ringRatio = this->farFieldRingRatio;
  f.toleranceDeg = this->impostorToleranceDeg;
  return f;
}

} // namespace cloudlayer
