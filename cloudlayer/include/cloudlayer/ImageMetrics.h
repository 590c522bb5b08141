#pragma once
// Image comparison metrics shared by the benchmark harness, `sim_demo shade` and the image
// tests (CONTRACTS.md §6): PSNR on 8-bit images, relative RMSE on linear radiance, and the
// max/mean absolute difference used for image-test thresholds.
#include <cstddef>
#include <cstdint>
#include <span>

namespace cloudlayer
{

/// A view of interleaved 8-bit pixels, `channels` bytes per pixel, rows contiguous.
struct ImageView8
{
  std::span<const std::uint8_t> pixels;
  int width = 0;
  int height = 0;
  int channels = 3;
};

/// A view of interleaved float pixels (linear radiance), `channels` floats per pixel.
struct ImageViewF
{
  std::span<const float> pixels;
  int width = 0;
  int height = 0;
  int channels = 3;
};

/// PSNR cap for identical images (CONTRACTS.md §6).
inline constexpr double PSNR_CAP_DB = 100.0;

/// Peak signal-to-noise ratio in dB of `image` against `reference` over all channels, peak 255:
/// `10 log10(255^2 / MSE)`, capped at PSNR_CAP_DB (identical images give exactly the cap).
/// Throws std::invalid_argument when the sizes or channel counts differ or a view is empty.
double psnrDb(const ImageView8& image, const ImageView8& reference);

/// Relative RMSE `sqrt(mean((x - ref)^2)) / sqrt(mean(ref^2))` over all channels. A reference
/// that is all zero gives 0 when the image is all zero too, else +infinity. Throws
/// std::invalid_argument on mismatched or empty views.
double relRmse(const ImageViewF& image, const ImageViewF& reference);

/// Absolute per-channel differences of two 8-bit images, in levels (0..255).
struct ImageDifference
{
  int maxAbs = 0;         ///< largest difference of any channel of any pixel
  double meanAbs = 0.0;   ///< mean over all channels of all pixels
  double fractionOver = 0.0; ///< fraction of channels whose difference exceeds `threshold`
};

/// Compares two 8-bit images channel by channel; `threshold` (levels) feeds `fractionOver`.
/// Throws std::invalid_argument on mismatched or empty views.
ImageDifference compareImages(const ImageView8& image, const ImageView8& reference, int threshold = 0);

/// Fraction of pixels that differ from `background` (RGB, 3 channels read) by more than
/// `tolerance` levels in any channel: how much of the frame is not background.
double nonBackgroundFraction(const ImageView8& image, const std::uint8_t background[3], int tolerance);

} // namespace cloudlayer
