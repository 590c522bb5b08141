#pragma once
// Every setting of the cloud pass (vtkCloudLayerPass; DESIGN.md §2 "Impostors", "Fly-through"),
// its default and its range. validateCloudPassSettings checks them all and throws InputError
// naming the first bad one: `error: cloud pass: impostorToleranceDeg: expected a finite number
// > 0 and <= 10, found -1`.
#include <cstdint>
#include <optional>
#include <string_view>

#include "cloudlayer/CloudDrawMode.h"
#include "cloudlayer/FarFieldImpostors.h"
#include "cloudlayer/ImpostorPool.h"
#include "cloudlayer/ImpostorReplacementFade.h"
#include "cloudlayer/ImpostorRule.h"
#include "cloudlayer/SplitImpostor.h"

namespace cloudlayer
{

enum class CloudPassMode
{
  Auto,      ///< impostors, splats for the clouds the camera is in or near (CloudDrawMode.h)
  Splats,    ///< every cloud as splats (the reference)
  Impostors, ///< every cloud as an impostor, except one whose bounding sphere holds the eye
};

/// "auto", "splats", "impostors".
std::string_view cloudPassModeName(CloudPassMode mode);
/// The mode named `name`, empty for an unknown name.
std::optional<CloudPassMode> parseCloudPassMode(std::string_view name);

/// Default far-field distance of the cloud pass (metres). Measured on the far-field bench
/// (`sim_demo bench --cases farfield_impostors --far-field-distance M`: 2,539 cumulus
/// mediocris to 50 km, 300 frames, 1280x720, llvmpipe on the shared 2-core machine at load 11;
/// one run each, back to back, same binary; each run's own splat reference):
///   off (0):  mean 464 ms (8.0x faster than splats), p50 314, p99 5,805, PSNR 39.9 dB; the first
///             20 frames (10 warm-up + 10 measured) 105.6 s, 4.6-6.1 s each while 500-odd clouds
///             wait for their first captures as splats;
///   5 km:     mean 287 ms (10.3x), p50 287, p99 452, PSNR 39.6 dB; first 20 frames 7.4 s;
///   10 km:    mean 299 ms (12.0x), p50 268, p99 512, PSNR 40.0 dB; first 20 frames 12.7 s;
///   20 km (60 frames, before sectors were captured per side): first 16 frames 1.4-1.8 s each
///             (the 400-odd near clouds' first captures wait for the budget), p99 1,708.
/// 10 km: the best ratio to splats and PSNR of those measured; 5 km's first frames are faster
/// (fewer near clouds) but its nearest ring goes stale every 55 m of travel.
/// The far-field distance a field of thousands of clouds wants (the bench's farfield_impostors).
inline constexpr double FAR_FIELD_CASE_DISTANCE_M = 10000.0;
/// The pass's default: off. In the standard flyby (213 clouds over 20 km, all near) sectors at
/// 10 km made the outside segment's p99 2.93x its p50 (mandatory sector captures as clouds cross
/// the ring), against 1.56x with the far field off (1280x720, llvmpipe, load 1.5, 11.1x and 10.8x
/// faster than splats); a scene with thousands of clouds to 50 km turns it on (10 km).
inline constexpr double DEFAULT_PASS_FAR_FIELD_DISTANCE_M = 0.0;

/// The pass's impostor tolerance (degrees): SkyWorks' 0.125 (ImpostorRule.h), about 1.4 px of
/// parallax between a cloud's front and back at 1280x720 and a 60-degree view, where the standard
/// flyby meets issue #7's targets with it (11.9x faster than splats outside, p99/p50 1.71). On
/// `sim_demo accuracy`'s smaller frames (480x270, budget lifted; llvmpipe, load 1.5) the
/// tolerance trades 23.4 ms (0.03) / 22.1 (0.125) / 21.0 (0.25) / 17.7 (0.5) / 9.7 (2) for a
/// PSNR against splats that moves only from 40.48 to 40.18 dB (the impostors' own floor hides
/// the staleness: 100 / 60.8 / 58.7 / 56.6 / 53.6 dB against the finest), so its front would
/// take 2 degrees; at 1280x720 that is 22 px of parallax, swimming visible between captures.
inline constexpr double DEFAULT_PASS_IMPOSTOR_TOLERANCE_DEG = DEFAULT_IMPOSTOR_TOLERANCE_DEG;

struct CloudPassSettings
{
  CloudPassMode mode = CloudPassMode::Auto;
  /// Angular error tolerance of impostors (degrees), in (0, 10]. Default
  /// DEFAULT_PASS_IMPOSTOR_TOLERANCE_DEG (0.125, SkyWorks; see there).
  double impostorToleranceDeg = DEFAULT_PASS_IMPOSTOR_TOLERANCE_DEG;
  /// Impostor texture sides (texels): powers of two, 4 <= min <= max <= 4096. Default max 256:
  /// a capture's cost grows with its texels (a cloud's particles each cover much of its
  /// texture), and one 512^2 capture of a near cloud was the standard flyby's frame-time spikes
  /// (one capture a frame, 130-190 ms at load 5 on llvmpipe against a 50 ms median frame). Flyby
  /// frames 300-599 (outside), medians of the same run at load 11: max 256 9.6x -> 13.5x faster
  /// than splats, p99/p50 2.75 -> 2.01, PSNR 49.3 -> 49.2 dB (the near clouds' textures a little
  /// softer: the clouds are soft).
  int minImpostorResolution = 16;
  int maxImpostorResolution = 256;
  /// Texture pool cap (bytes), at least one texture of maxImpostorResolution (RGBA8). Default
  /// 256 MiB.
  std::uint64_t textureMemoryCapBytes = 256ull << 20;
  /// Impostor captures per frame by pixel cost (texels, resolution^2), >= 1 (ImpostorBudget.h).
  /// Default 256^2: one maximal capture or 16 of 64^2 a frame.
  std::uint64_t regenerationPixelBudget = 256ull * 256ull;
  /// Fly-through switch distance to a cloud's bounds (metres), in [0, 1e6]. Default 200 m.
  double switchDistanceM = DEFAULT_SWITCH_DISTANCE_M;
  /// Hysteresis band above the switch distance (metres), in [0, 1e6]. Default 50 m.
  double hysteresisM = DEFAULT_SWITCH_HYSTERESIS_M;
  /// Cross-fade time of an impostor / splats switch (seconds), in [0, 10]; 0 = an instant
  /// switch. Default 0.5 s (CloudDrawMode.h).
  double crossFadeSeconds = DEFAULT_CROSS_FADE_SECONDS;
  /// Near fade of splats (NearSplatFade.h: its nearDistanceM, the other settings its defaults),
  /// metres in [0, 1e4]; 0 = no fade. Default 0: the splats are the full-resolution reference.
  double nearFadeDistanceM = 0.0;
  /// Resolution scale of the offscreen target the splat clouds of modes auto and impostors (the
  /// near ones) render into, composited back over the frame: 1 (full resolution, drawn
  /// directly), 0.5 or 0.25. Mode splats, the reference, always draws at full resolution.
  /// Default 0.25: measured inside a cloud of a 100-cloud field (1000 particles each) at 1280x720
  /// on llvmpipe, medians of 10 frames after 15, against all clouds as full-resolution splats:
  /// 0.25 9.3x faster at 52.6 dB, 0.5 4.6x at 52.8 dB, 1 1.6x at 71.8 dB
  /// (cloud_layer_measure --inside); in the standard flyby's inside frames 750-779, 0.25 11.8x at
  /// 53.7 dB, 0.5 5.2x at 54.8 dB. A quarter costs half the time of a half for a tenth of a dB to
  /// a dB, far above the inside segment's 30 dB target; a cloud's splats are soft (a particle
  /// spans many pixels), so the bilinear up-sampling loses little.
  double nearOffscreenScale = 0.25;
  /// Frames out of view after which a cloud returns its impostor texture, in [1, 1e6]. Default
  /// 100 (SkyWorks).
  int outOfViewFrames = DEFAULT_OUT_OF_VIEW_FRAMES;
  /// Soft depth against the opaque scene (SoftDepth.h: its fadeDistanceM), metres in [0, 1e4];
  /// 0 = off (the hard line where a cloud meets terrain). Default 0, so that frames, goldens and
  /// timings of scenes that do not ask stay as they were; SoftDepth.h's default (100 m) is the
  /// value to use when on.
  double softDepthDistanceM = 0.0;
  /// Split impostors (SplitImpostor.h): how far (metres, in [0, 1e4]) an object's centre may
  /// move off a split cloud's captured split plane before its two parts are captured again.
  /// Default 5 m (DEFAULT_SPLIT_TOLERANCE_M).
  double splitToleranceM = DEFAULT_SPLIT_TOLERANCE_M;
  /// The in-cloud fog of sheets (vtkCloudLayerPass::AddSheet; CloudSheetTiles.h) while the camera
  /// is in one: true (default) draws it, false does no fog work at all (the effect plan's
  /// sheet_fog off, CloudPassPlan.h).
  bool sheetFog = true;
  /// Far field (FarFieldImpostors.h, issue #7 item 5): clouds horizontally farther than this
  /// (metres) from the ring's anchor (near the eye) are merged into shared sector impostors, one
  /// texture per sector of a ring around the eye; 0 = off (every cloud drawn alone, exactly as
  /// without a far field). 0 or in [100, 1e6]. Default DEFAULT_PASS_FAR_FIELD_DISTANCE_M (see
  /// there for the measurement).
  double farFieldDistanceM = DEFAULT_PASS_FAR_FIELD_DISTANCE_M;
  /// Sectors per ring, in [1, 360] (FarFieldSettings::azimuthSectors). Default 16 (22.5 degrees).
  int farFieldAzimuthSectors = DEFAULT_FAR_FIELD_AZIMUTH_SECTORS;
  /// Ratio of a ring's outer to inner distance, in [1.05, 100] (FarFieldSettings::ringRatio).
  /// Default 1.5.
  double farFieldRingRatio = DEFAULT_FAR_FIELD_RING_RATIO;
  /// Cross-fade from a cloud's old impostor to its new capture (seconds), in [0, 10]; 0 = a hard
  /// switch. Default 0.2 s (ImpostorReplacementFade.h).
  double impostorReplaceFadeSeconds = DEFAULT_IMPOSTOR_REPLACE_FADE_SECONDS;
  /// Pixel budget (texels) of the first captures, clouds with no impostor (ImpostorBudget.h),
  /// apart from regenerationPixelBudget; 0 = they share regenerationPixelBudget. Default 2048^2
  /// (4096 captures of 32^2): a cloud not served is drawn as splats, at about its capture's
  /// cost, each frame until served; the far field's 2,000+ clouds took 30-50 frames of 3.6-4 s
  /// to be captured within the shared budget.
  std::uint64_t firstCapturePixelBudget = 2048ull * 2048ull;

  DrawModeRule drawModeRule() const { return { this->switchDistanceM, this->hysteresisM }; }
  /// The far field's settings (farFieldDistanceM, sectors, ring ratio; its tolerance the
  /// impostors' impostorToleranceDeg, re-anchoring and hysteresis FarFieldImpostors.h's
  /// defaults); std::nullopt when the far field is off (farFieldDistanceM 0).
  std::optional<FarFieldSettings> farFieldSettings() const;
};

/// Throws InputError naming the first setting out of its range.
void validateCloudPassSettings(const CloudPassSettings& settings);

} // namespace cloudlayer
