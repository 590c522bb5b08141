#include "cloudlayer/ContactSheet.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

std::vector<std::size_t> chooseContactSheetFrames(std::size_t count, std::size_t maxThumbnails)
{
  if (maxThumbnails == 0)
  {
    throw InputError("contact sheet: expected at least one thumbnail, found 0");
  }
  std::vector<std::size_t> chosen;
  if (count == 0)
  {
    return chosen;
  }
  const std::size_t n = std::min(count, maxThumbnails);
  if (n == 1)
  {
    chosen.push_back(0);
    return chosen;
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    // Evenly from 0 to count - 1, rounded to nearest; strictly increasing since n <= count.
    const std::size_t index = (k * (count - 1) * 2 + (n - 1)) / (2 * (n - 1));
    chosen.push_back(index);
  }
  return chosen;
}

ContactSheetLayout contactSheetLayout(std::size_t count, int frameWidth, int frameHeight,
  int thumbWidth, int maxColumns, int gap)
{
  if (count == 0 || frameWidth < 1 || frameHeight < 1 || thumbWidth < 1 || maxColumns < 1 ||
    gap < 0)
  {
    throw InputError("contact sheet: expected at least one frame and positive sizes, found " +
      std::to_string(count) + " frames of " + std::to_string(frameWidth) + "x" +
      std::to_string(frameHeight) + ", thumbnails " + std::to_string(thumbWidth) +
      " wide, " + std::to_string(maxColumns) + " columns, gap " + std::to_string(gap));
  }
  ContactSheetLayout layout;
  layout.gap = gap;
  layout.thumbWidth = std::min(thumbWidth, frameWidth);
  layout.thumbHeight = std::max(1,
    int(std::lround(double(layout.thumbWidth) * double(frameHeight) / double(frameWidth))));
  layout.thumbHeight = std::min(layout.thumbHeight, frameHeight);
  double best = 0.0;
  for (int c = 1; c <= std::min<long long>(maxColumns, (long long)count); ++c)
  {
    const int r = int((count + std::size_t(c) - 1) / std::size_t(c));
    const double w = double(c * (layout.thumbWidth + gap) + gap);
    const double h = double(r * (layout.thumbHeight + gap) + gap);
    const double squareness = std::min(w, h) / std::max(w, h);
    if (c == 1 || squareness > best + 1e-12)
    {
      best = squareness;
      layout.columns = c;
      layout.rows = r;
    }
  }
  layout.width = layout.columns * (layout.thumbWidth + gap) + gap;
  layout.height = layout.rows * (layout.thumbHeight + gap) + gap;
  return layout;
}

std::vector<std::uint8_t> boxReduce(const ImageView8& image, int width, int height)
{
  if (image.channels != 3 || width < 1 || height < 1 || width > image.width ||
    height > image.height ||
    image.pixels.size() < std::size_t(image.width) * std::size_t(image.height) * 3)
  {
    throw InputError("contact sheet: cannot reduce a " + std::to_string(image.width) + "x" +
      std::to_string(image.height) + " image of " + std::to_string(image.channels) +
      " channels to " + std::to_string(width) + "x" + std::to_string(height));
  }
  std::vector<double> sum(std::size_t(width) * std::size_t(height) * 3, 0.0);
  std::vector<double> weight(std::size_t(width) * std::size_t(height), 0.0);
  for (int y = 0; y < image.height; ++y)
  {
    // The cell whose span holds this source pixel's centre.
    const int ty = std::min(height - 1, int((double(y) + 0.5) * height / image.height));
    for (int x = 0; x < image.width; ++x)
    {
      const int tx = std::min(width - 1, int((double(x) + 0.5) * width / image.width));
      const std::size_t cell = std::size_t(ty) * std::size_t(width) + std::size_t(tx);
      const std::size_t src = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3;
      for (int c = 0; c < 3; ++c)
      {
        sum[cell * 3 + std::size_t(c)] += image.pixels[src + std::size_t(c)];
      }
      weight[cell] += 1.0;
    }
  }
  std::vector<std::uint8_t> out(sum.size());
  for (std::size_t cell = 0; cell < weight.size(); ++cell)
  {
    for (std::size_t c = 0; c < 3; ++c)
    {
      out[cell * 3 + c] = std::uint8_t(std::lround(sum[cell * 3 + c] / weight[cell]));
    }
  }
  return out;
}

std::vector<std::uint8_t> composeContactSheet(std::span<const ImageView8> frames,
  const ContactSheetLayout& layout, int frameWidth, int frameHeight,
  const std::uint8_t background[3], bool rowsBottomUp)
{
  if (frames.size() > std::size_t(layout.columns) * std::size_t(layout.rows))
  {
    throw InputError("contact sheet: " + std::to_string(frames.size()) + " frames for " +
      std::to_string(layout.columns * layout.rows) + " cells");
  }
  std::vector<std::uint8_t> sheet(std::size_t(layout.width) * std::size_t(layout.height) * 3);
  for (std::size_t p = 0; p < sheet.size(); p += 3)
  {
    std::copy_n(background, 3, sheet.begin() + std::ptrdiff_t(p));
  }
  for (std::size_t k = 0; k < frames.size(); ++k)
  {
    if (frames[k].width != frameWidth || frames[k].height != frameHeight)
    {
      throw InputError("contact sheet: frame " + std::to_string(k) + " is " +
        std::to_string(frames[k].width) + "x" + std::to_string(frames[k].height) +
        ", expected " + std::to_string(frameWidth) + "x" + std::to_string(frameHeight));
    }
    const std::vector<std::uint8_t> thumb =
      boxReduce(frames[k], layout.thumbWidth, layout.thumbHeight);
    const int column = int(k % std::size_t(layout.columns));
    const int row = int(k / std::size_t(layout.columns));
    const int x0 = layout.gap + column * (layout.thumbWidth + layout.gap);
    // Top of the cell as seen, in stored rows.
    const int yTop = layout.gap + row * (layout.thumbHeight + layout.gap);
    const int y0 = rowsBottomUp ? layout.height - yTop - layout.thumbHeight : yTop;
    for (int y = 0; y < layout.thumbHeight; ++y)
    {
      std::copy_n(thumb.begin() + std::ptrdiff_t(std::size_t(y) * std::size_t(layout.thumbWidth) * 3),
        std::size_t(layout.thumbWidth) * 3,
        sheet.begin() +
          std::ptrdiff_t((std::size_t(y0 + y) * std::size_t(layout.width) + std::size_t(x0)) * 3));
    }
  }
  return sheet;
}

} // namespace cloudlayer
